// A polygon seen along its normal: 2D coordinates in which the winding about
// the normal is counter-clockwise (used for convexity and ear clipping).
#pragma once
#include <cmath>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace pv {

// Drops the axis where |normal| is largest; the two kept axes are ordered
// (cyclically: x->y, y->z, z->x) so that 2D cross products have the sign of
// the 3D ones along +normal. Coordinates are relative to pts[0] for precision.
inline void project_polygon(std::span<const glm::dvec3> pts, const glm::dvec3& normal,
                            std::vector<glm::dvec2>& out) {
  const glm::dvec3 a(std::fabs(normal.x), std::fabs(normal.y), std::fabs(normal.z));
  int axis = 2;
  if (a.x >= a.y && a.x >= a.z) axis = 0;
  else if (a.y >= a.z) axis = 1;
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const double flip = normal[axis] < 0.0 ? -1.0 : 1.0;  // mirror so +normal looks CCW
  out.resize(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const glm::dvec3 d = pts[i] - pts[0];
    out[i] = glm::dvec2(flip * d[u], d[v]);
  }
}

// 2D cross product (b - a) x (c - a): positive when a, b, c turn left.
inline double orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

}  // namespace pv
