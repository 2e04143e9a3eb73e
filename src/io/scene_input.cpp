// Loading the scene a subcommand works on.
#include "io/scene_input.hpp"

#include "base/input_error.hpp"
#include "scene/render_limits.hpp"

namespace pv {
namespace {

// The --set whose path is key or holds it (objects[0].material holds
// objects[0].material.shininess, diffuse holds diffuse[1]); the last one wins, as it is applied last.
const SceneOverride* override_of(const std::vector<SceneOverride>& overrides, const std::string& key) {
  const SceneOverride* found = nullptr;
  for (const auto& o : overrides)
    if (key.compare(0, o.path.size(), o.path) == 0 &&
        (key.size() == o.path.size() || key[o.path.size()] == '.' || key[o.path.size()] == '['))
      found = &o;
  return found;
}

}  // namespace

Scene load_input_scene(const std::string& file, const std::vector<SceneOverride>& overrides) {
  Scene s = file.empty() ? (overrides.empty() ? default_scene() : apply_overrides(default_scene(), overrides))
                         : load_scene_file(file, overrides);
  try {
    check_render_ranges(s);  // what the GPU's float arithmetic can take
  } catch (const InputError& e) {
    // A value a --set gave is the command line's fault, not the file's.
    if (!e.key_path.empty() && override_of(overrides, e.key_path))
      throw InputError("", "--set " + e.key_path, e.what_is_wrong);
    throw;
  }
  return s;
}

}  // namespace pv
