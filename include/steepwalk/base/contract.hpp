// steepwalk::base — the contract idiom every module of the core uses at configuration time, and the one number
// format of every message (SW-BASE-001).
//
// A precondition that fails names the component, the offending key or argument and its value, and what was allowed:
//     "ControllerConfig: kp_com[2] = 0 is out of range; allowed: (0, inf)"
// Numbers are printed as the shortest decimal that reads back to the same double (std::to_chars): 0.6, 1e-09,
// 1e+06, 150, inf, nan. Configuration-time checks throw std::invalid_argument with that message; the real-time
// path never calls these functions (it records a status and a fault bit instead).
//
// This module depends on the C++ standard library alone; every other module may use it.
#pragma once

#include <concepts>
#include <limits>
#include <string>
#include <string_view>

namespace steepwalk::base {

/// Shortest round-trip decimal of v (std::to_chars): "0.6", "1e-09", "1e+06", "150", "-0", "inf", "-inf", "nan".
[[nodiscard]] std::string format_number(double v);
/// Decimal of an integer.
[[nodiscard]] std::string format_number(long long v);
template <std::integral T>
[[nodiscard]] std::string format_number(T v) {
  return format_number(static_cast<long long>(v));
}

/// "key[i]": the name of element i of a vector-valued key.
[[nodiscard]] std::string indexed(std::string_view key, int i);
/// "key[r][c]": the name of element (r, c) of a matrix-valued key.
[[nodiscard]] std::string indexed(std::string_view key, int r, int c);

/// An interval of allowed values; str() renders it as the messages do: "(0, inf)", "[0.1, 5]", "(0, 1e+06]".
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
  bool hi_open = false;

  /// lo < v (or ≤ when closed) and v < hi (or ≤); false for NaN.
  [[nodiscard]] constexpr bool contains(double v) const noexcept {
    const bool above = lo_open ? v > lo : v >= lo;
    const bool below = hi_open ? v < hi : v <= hi;
    return above && below;
  }
  [[nodiscard]] std::string str() const;

  [[nodiscard]] static constexpr Range closed(double lo, double hi) noexcept { return {lo, hi, false, false}; }
  [[nodiscard]] static constexpr Range open(double lo, double hi) noexcept { return {lo, hi, true, true}; }
  [[nodiscard]] static constexpr Range open_closed(double lo, double hi) noexcept { return {lo, hi, true, false}; }
  [[nodiscard]] static constexpr Range closed_open(double lo, double hi) noexcept { return {lo, hi, false, true}; }
};

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr Range kPositive = Range::open(0.0, kInf);              ///< (0, inf): finite and > 0
inline constexpr Range kNonNegative = Range::closed_open(0.0, kInf);    ///< [0, inf): finite and ≥ 0
inline constexpr Range kPositiveOrInf = Range::open_closed(0.0, kInf);  ///< (0, inf]: > 0, inf allowed
inline constexpr Range kFinite = Range::open(-kInf, kInf);              ///< (-inf, inf)

/// Throws std::invalid_argument("<who>: <key> = <value> <what>").
[[noreturn]] void fail(std::string_view who, std::string_view key, std::string_view value, std::string_view what);
/// Throws std::invalid_argument("<who>: <key> = <value> is out of range; allowed: <allowed>"); allowed is free
/// text when the bound is another key ("(2 * joint_limit_margin_rad = 0.6, 3.141592653589793]").
[[noreturn]] void fail_range(std::string_view who, std::string_view key, std::string_view value,
                             std::string_view allowed);

/// The range check of a real-valued key: fail_range(who, key, format_number(v), r.str()) unless r.contains(v).
void require_in(std::string_view who, std::string_view key, double v, const Range& r);
/// The range check of an integer key: allowed "integers in [lo, hi]".
void require_in(std::string_view who, std::string_view key, long long v, long long lo, long long hi);
inline void require_in(std::string_view who, std::string_view key, int v, int lo, int hi) {
  require_in(who, key, static_cast<long long>(v), static_cast<long long>(lo), static_cast<long long>(hi));
}
/// Every element of a vector key: require_in(who, indexed(key, i), v[i], r).
template <class V>
void require_each_in(std::string_view who, std::string_view key, const V& v, const Range& r) {
  for (int i = 0; i < static_cast<int>(v.size()); ++i) require_in(who, indexed(key, i), v[i], r);
}

}  // namespace steepwalk::base
