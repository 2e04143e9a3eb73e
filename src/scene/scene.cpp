// The default scene and scene-wide queries.
#include "scene/scene.hpp"

#include <array>

namespace pv {

Scene default_scene() {
  Scene s;
  s.file = "";
  s.has_camera = true;
  s.camera.eye = {0.0, -1.2, 5.0};
  s.camera.target = {0.0, 0.0, 0.3};
  s.camera.up = {0.0, 1.0, 0.0};
  s.camera.fov_y_deg = 45.0;
  s.camera.near_plane = 0.1;
  s.camera.far_plane = 100.0;
  s.background = rgb(0.1);
  PhongLight light;
  light.position = {1.0, 1.5, 4.0};
  light.ambient = rgb(0.25);
  light.diffuse = rgb(1.0);
  light.specular = rgb(1.0);
  s.lights.push_back(light);

  // The chain runs up the y axis; the outer faces fold towards the viewer.
  // Each polygon is listed counter-clockwise as seen from the viewer
  // (right-hand rule: the normal points at the viewer), so the shared edges
  // CD and EF are traversed in opposite directions by their two faces.
  const glm::dvec3 A{-1, -1.5, 0.8}, B{1, -1.5, 0.8}, C{1, -0.5, 0}, D{-1, -0.5, 0};
  const glm::dvec3 E{-1, 0.5, 0}, F{1, 0.5, 0}, G{-1, 1.5, 0.8}, H{1, 1.5, 0.8};
  SceneObject chain;
  chain.name = "chain";
  const std::array<glm::dvec3, 4> abcd{A, B, C, D}, cdef{D, C, F, E}, efhg{E, F, H, G};
  chain.mesh.add_polygon(abcd);
  chain.mesh.add_polygon(cdef);
  chain.mesh.add_polygon(efhg);
  chain.material.ambient = rgb(0.2, 0.2, 0.25);
  chain.material.diffuse = rgb(0.8, 0.5, 0.3);
  chain.material.specular = rgb(0.6);
  chain.material.shininess = 32;
  s.objects.push_back(std::move(chain));
  return s;
}

Bounds scene_bounds(const Scene& scene) {
  Bounds b;  // the same as adding every position: min and max are exact, ties keep the first
  for (const auto& o : scene.objects) {
    const Bounds m = mesh_bounds(o.mesh);
    if (m.empty()) continue;
    b.add(m.lo);
    b.add(m.hi);
  }
  return b;
}

Camera effective_camera(const Scene& scene) {
  return scene.has_camera ? scene.camera : frame_bounds(scene_bounds(scene));
}

Camera effective_camera(const Scene& scene, const Bounds& bounds) {
  return scene.has_camera ? scene.camera : frame_bounds(bounds);
}

SceneLighting scene_lighting(const Scene& scene) {
  return {scene.ambient, scene.render.specular_model, scene.render.two_sided};
}

const char* shadow_method_name(ShadowMethod m) {
  return m == ShadowMethod::Exact ? "exact" : m == ShadowMethod::Map ? "map" : "auto";
}

const char* light_type_name(LightType type) {
  switch (type) {
    case LightType::Directional:
      return "directional";
    case LightType::Spot:
      return "spot";
    default:
      return "point";
  }
}

std::size_t scene_face_count(const Scene& scene) {
  std::size_t n = 0;
  for (const auto& o : scene.objects) n += o.mesh.face_count();
  return n;
}

}  // namespace pv
