// Scene files (JSON, version 1; docs/contract.md, Scene files) and --set overrides.
#pragma once
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace pv {

// One --set PATH=VALUE, as given on the command line.
struct SceneOverride {
  std::string path;   // objects[0].material.shininess
  std::string value;  // JSON text: 64, [1,0,0], true
};

// Parses "PATH=VALUE"; throws InputError when there is no '='.
SceneOverride parse_override(const std::string& arg);

// Loads a scene (.json) or a mesh file (.obj .ply .stl .off, which gets the
// default material, light and a framing camera), applies the overrides and
// validates. Throws InputError naming the file and the key or line.
Scene load_scene_file(const std::string& path, const std::vector<SceneOverride>& overrides = {});

// The same for JSON text already in memory; file names it in errors and
// mesh paths are resolved relative to base_dir.
Scene load_scene_json(const std::string& text, const std::string& file, const std::string& base_dir,
                      const std::vector<SceneOverride>& overrides = {});

// A mesh alone as a mesh file is read (load_scene_file): one object named
// name, the default material, a light placed for it, a framing camera; the
// scene limits are checked (file names the input in errors). No overrides.
Scene scene_of_mesh(PolygonMesh mesh, const std::string& name, const std::string& file);

// Applies overrides to a scene already loaded (the built-in default scene).
Scene apply_overrides(const Scene& scene, const std::vector<SceneOverride>& overrides);

// Writes the scene as JSON v1 text that load_scene_json reads back to the same
// scene. Polygon objects are written as polygons in world space (their
// transform already applied, so none is written); mesh objects as their mesh
// path plus transform, the path as it was written in the scene.
std::string scene_to_json(const Scene& scene);

// The same, with each mesh path rewritten relative to save_dir, the directory
// the text will be saved in ("save scene as").
std::string scene_to_json(const Scene& scene, const std::string& save_dir);

}  // namespace pv
