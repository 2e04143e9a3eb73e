// A ray in double precision: what the camera casts through a pixel and what
// the reference renderer intersects with the scene.
#pragma once
#include <glm/vec3.hpp>

namespace pv {

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;  // unit
};

}  // namespace pv
