// The keys of scene JSON v1 as a tree: the validator's allowed keys and the
// map that --set paths are checked against, with "did you mean" suggestions.
#pragma once
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pv::scene_json {

struct SchemaNode {
  enum class Kind { Leaf, Object, List };
  Kind kind = Kind::Leaf;
  std::vector<std::pair<std::string, const SchemaNode*>> members;  // Object
  const SchemaNode* element = nullptr;                             // List

  const SchemaNode* member(std::string_view name) const;
  std::vector<std::string> member_names() const;
};

// The document root and the nodes the validator checks objects against.
const SchemaNode& schema_root();
const SchemaNode& schema_camera();
const SchemaNode& schema_light();
const SchemaNode& schema_object();
const SchemaNode& schema_transform();
const SchemaNode& schema_material();
const SchemaNode& schema_render();
const SchemaNode& schema_normals();
const SchemaNode& schema_edges();
const SchemaNode& schema_terms();
const SchemaNode& schema_shadow_map();

// Levenshtein distance (insert, delete, substitute; each costs 1).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to word, when it is close enough to be a typo
// (distance at most max(2, |word| / 3)); "" otherwise.
std::string closest_name(std::string_view word, const std::vector<std::string>& candidates);

// "'a', 'b' or 'c'"
std::string quoted_list(const std::vector<std::string>& names);

}  // namespace pv::scene_json
