// One axis of a parameter sweep: --vary PATH=FROM:TO[:N][:log], the values it
// takes and whether they can change the geometry (docs/contract.md, Command line).
#pragma once
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "io/scene_json.hpp"

namespace pv {

inline constexpr int kSweepDefaultCount = 5;
inline constexpr int kSweepMaxCount = 64;

struct SweepAxis {
  std::string path;            // as --set writes it: objects[0].material.shininess
  std::vector<double> values;  // FROM, ..., TO: evenly spaced, or geometrically with :log
  bool log = false;
};

// Parses "PATH=FROM:TO[:N][:log]". N in [1, 64] (default 5; N = 1 gives FROM
// alone); log needs FROM and TO > 0. Throws InputError naming --vary.
SweepAxis parse_sweep_axis(const std::string& arg);

// The override that sets the axis's path to values[i] (a number; a colour
// path takes it as grey).
SceneOverride sweep_override(const SweepAxis& axis, std::size_t i);

// False when the path names a material, a light, the camera, the background,
// the ambient colour or a render setting,
// which a renderer reads at every draw: the uploaded geometry can be reused.
bool sweep_path_changes_geometry(const std::string& path);

// The scene with the overrides applied to everything but its geometry: the
// overrides are checked and applied on a copy whose meshes are one triangle
// each, and the original meshes are put back (no mesh file is read again).
// Only for paths where sweep_path_changes_geometry is false.
Scene apply_parameter_overrides(const Scene& scene, const std::vector<SceneOverride>& overrides);

// The label of a value: %.4g.
std::string sweep_value_text(double v);

}  // namespace pv
