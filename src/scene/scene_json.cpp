// Scene file loading (placeholder until the scene work lands).
#include "scene/scene_json.hpp"

#include "scene/input_error.hpp"

namespace pv {

SceneOverride parse_override(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos) throw InputError("", "--set", "expected PATH=VALUE, got '" + arg + "'");
  return {arg.substr(0, eq), arg.substr(eq + 1)};
}
Scene load_scene_file(const std::string& path, const std::vector<SceneOverride>&) {
  throw InputError(path, "", "scene loading is not available yet");
}
Scene load_scene_json(const std::string&, const std::string& file, const std::string&,
                      const std::vector<SceneOverride>&) {
  throw InputError(file, "", "scene loading is not available yet");
}
Scene apply_overrides(const Scene& scene, const std::vector<SceneOverride>& o) {
  if (!o.empty()) throw InputError("", "--set", "not available yet");
  return scene;
}
std::string scene_to_json(const Scene&) { return "{}"; }

}  // namespace pv
