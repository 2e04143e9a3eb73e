// Loading the scene a subcommand works on.
#include "scene/scene_input.hpp"

namespace pv {

Scene load_input_scene(const std::string& file, const std::vector<SceneOverride>& overrides) {
  if (file.empty()) return overrides.empty() ? default_scene() : apply_overrides(default_scene(), overrides);
  return load_scene_file(file, overrides);
}

}  // namespace pv
