// SPDX-License-Identifier: BSD-3-Clause
// One {enumerator, name} table per enum: the only place where the names of an enum's values are
// written, so that printing, parsing and the option table's list of choices cannot disagree
// (and nothing depends on the order of the enumerators).
#pragma once

#include <optional>
#include <iterator>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace redplan {

/// One row of an enum's name table.
template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

/// The name of `value` in `table` (any range of EnumName<E>; "?" if the table lacks it).
template <class Table, class E>
constexpr std::string_view nameOf(const Table& table, E value) {
  for (const auto& row : table)
    if (row.value == value) return row.name;
  return "?";
}

/// The enumerator named `name` in `table`, or nullopt.
template <class Table>
constexpr auto valueOf(const Table& table, std::string_view name)
    -> std::optional<std::remove_cvref_t<decltype(std::begin(table)->value)>> {
  for (const auto& row : table)
    if (row.name == name) return row.value;
  return std::nullopt;
}

/// The names of `table`, in its order (for "expected one of ..." and --help).
template <class Table>
std::vector<std::string> namesOf(const Table& table) {
  std::vector<std::string> out;
  for (const auto& row : table) out.emplace_back(row.name);
  return out;
}

}  // namespace redplan
