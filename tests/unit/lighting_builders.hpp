// Grey materials and lights for the lighting unit tests, written out once.
#pragma once
#include <glm/vec3.hpp>

#include "scene/material.hpp"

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

}  // namespace pv::test
