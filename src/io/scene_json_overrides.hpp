// --set PATH=VALUE applied to a scene JSON document before validation.
#pragma once
#include <string>

#include "io/scene_json.hpp"
#include "io/scene_json_reader.hpp"

namespace pv::scene_json {

// Sets the value at ov.path in root (creating missing optional objects on the
// way) and returns the path in canonical form (objects[0].material.shininess).
// A path outside the scene format names the nearest valid one; an index past
// the end of a list names the valid range. Errors are InputError("", "--set PATH", ...).
std::string apply_override(json& root, const SceneOverride& ov);

}  // namespace pv::scene_json
