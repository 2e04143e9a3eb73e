// The scene JSON key tree (version 2) and the edit-distance suggestions built on it.
#include "io/scene_json_schema.hpp"

#include <algorithm>

namespace pv::scene_json {
namespace {

using Kind = SchemaNode::Kind;

const SchemaNode kLeaf{};

SchemaNode object_of(std::initializer_list<std::pair<std::string, const SchemaNode*>> m) {
  return SchemaNode{Kind::Object, m, nullptr};
}

// An object whose members are all plain values.
SchemaNode leaves_of(std::initializer_list<const char*> names) {
  SchemaNode n{Kind::Object, {}, nullptr};
  for (const char* name : names) n.members.emplace_back(name, &kLeaf);
  return n;
}

}  // namespace

const SchemaNode* SchemaNode::member(std::string_view name) const {
  for (const auto& [n, node] : members)
    if (n == name) return node;
  return nullptr;
}

std::vector<std::string> SchemaNode::member_names() const {
  std::vector<std::string> out;
  for (const auto& m : members) out.push_back(m.first);
  return out;
}

const SchemaNode& schema_camera() {
  static const SchemaNode n = leaves_of({"eye", "target", "up", "fov_y_deg", "near", "far"});
  return n;
}
const SchemaNode& schema_light() {
  static const SchemaNode n = leaves_of({"position", "ambient", "diffuse", "specular", "type", "direction",
                                         "cutoff_deg", "spot_exponent", "attenuation"});
  return n;
}
const SchemaNode& schema_material() {
  static const SchemaNode n = leaves_of({"ambient", "diffuse", "specular", "shininess", "emission"});
  return n;
}
const SchemaNode& schema_transform() {
  static const SchemaNode n = leaves_of({"translate", "rotate_deg", "scale"});
  return n;
}
const SchemaNode& schema_object() {
  static const SchemaNode n = object_of({{"name", &kLeaf},
                                         {"polygons", &kLeaf},
                                         {"mesh", &kLeaf},
                                         {"transform", &schema_transform()},
                                         {"material", &schema_material()}});
  return n;
}
const SchemaNode& schema_normals() {
  static const SchemaNode n = leaves_of({"show", "length", "at_vertices"});
  return n;
}
const SchemaNode& schema_edges() {
  static const SchemaNode n = leaves_of({"show", "diagonals"});
  return n;
}
const SchemaNode& schema_terms() {
  static const SchemaNode n = leaves_of({"ambient", "diffuse", "specular"});
  return n;
}
const SchemaNode& schema_shadow_map() {
  static const SchemaNode n = leaves_of({"size", "pcf"});
  return n;
}
const SchemaNode& schema_render() {
  static const SchemaNode n = object_of({{"two_sided", &kLeaf},
                                         {"normals", &schema_normals()},
                                         {"edges", &schema_edges()},
                                         {"shading", &kLeaf},
                                         {"msaa", &kLeaf},
                                         {"specular_model", &kLeaf},
                                         {"shadows", &kLeaf},
                                         {"shadow_method", &kLeaf},
                                         {"shadow_map", &schema_shadow_map()},
                                         {"view", &kLeaf},
                                         {"view_light", &kLeaf},
                                         {"terms", &schema_terms()}});
  return n;
}
const SchemaNode& schema_root() {
  static const SchemaNode lights{Kind::List, {}, &schema_light()};
  static const SchemaNode objects{Kind::List, {}, &schema_object()};
  static const SchemaNode n = object_of({{"version", &kLeaf},
                                         {"camera", &schema_camera()},
                                         {"background", &kLeaf},
                                         {"ambient", &kLeaf},
                                         {"lights", &lights},
                                         {"objects", &objects},
                                         {"render", &schema_render()}});
  return n;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];  // row[i-1][j-1]
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string closest_name(std::string_view word, const std::vector<std::string>& candidates) {
  if (word.size() > 64) return "";  // not a typo of any key; keeps this cheap
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += i + 1 == names.size() ? " or " : ", ";
    s += "'" + names[i] + "'";
  }
  return s;
}

}  // namespace pv::scene_json
