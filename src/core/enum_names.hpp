#pragma once
// One name table per enum, used by the deck parser, to_string and the summaries alike, so a name is
// written once and a value missing from the table is found by lookup, never by reading past an array.
//
// Next to an enum, in its namespace (found by argument-dependent lookup):
//   enum class Scheme { roe, steger_warming };
//   inline constexpr EnumName<Scheme> scheme_names[] = {{Scheme::roe, "roe"}, ...};
//   constexpr std::span<const EnumName<Scheme>> enum_names(Scheme) { return scheme_names; }
// then name_of(Scheme::roe) == "roe" and value_named<Scheme>("roe") == Scheme::roe.

#include <optional>
#include <span>
#include <string_view>

namespace freeflight {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

// The name of `e`, or "?" for a value its table lacks.
template <class E>
constexpr std::string_view name_of(E e) {
  for (const EnumName<E>& n : enum_names(E{}))
    if (n.value == e) return n.name;
  return "?";
}

// The value called `name`, or nothing.
template <class E>
constexpr std::optional<E> value_named(std::string_view name) {
  for (const EnumName<E>& n : enum_names(E{}))
    if (n.name == name) return n.value;
  return std::nullopt;
}

// True when every value and every name of the table appears once (every table is checked in
// tests/case/test_flow_deck.cpp).
template <class E>
constexpr bool names_unique() {
  const auto t = enum_names(E{});
  for (std::size_t a = 0; a < t.size(); ++a)
    for (std::size_t b = a + 1; b < t.size(); ++b)
      if (t[a].value == t[b].value || t[a].name == t[b].name) return false;
  return true;
}

}  // namespace freeflight
