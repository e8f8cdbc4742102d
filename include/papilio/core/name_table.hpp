#pragma once
// Lookups in the constexpr tables of (enum value, name) pairs that name papilio's enums (roles,
// fill methods, up axes, gap protocols): one linear scan, for tables of a handful of entries.
#include <optional>
#include <string>
#include <string_view>

namespace papilio {

// The name of `key` in `table`, or `fallback` when the table does not hold it.
template <class Table, class Key>
std::string_view name_of(const Table& table, Key key, std::string_view fallback = "unknown") {
  for (const auto& [k, name] : table)
    if (k == key) return name;
  return fallback;
}

// The key named `name` (exact match), or nullopt.
template <class Table>
auto key_of(const Table& table, std::string_view name) -> std::optional<decltype(table[0].first)> {
  for (const auto& [k, n] : table)
    if (n == name) return k;
  return std::nullopt;
}

// Every name of `table` in order, joined by ", " (help texts and error messages).
template <class Table>
std::string joined_names(const Table& table) {
  std::string out;
  for (const auto& [k, name] : table) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

}  // namespace papilio
