// Loading the scene a subcommand works on: FILE (scene or mesh) or the
// built-in default scene, with the --set overrides applied.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "io/scene_json.hpp"

namespace pv {

// file empty: the built-in default scene. The scene is checked against the
// ranges that drawing supports (scene/render_limits.hpp).
Scene load_input_scene(const std::string& file, const std::vector<SceneOverride>& overrides);

}  // namespace pv
