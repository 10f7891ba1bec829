// steepwalk::base fields — each configuration section describes its keys once, and every reader and writer of
// configurations (the YAML loader of the tick, its writer, the documentation tables) walks that description
// (SW-BASE-002). A section S provides, next to its struct, a function found by argument-dependent lookup:
//
//     template <class Self, class V>  requires base::SectionOf<Self, S>
//     void visit_fields(Self& s, V&& v) {
//       v("mu", s.mu);                               // double, int, bool, Eigen vectors, std::optional<...>
//       v("regularization", s.regularization, base::names(kRegularizationNames));  // an enum and its names
//     }
//
// so one list of keys serves loading (Self = S) and writing (Self = const S). The section's validate() stays the
// contract of its values; the description only names the keys.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

namespace steepwalk::base {

/// One spelled value of an enum key (as the configuration file writes it).
template <class E>
struct Named {
  E value;
  const char* name;
};

/// The spelled values of an enum as a span (what name_of, value_of and the visitors take).
template <class E, std::size_t N>
[[nodiscard]] constexpr std::span<const Named<E>> names(const std::array<Named<E>, N>& table) noexcept {
  return table;
}

/// The spelling of v in names, or "unknown".
template <class E>
[[nodiscard]] constexpr const char* name_of(std::span<const Named<E>> names, E v) noexcept {
  for (const Named<E>& n : names)
    if (n.value == v) return n.name;
  return "unknown";
}

/// True if v has a spelling (a value outside the enumerators has none).
template <class E>
[[nodiscard]] constexpr bool is_named(std::span<const Named<E>> names, E v) noexcept {
  for (const Named<E>& n : names)
    if (n.value == v) return true;
  return false;
}

/// The value spelled s, or nullptr.
template <class E>
[[nodiscard]] constexpr const E* value_of(std::span<const Named<E>> names, std::string_view s) noexcept {
  for (const Named<E>& n : names)
    if (s == n.name) return &n.value;
  return nullptr;
}

/// "a, b, c": the spellings, for messages.
template <class E>
[[nodiscard]] std::string names_list(std::span<const Named<E>> names) {
  std::string s;
  for (const Named<E>& n : names) {
    if (!s.empty()) s += ", ";
    s += n.name;
  }
  return s;
}

/// Self is S or const S (the two instantiations of a section's visit_fields).
template <class Self, class S>
concept SectionOf = std::same_as<std::remove_const_t<Self>, S>;

}  // namespace steepwalk::base
