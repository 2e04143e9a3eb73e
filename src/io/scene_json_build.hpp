// Validated JSON document -> Scene (internal to the scene loader).
#pragma once
#include <string>

#include "scene/scene.hpp"
#include "io/scene_json_values.hpp"

namespace pv::scene_json {

// Vertex and face totals so far, checked against the scene-wide limits.
struct Budget {
  std::size_t vertices = 0;
  std::size_t faces = 0;
  void add(const ErrorSite& site, const std::string& path, std::size_t v, std::size_t f);
};

// The whole scene; mesh paths resolve against base_dir.
Scene build_scene(const ErrorSite& site, const json& root, const std::string& base_dir);

// objects[i]: polygons or a mesh file, transform, material.
SceneObject read_object(const ErrorSite& site, const json& j, const std::string& path, std::size_t index,
                        const std::string& base_dir, Budget& budget);

// lights[i]'s version 2 keys (type, direction, cutoff_deg, spot_exponent,
// attenuation) into l; a directional or spot light must give its direction,
// a spot light its cutoff.
void read_light_caster(const ErrorSite& site, const json& j, const std::string& path, PhongLight& l);

// render.specular_model: "phong" or "blinn".
SpecularModel read_specular_model(const ErrorSite& site, const json& j, const std::string& path);

// render.shadow_method ("exact", "map", "auto") and render.shadow_map {size, pcf}.
void read_shadow_settings(const ErrorSite& site, const json& render, RenderSettings& r);

// Fails unless path names a regular file that can be opened for reading.
// An empty key reports against file itself (a mesh given on the command line).
void check_readable(const std::string& resolved, const std::string& file, const std::string& key,
                    const ErrorSite* site);

// The light a scene without "lights" gets: PhongLight's colours, placed
// above, to the right of and in front of the scene as its camera sees it.
PhongLight default_light(const Scene& scene);

}  // namespace pv::scene_json
