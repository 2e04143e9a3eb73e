// JSON text to a document, strictly: positions of keys, no duplicate keys, bounded depth.
#pragma once
#include <string>
#include <string_view>
#include <unordered_map>

#include <nlohmann/json.hpp>

namespace pv::scene_json {

using json = nlohmann::json;

struct TextPos {
  int line = 0;    // 1-based
  int column = 0;  // 1-based, in bytes
};

struct JsonDocument {
  json root;
  // Where keys (and containers inside lists) start, by key path such as
  // objects[1].material.shininess; recorded for the first kMaxPositions.
  std::unordered_map<std::string, TextPos> positions;

  // The position of path or of its nearest recorded ancestor; {0,0} if none.
  TextPos locate(const std::string& path) const;
};

inline constexpr std::size_t kMaxPositions = 100'000;

// Parses text. Errors are InputError(file, key, ...) with the line and column
// of the fault; with_positions false leaves line/column 0 (command-line values)
// and records no positions.
JsonDocument parse_json_text(std::string_view text, const std::string& file, const std::string& key = "",
                             bool with_positions = true);

// Joins a key path: "" + "a" -> "a", "a" + "b" -> "a.b".
std::string child_path(const std::string& parent, const std::string& key);
std::string index_path(const std::string& parent, std::size_t index);

// Printable, one-line and at most max_len bytes long (for echoing input in messages).
std::string printable(std::string_view s, std::size_t max_len = 60);

}  // namespace pv::scene_json
