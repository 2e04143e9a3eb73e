// Scene loading entry points: files (JSON or mesh), text, --set, in-memory scenes.
#include "io/scene_json.hpp"

#include <algorithm>
#include <filesystem>

#include "base/input_error.hpp"
#include "io/input_file.hpp"
#include "io/mesh_import.hpp"
#include "io/scene_json_build.hpp"
#include "io/scene_json_overrides.hpp"
#include "scene/scene_limits.hpp"

namespace pv {
namespace fs = std::filesystem;
using namespace scene_json;

namespace {

Scene load_text(const std::string& text, const std::string& file, const std::string& base_dir,
                const std::vector<SceneOverride>& overrides, bool with_positions) {
  if (text.size() > kMaxSceneFileBytes)
    throw InputError(file, "",
                     "scene of " + std::to_string(text.size()) + " bytes exceeds the limit of " +
                         std::to_string(kMaxSceneFileBytes) + " bytes");
  if (const auto nul = text.find('\0'); nul != std::string::npos) {  // JSON text never holds one
    const auto line_start = text.rfind('\n', nul);
    const int line = 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(nul), '\n'));
    const int col = int(nul - (line_start == std::string::npos ? 0 : line_start + 1)) + 1;
    throw InputError(file, "", "a NUL byte in the scene text", with_positions ? line : 0,
                     with_positions ? col : 0);
  }
  JsonDocument doc = parse_json_text(text, file, "", with_positions);
  ErrorSite site{file, &doc, {}};
  for (const auto& ov : overrides) site.overridden.push_back(apply_override(doc.root, ov));
  Scene s = build_scene(site, doc.root, base_dir);
  s.file = file;
  return s;
}

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// A mesh file alone: one object, the default material, a light placed for it.
Scene mesh_scene(const std::string& path) {
  const fs::path p(path);
  Scene s = scene_of_mesh(load_mesh_file(path), p.stem().string(), path);
  s.objects[0].mesh_path = p.filename().string();
  s.objects[0].mesh_file = path;
  s.file = path;
  return s;
}

std::string read_scene_text(const std::string& path) {
  return read_input_file(path, kMaxSceneFileBytes, "scene files");
}

}  // namespace

Scene scene_of_mesh(PolygonMesh mesh, const std::string& name, const std::string& file) {
  ErrorSite site{file, nullptr, {}};
  Budget budget;
  budget.add(site, "", mesh.positions.size(), mesh.face_count());
  Scene s;
  SceneObject o;
  o.name = name;
  o.mesh = std::move(mesh);
  s.objects.push_back(std::move(o));
  s.lights.push_back(default_light(s));
  return s;
}

SceneOverride parse_override(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos)
    throw InputError("", "--set", "expected PATH=VALUE, got '" + printable(arg) + "'");
  return {arg.substr(0, eq), arg.substr(eq + 1)};
}

Scene load_scene_file(const std::string& path, const std::vector<SceneOverride>& overrides) {
  if (is_mesh_path(path)) {
    Scene s = mesh_scene(path);
    if (overrides.empty()) return s;  // moved: a conditional expression would copy the mesh
    return apply_overrides(s, overrides);
  }
  if (lower_extension(path) != ".json")
    throw InputError(path, "",
                     "unknown file type '" + printable(lower_extension(path)) +
                         "' (expected .json, .obj, .ply, .stl or .off)");
  const std::string text = read_scene_text(path);
  return load_text(text, path, fs::path(path).parent_path().string(), overrides, true);
}

Scene load_scene_json(const std::string& text, const std::string& file, const std::string& base_dir,
                      const std::vector<SceneOverride>& overrides) {
  return load_text(text, file, base_dir, overrides, true);
}

Scene apply_overrides(const Scene& scene, const std::vector<SceneOverride>& overrides) {
  if (overrides.empty()) return scene;
  const std::string base = scene.file.empty() ? "" : fs::path(scene.file).parent_path().string();
  // Positions off: a line number in the generated text would mean nothing to the user.
  return load_text(scene_to_json(scene), scene.file, base, overrides, false);
}

}  // namespace pv
