// Shared pieces of the fuzz targets: a byte reader that never runs out (missing bytes read as zero, so every
// prefix of an input is itself a valid input and libFuzzer's mutations stay meaningful) and the invariant check.
//
// Compiled by clang (libFuzzer targets, fuzz/) and by g++ (the corpus replay ctests, tests/fuzz/): plain C++20,
// no compiler-specific headers (clang's FuzzedDataProvider.h is not available to g++).
#pragma once

#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace steepwalk::fuzz {

/// Prints "fuzz invariant violated: <what>" with the location and aborts. libFuzzer turns the abort into a crash
/// artifact; the replay ctest into a failed test.
[[noreturn]] inline void fail(const char* file, int line, const char* fmt, ...) __attribute__((format(printf, 3, 4)));
[[noreturn]] inline void fail(const char* file, int line, const char* fmt, ...) {
  std::fprintf(stderr, "fuzz invariant violated (%s:%d): ", file, line);
  va_list args;
  va_start(args, fmt);
  std::vfprintf(stderr, fmt, args);
  va_end(args);
  std::fputc('\n', stderr);
  std::fflush(stderr);
  std::abort();
}

// NOLINTNEXTLINE(cppcoreguidelines-macro-usage): the macro records file and line of the failed check.
#define SW_FUZZ_CHECK(cond, ...)                                           \
  do {                                                                     \
    if (!(cond)) ::steepwalk::fuzz::fail(__FILE__, __LINE__, __VA_ARGS__); \
  } while (false)

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Reads an input front to back. Past the end every read returns zero bytes.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) noexcept : data_(data), size_(size) {}

  [[nodiscard]] bool exhausted() const noexcept { return pos_ >= size_; }
  [[nodiscard]] std::size_t remaining() const noexcept { return pos_ < size_ ? size_ - pos_ : 0; }

  std::uint8_t u8() noexcept { return pos_ < size_ ? data_[pos_++] : std::uint8_t{0}; }
  std::uint16_t u16() noexcept {
    const auto lo = static_cast<std::uint16_t>(u8());
    const auto hi = static_cast<std::uint16_t>(u8());
    return static_cast<std::uint16_t>(lo | (hi << 8));
  }
  std::uint64_t u64() noexcept {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(u8()) << (8 * i);
    return v;
  }
  /// Uniform in [-1, 1] from two bytes.
  double unit() noexcept { return static_cast<double>(u16()) / 65535.0 * 2.0 - 1.0; }
  /// Uniform in [0, 1] from two bytes.
  double fraction() noexcept { return static_cast<double>(u16()) / 65535.0; }
  /// Any bit pattern (NaN payloads, denormals, huge values included).
  double raw_double() noexcept {
    const std::uint64_t bits = u64();
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  bool flag() noexcept { return (u8() & 1u) != 0; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

[[nodiscard]] inline bool all_finite(const double* v, std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

}  // namespace steepwalk::fuzz
