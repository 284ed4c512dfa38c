#pragma once
// The table of every scene key: the single source the parser checks against and
// docs/scenes.md documents (a test keeps the two in step).
#include <span>
#include <string_view>

namespace crater {

enum class KeyType { number, integer, boolean, string, number_list, table_list };

struct SceneKey {
  std::string_view section;   // "" for top level; "video" is an array of tables
  std::string_view key;
  KeyType type;
  std::string_view units;
  std::string_view default_value;
  std::string_view allowed;
  std::string_view meaning;
};

std::span<const SceneKey> scene_keys();
const SceneKey* find_scene_key(std::string_view section, std::string_view key);
std::string_view key_type_name(KeyType t);

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace crater
