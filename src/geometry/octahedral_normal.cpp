// The octahedral map: n / |n|_1 on the upper half, folded over the diagonals for the lower.
#include "geometry/octahedral_normal.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace pv {
namespace {

// Not std::copysign: the fold of x = 0 must pick one side, as the shader's step() does.
double sign_not_zero(double v) { return v >= 0.0 ? 1.0 : -1.0; }

// The lower half <-> the square's corners: its own inverse.
glm::dvec2 fold(double x, double y) {
  return {(1.0 - std::abs(y)) * sign_not_zero(x), (1.0 - std::abs(x)) * sign_not_zero(y)};
}

}  // namespace

glm::vec2 encode_octahedral(const glm::dvec3& n) {
  const double l1 = std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
  if (!(l1 > 0.0)) return glm::vec2(kOctahedralZero);
  const glm::dvec2 e = n.z < 0.0 ? fold(n.x / l1, n.y / l1) : glm::dvec2(n.x / l1, n.y / l1);
  return glm::vec2(e);
}

glm::dvec3 decode_octahedral(const glm::vec2& e) {
  if (e.x > 1.5f) return glm::dvec3(0.0);
  const double z = 1.0 - std::abs(double(e.x)) - std::abs(double(e.y));
  const glm::dvec2 xy = z < 0.0 ? fold(e.x, e.y) : glm::dvec2(e);
  return glm::normalize(glm::dvec3(xy, z));
}

}  // namespace pv
