// --set PATH=VALUE: path parsing, checking against the key tree, and setting.
#include "io/scene_json_overrides.hpp"

#include <cctype>

#include "base/input_error.hpp"
#include "io/scene_json_schema.hpp"
#include "io/scene_json_values.hpp"

namespace pv::scene_json {
namespace {

struct Segment {
  std::string key;  // empty for an index
  std::size_t index = 0;
};

[[noreturn]] void fail(const std::string& path, const std::string& msg) {
  throw InputError("", "--set " + printable(path, 200), msg);
}

std::vector<Segment> parse_path(const std::string& path) {
  std::vector<Segment> out;
  std::size_t i = 0;
  auto bad = [&](const std::string& what) {
    fail(path, "bad path at character " + std::to_string(i + 1) + ": " + what +
                   " (paths look like objects[0].material.shininess)");
  };
  if (path.empty()) bad("the path is empty");
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t start = ++i;
      while (i < path.size() && std::isdigit(static_cast<unsigned char>(path[i]))) ++i;
      if (i == start || i >= path.size() || path[i] != ']' || i - start > 9) bad("expected [N]");
      out.push_back({"", std::stoul(path.substr(start, i - start))});
      ++i;
      continue;
    }
    if (path[i] == '.') {
      if (out.empty()) bad("a path cannot start with '.'");
      ++i;
    } else if (!out.empty()) {
      bad("expected '.' or '['");
    }
    const std::size_t start = i;
    while (i < path.size() && (std::isalnum(static_cast<unsigned char>(path[i])) || path[i] == '_')) ++i;
    if (i == start) bad("expected a key name");
    out.push_back({path.substr(start, i - start), 0});
  }
  return out;
}

// Steps into key of cur, checking the key tree; returns the child slot.
json* step_key(json* cur, const SchemaNode*& node, const Segment& seg, const std::string& walked,
               const std::string& path) {
  if (node && node->kind == SchemaNode::Kind::List)
    fail(path, "'" + walked + "' is a list: index it, e.g. " + walked + "[0]");
  if (node && node->kind == SchemaNode::Kind::Object) {
    const SchemaNode* child = node->member(seg.key);
    if (!child) {
      const std::string near = closest_name(seg.key, node->member_names());
      const std::string where = walked.empty() ? "the scene" : "'" + walked + "'";
      fail(path, "unknown key '" + printable(seg.key) + "' in " + where +
                     (near.empty() ? " (valid: " + quoted_list(node->member_names()) + ")"
                                   : " (did you mean " + child_path(walked, near) + "?)"));
    }
    node = child;
  } else if (!cur->is_object()) {
    fail(path, "'" + walked + "' is " + describe(*cur) + ", which has no key '" + seg.key + "'");
  }
  if (cur->is_null()) *cur = json::object();  // a missing optional object: created
  if (!cur->is_object()) fail(path, "'" + walked + "' is " + describe(*cur) + ", not an object");
  return &(*cur)[seg.key];
}

json* step_index(json* cur, const SchemaNode*& node, const Segment& seg, const std::string& walked,
                 const std::string& path) {
  if (node && node->kind == SchemaNode::Kind::Object)
    fail(path, "'" + walked + "' is an object, not a list: use one of its keys (" +
                   quoted_list(node->member_names()) + ")");
  if (cur->is_null())
    fail(path, "'" + walked + "' is not in the scene, so it has no [" + std::to_string(seg.index) +
                   "]; set the whole list, e.g. --set " + walked + "=[...]");
  if (!cur->is_array()) fail(path, "'" + walked + "' is " + describe(*cur) + ", not a list");
  if (seg.index >= cur->size())
    fail(path, "index " + std::to_string(seg.index) + " is out of range: '" + walked + "' has " +
                   std::to_string(cur->size()) + " entries" +
                   (cur->empty() ? "" : " (valid: 0.." + std::to_string(cur->size() - 1) + ")"));
  if (node) node = node->element;
  return &(*cur)[seg.index];
}

// VALUE as JSON; a bare word gets a hint about quoting.
json parse_value(const SceneOverride& ov) {
  const std::string key = "--set " + printable(ov.path, 200);
  try {
    return parse_json_text(ov.value, "", key, false).root;
  } catch (const InputError& e) {
    if (e.what_is_wrong.find("limit") != std::string::npos) throw;
    throw InputError("", key,
                     "value '" + printable(ov.value) + "' is not JSON (" + e.what_is_wrong +
                         "); text needs JSON quotes, e.g. " + printable(ov.path, 200) + "='\"text\"'");
  }
}

}  // namespace

std::string apply_override(json& root, const SceneOverride& ov) {
  const std::vector<Segment> segs = parse_path(ov.path);
  const json value = parse_value(ov);
  json* cur = &root;
  const SchemaNode* node = &schema_root();  // nullptr: inside a free-form value (polygons, colours)
  std::string walked;
  for (const Segment& seg : segs) {
    const bool is_key = !seg.key.empty();
    cur = is_key ? step_key(cur, node, seg, walked, ov.path) : step_index(cur, node, seg, walked, ov.path);
    walked = is_key ? child_path(walked, seg.key) : index_path(walked, seg.index);
    if (node && node->kind == SchemaNode::Kind::Leaf) node = nullptr;
  }
  *cur = value;
  return walked;
}

}  // namespace pv::scene_json
