// Option-value parsers shared by the subcommands: each throws UsageError naming the option and the text it got,
// so every subcommand reports a bad command line the same way (exit 2 with its usage).
#pragma once

#include "command.hpp"

#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

namespace steepwalk::cli {

/// A finite decimal number ("1e-3", "-2.5"); the whole text must parse.
inline double parse_number(std::string_view option, std::string_view value) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc{} || end != value.data() + value.size() || !std::isfinite(v))
    throw UsageError(std::string(option) + " expects a number, got '" + std::string(value) + "'");
  return v;
}

/// A decimal integer in [lo, hi]; the message names the range.
inline long parse_integer(std::string_view option, std::string_view value, long lo, long hi) {
  long v = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc{} || end != value.data() + value.size() || v < lo || v > hi)
    throw UsageError(std::string(option) + " expects an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "], got '" + std::string(value) + "'");
  return v;
}

/// "on" or "off".
inline bool parse_on_off(std::string_view option, std::string_view value) {
  if (value == "on") return true;
  if (value == "off") return false;
  throw UsageError(std::string(option) + " expects on or off, got '" + std::string(value) + "'");
}

}  // namespace steepwalk::cli
