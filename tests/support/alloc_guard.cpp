#include "alloc_guard.hpp"

#include <Eigen/Core>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> g_counting{false};
std::atomic<std::size_t> g_news{0}, g_deletes{0}, g_mallocs{0}, g_frees{0};

void* counted_new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_news.fetch_add(1, std::memory_order_relaxed);
  if (size == 0) size = 1;
  void* p = std::malloc(size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void counted_delete(void* p) noexcept {
  if (p != nullptr && g_counting.load(std::memory_order_relaxed)) g_deletes.fetch_add(1, std::memory_order_relaxed);
  std::free(p);
}
}  // namespace

// Replaced global allocation functions ([replacement.functions]); they work under ASan too, which interposes
// malloc/free underneath them.
void* operator new(std::size_t size) { return counted_new(size); }
void* operator new[](std::size_t size) { return counted_new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_new(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_new(size);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { counted_delete(p); }
void operator delete[](void* p) noexcept { counted_delete(p); }
void operator delete(void* p, std::size_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_delete(p); }

#if defined(STEEPWALK_INTERPOSE_MALLOC)
// glibc's real allocator under its internal names; interposing malloc is done only without sanitizers.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
void free(void* p) {
  if (p != nullptr && g_counting.load(std::memory_order_relaxed)) g_frees.fetch_add(1, std::memory_order_relaxed);
  __libc_free(p);
}
}
#endif

namespace steepwalk::testing {

bool malloc_is_interposed() noexcept {
#if defined(STEEPWALK_INTERPOSE_MALLOC)
  return true;
#else
  return false;
#endif
}

AllocationGuard::AllocationGuard() noexcept {
  g_news = 0;
  g_deletes = 0;
  g_mallocs = 0;
  g_frees = 0;
  Eigen::internal::set_is_malloc_allowed(false);
  g_counting = true;
}

AllocationGuard::~AllocationGuard() {
  if (active_) (void)stop();
}

AllocationCounts AllocationGuard::stop() noexcept {
  g_counting = false;
  active_ = false;
  Eigen::internal::set_is_malloc_allowed(true);
  return AllocationCounts{g_news.load(), g_deletes.load(), g_mallocs.load(), g_frees.load()};
}

}  // namespace steepwalk::testing
