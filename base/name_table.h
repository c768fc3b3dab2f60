#pragma once
// A table of the names an enumeration is written with: one row per value, so a
// name is spelled once and every reader, writer and message looks it up here.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace squashpose {

/// One row of a name table: the name as files and flags spell it, and its value.
template <typename E>
struct Named {
  std::string_view name;
  E value;
};

// The functions below take any table whose rows have `name` and `value`
// (Named<E>, or a row with more columns).

/// The name of `value` in `table` (a table has a row for every value; the first
/// row's name otherwise).
template <typename Row, std::size_t N>
constexpr std::string_view nameOf(const std::array<Row, N>& table, decltype(Row::value) value) {
  for (const Row& row : table)
    if (row.value == value) return row.name;
  return table[0].name;
}

/// The row of `value` in `table` (the first row if none).
template <typename Row, std::size_t N>
constexpr const Row& rowOf(const std::array<Row, N>& table, decltype(Row::value) value) {
  for (const Row& row : table)
    if (row.value == value) return row;
  return table[0];
}

/// The value named `name` in `table`, if any.
template <typename Row, std::size_t N>
constexpr std::optional<decltype(Row::value)> valueNamed(const std::array<Row, N>& table, std::string_view name) {
  for (const Row& row : table)
    if (row.name == name) return row.value;
  return std::nullopt;
}

/// The names of `table`, in order (for messages and "did you mean").
template <typename Row, std::size_t N>
std::vector<std::string> namesOf(const std::array<Row, N>& table) {
  std::vector<std::string> out;
  for (const Row& row : table) out.emplace_back(row.name);
  return out;
}

}  // namespace squashpose
