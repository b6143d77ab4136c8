#pragma once
/// The lookups every registry of named parts shares (global planners, local planners,
/// critics): a table is a vector of entries with a `name` (docs/extending.md).

#include <string>
#include <string_view>
#include <vector>

namespace navbed {

/// The entry of `table` named `name`, or nullptr.
template <typename Entry>
const Entry* FindByName(const std::vector<Entry>& table, std::string_view name) {
  for (const Entry& entry : table) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

/// The names of `table`'s entries, in order.
template <typename Entry>
std::vector<std::string> NamesOf(const std::vector<Entry>& table) {
  std::vector<std::string> names;
  for (const Entry& entry : table) names.emplace_back(entry.name);
  return names;
}

}  // namespace navbed
