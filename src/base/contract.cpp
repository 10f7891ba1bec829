// The contract idiom and the number format (contract.hpp).
#include <steepwalk/base/contract.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace steepwalk::base {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0.0 ? "inf" : "-inf";
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);  // shortest round-trip form
  return std::string(buf.data(), r.ptr);
}

std::string format_number(long long v) {
  std::array<char, 24> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

std::string indexed(std::string_view key, int i) {
  std::string s(key);
  s += '[';
  s += format_number(i);
  s += ']';
  return s;
}

std::string indexed(std::string_view key, int r, int c) { return indexed(indexed(key, r), c); }

std::string Range::str() const {
  std::string s(lo_open ? "(" : "[");
  s += format_number(lo);
  s += ", ";
  s += format_number(hi);
  s += hi_open ? ")" : "]";
  return s;
}

void fail(std::string_view who, std::string_view key, std::string_view value, std::string_view what) {
  std::string m(who);
  m += ": ";
  m += key;
  m += " = ";
  m += value;
  m += ' ';
  m += what;
  throw std::invalid_argument(m);
}

void fail_range(std::string_view who, std::string_view key, std::string_view value, std::string_view allowed) {
  std::string what("is out of range; allowed: ");
  what += allowed;
  fail(who, key, value, what);
}

void require_in(std::string_view who, std::string_view key, double v, const Range& r) {
  if (!r.contains(v)) fail_range(who, key, format_number(v), r.str());
}

void require_in(std::string_view who, std::string_view key, long long v, long long lo, long long hi) {
  if (v < lo || v > hi) {
    fail_range(who, key, format_number(v), "integers in [" + format_number(lo) + ", " + format_number(hi) + "]");
  }
}

}  // namespace steepwalk::base
