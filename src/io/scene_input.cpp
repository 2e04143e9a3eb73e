// Loading the scene a subcommand works on.
#include "io/scene_input.hpp"

#include "scene/render_limits.hpp"

namespace pv {

Scene load_input_scene(const std::string& file, const std::vector<SceneOverride>& overrides) {
  Scene s = file.empty() ? (overrides.empty() ? default_scene() : apply_overrides(default_scene(), overrides))
                         : load_scene_file(file, overrides);
  check_render_ranges(s);  // what the GPU's float arithmetic can take
  return s;
}

}  // namespace pv
