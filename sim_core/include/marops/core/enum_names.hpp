#pragma once
// The one mapping between an enum and its names: a table of (value, name) rows, read both ways. Each enum that is
// written as text (variable types, causalities, variabilities, state kinds) has one such table next to its
// to_string, and a reader of that text parses it through the same table.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace marops {

template <class E, std::size_t N>
using EnumNames = std::array<std::pair<E, const char*>, N>;

// The name of value, or "?" for a value without a row.
template <class E, std::size_t N>
const char* name_of(const EnumNames<E, N>& table, E value) {
  for (const auto& row : table) {
    if (row.first == value) return row.second;
  }
  return "?";
}

// The value named name, or nothing.
template <class E, std::size_t N>
std::optional<E> value_named(const EnumNames<E, N>& table, std::string_view name) {
  for (const auto& row : table) {
    if (name == row.second) return row.first;
  }
  return std::nullopt;
}

// Every name, comma-separated (for an error that lists the valid alternatives).
template <class E, std::size_t N>
std::string all_names(const EnumNames<E, N>& table) {
  std::string out;
  for (const auto& row : table) out += (out.empty() ? "" : ", ") + std::string(row.second);
  return out;
}

}  // namespace marops
