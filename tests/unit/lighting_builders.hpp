// Grey materials and lights for the lighting unit tests, written out once.
#pragma once
#include <glm/vec3.hpp>

#include "scene/material.hpp"
#include "scene/scene.hpp"

namespace pv::test {

inline PhongMaterial grey_material(double ma, double md, double ms, double a) {
  PhongMaterial m;
  m.ambient = rgb(ma);
  m.diffuse = rgb(md);
  m.specular = rgb(ms);
  m.shininess = a;
  return m;
}

inline PhongLight white_light(glm::dvec3 pos, double la, double ld, double ls,
                              LightType type = LightType::Point) {
  PhongLight l;
  l.type = type;
  l.position = pos;
  l.ambient = rgb(la);
  l.diffuse = rgb(ld);
  l.specular = rgb(ls);
  return l;
}

// The scene-wide lighting inputs: no scene ambient, one-sided, and the specular model.
inline const SceneLighting kPhong{};
inline const SceneLighting kPhongTwoSided{rgb(0.0), SpecularModel::Phong, true};
inline const SceneLighting kBlinn{rgb(0.0), SpecularModel::Blinn, false};

inline const glm::dvec3 kUp{0, 0, 1};
inline const glm::dvec3 kOrigin{0, 0, 0};

// The cube [c - h, c + h]^3 (corners: bit 0 x, bit 1 y, bit 2 z), quads wound
// counter-clockwise seen from outside, in grey_material(0.2, 0.6, 0.3, 8).
inline SceneObject cube_object(const char* name, glm::dvec3 c, double h) {
  SceneObject o;
  o.name = name;
  for (int i = 0; i < 8; ++i)
    o.mesh.positions.push_back(c + h * glm::dvec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) o.mesh.add_face(f);
  o.material = grey_material(0.2, 0.6, 0.3, 8);
  return o;
}

// A square of half-side h in the plane z = c.z, facing +z, in the same material.
inline SceneObject square_object(const char* name, glm::dvec3 c, double h) {
  SceneObject o;
  o.name = name;
  const glm::dvec3 q[4] = {c + glm::dvec3{-h, -h, 0}, c + glm::dvec3{h, -h, 0}, c + glm::dvec3{h, h, 0},
                           c + glm::dvec3{-h, h, 0}};
  o.mesh.add_polygon(q);
  o.material = grey_material(0.2, 0.6, 0.3, 8);
  return o;
}

}  // namespace pv::test
