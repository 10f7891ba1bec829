// Allocation guard for tests (Drake's LimitMalloc is the model). While an AllocationGuard is alive, every call of
// the replaced global operator new/delete (and, in builds without sanitizers, of malloc/calloc/realloc/free) is
// counted, and Eigen's own runtime check is switched on (EIGEN_RUNTIME_NO_MALLOC: an Eigen allocation asserts in
// the Debug build). Not thread-safe: guard single-threaded code only.
#pragma once

#include <cstddef>

namespace steepwalk::testing {

struct AllocationCounts {
  std::size_t news = 0;     ///< operator new / new[] calls
  std::size_t deletes = 0;  ///< operator delete / delete[] calls with a non-null pointer
  std::size_t mallocs = 0;  ///< malloc/calloc/realloc calls (0 where malloc is not interposed)
  std::size_t frees = 0;    ///< free calls with a non-null pointer (0 where malloc is not interposed)
  [[nodiscard]] std::size_t total() const noexcept { return news + deletes + mallocs + frees; }
};

/// True where malloc itself is interposed (non-sanitizer builds); operator new is counted everywhere.
[[nodiscard]] bool malloc_is_interposed() noexcept;

class AllocationGuard {
 public:
  AllocationGuard() noexcept;
  ~AllocationGuard();
  AllocationGuard(const AllocationGuard&) = delete;
  AllocationGuard& operator=(const AllocationGuard&) = delete;
  /// Counts since construction (stops counting when called; call once, at the end of the guarded scope).
  [[nodiscard]] AllocationCounts stop() noexcept;

 private:
  bool active_ = true;
};

}  // namespace steepwalk::testing
