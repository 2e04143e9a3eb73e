// Scene -> JSON (version 2) text that the loader reads back to the same scene.
#include <algorithm>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/scene_json.hpp"
#include "scene/scene_transform.hpp"

namespace pv {
namespace {

using ojson = nlohmann::ordered_json;

ojson vec(const glm::dvec3& v) { return ojson::array({v.x, v.y, v.z}); }

ojson material_json(const PhongMaterial& m) {
  return {{"ambient", vec(m.ambient)},
          {"diffuse", vec(m.diffuse)},
          {"specular", vec(m.specular)},
          {"shininess", m.shininess},
          {"emission", vec(m.emission)}};
}

// The keys its type uses (the others are kept in memory only).
ojson light_json(const PhongLight& l) {
  ojson j = {{"type", light_type_name(l.type)}};
  if (l.type != LightType::Directional) j["position"] = vec(l.position);
  j["ambient"] = vec(l.ambient);
  j["diffuse"] = vec(l.diffuse);
  j["specular"] = vec(l.specular);
  if (l.type != LightType::Point) j["direction"] = vec(l.direction);
  if (l.type == LightType::Spot) {
    j["cutoff_deg"] = l.cutoff_deg;
    j["spot_exponent"] = l.spot_exponent;
  }
  if (l.type != LightType::Directional) j["attenuation"] = vec(l.attenuation);
  return j;
}

// Polygons in world space, one point list per face.
ojson polygons_json(const PolygonMesh& mesh) {
  ojson polys = ojson::array();
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    ojson poly = ojson::array();
    for (auto i : mesh.face(f)) poly.push_back(vec(mesh.positions[i]));
    polys.push_back(std::move(poly));
  }
  return polys;
}

std::string mesh_reference(const SceneObject& o, const std::string& save_dir) {
  if (save_dir.empty() || o.mesh_file.empty()) return o.mesh_path;
  std::error_code ec;
  const auto rel = std::filesystem::proximate(o.mesh_file, save_dir, ec);
  return ec ? std::filesystem::absolute(o.mesh_file).string() : rel.generic_string();
}

ojson object_json(const SceneObject& o, const std::string& save_dir) {
  ojson j;
  j["name"] = o.name;
  if (o.mesh_path.empty()) {
    j["polygons"] = polygons_json(o.mesh);  // already transformed: no transform written
  } else {
    j["mesh"] = mesh_reference(o, save_dir);
    if (!is_identity(o.transform))
      j["transform"] = {{"translate", vec(o.transform.translate)},
                        {"rotate_deg", vec(o.transform.rotate_deg)},
                        {"scale", vec(o.transform.scale)}};
  }
  j["material"] = material_json(o.material);
  return j;
}

const char* view_name(ViewMode v) {
  static const char* const kNames[] = {"lit", "cos_nl", "cos_vr", "specular_factor", "saturation", "shadow"};
  return kNames[std::clamp(int(v), 0, 5)];
}

const char* shading_name(ShadingFrequency s) {
  switch (s) {
    case ShadingFrequency::Vertex:
      return "vertex";
    case ShadingFrequency::Face:
      return "face";
    default:
      return "fragment";
  }
}

}  // namespace

std::string scene_to_json(const Scene& scene, const std::string& save_dir) {
  ojson j;
  j["version"] = 2;
  if (scene.has_camera) {
    const Camera& c = scene.camera;
    j["camera"] = {{"eye", vec(c.eye)},        {"target", vec(c.target)}, {"up", vec(c.up)},
                   {"fov_y_deg", c.fov_y_deg}, {"near", c.near_plane},    {"far", c.far_plane}};
  }
  j["background"] = vec(scene.background);
  j["ambient"] = vec(scene.ambient);
  j["lights"] = ojson::array();
  for (const auto& l : scene.lights) j["lights"].push_back(light_json(l));
  j["objects"] = ojson::array();
  for (const auto& o : scene.objects) j["objects"].push_back(object_json(o, save_dir));
  const RenderSettings& r = scene.render;
  j["render"] = {
      {"two_sided", r.two_sided},
      {"normals",
       {{"show", r.show_normals}, {"length", r.normals_length}, {"at_vertices", r.normals_at_vertices}}},
      {"edges", {{"show", r.show_edges}, {"diagonals", r.edges_diagonals}}},
      {"shading", shading_name(r.shading)},
      {"msaa", r.msaa_samples},
      {"specular_model", r.specular_model == SpecularModel::Blinn ? "blinn" : "phong"},
      {"shadows", r.shadows},
      {"shadow_method", shadow_method_name(r.shadow_method)},
      {"shadow_map", {{"size", r.shadow_map_size}, {"pcf", r.shadow_map_pcf}}},
      {"view", view_name(r.view)},
      {"view_light", r.view_light},
      {"terms", {{"ambient", r.term_ambient}, {"diffuse", r.term_diffuse}, {"specular", r.term_specular}}}};
  return j.dump(2, ' ', false, ojson::error_handler_t::replace) + "\n";
}

std::string scene_to_json(const Scene& scene) { return scene_to_json(scene, ""); }

}  // namespace pv
