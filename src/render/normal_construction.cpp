// Segments of the normal-construction overlay (no GL: the line pass draws them).
#include "render/normal_construction.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace pv {
namespace {

void push(std::vector<OverlayVertex>& out, const glm::dvec3& a, const glm::dvec3& b, const glm::vec3& colour,
          const glm::dvec3& origin) {
  out.push_back({glm::vec3(a - origin), colour});
  out.push_back({glm::vec3(b - origin), colour});
}

// A 300-degree arc about centre c in the plane normal to n, turning
// counter-clockwise about n (the way the winding goes), with a head at its end.
void append_curl(std::vector<OverlayVertex>& out, const glm::dvec3& c, const glm::dvec3& n,
                 const glm::dvec3& u0, double r, const glm::dvec3& origin) {
  const glm::dvec3 in_plane = u0 - n * glm::dot(u0, n);
  if (!(glm::length(in_plane) > 0.0)) return;
  const glm::dvec3 u = glm::normalize(in_plane), v = glm::cross(n, u);  // u, v, n right-handed
  constexpr int kSteps = 24;
  constexpr double kSweep = 300.0 * 3.14159265358979323846 / 180.0;
  const auto at = [&](double t) { return c + r * (std::cos(t) * u + std::sin(t) * v); };
  for (int i = 0; i < kSteps; ++i)
    push(out, at(kSweep * i / kSteps), at(kSweep * (i + 1) / kSteps), kConstructionGlyph, origin);
  const glm::dvec3 tip = at(kSweep);
  const glm::dvec3 tangent = -std::sin(kSweep) * u + std::cos(kSweep) * v;  // d/dt, the way it turns
  const glm::dvec3 radial = glm::normalize(tip - c);
  const glm::dvec3 back = tip - tangent * (0.45 * r);
  push(out, tip, back + radial * (0.25 * r), kConstructionGlyph, origin);
  push(out, tip, back - radial * (0.25 * r), kConstructionGlyph, origin);
}

}  // namespace

void append_normal_construction(std::vector<OverlayVertex>& out, std::span<const glm::dvec3> pts,
                                const NormalExplanation& e, double size, const glm::dvec3& origin) {
  if (e.points < 3 || !(size > 0.0)) return;
  append_arrow(out, e.b, e.ba, glm::length(e.ba), kConstructionBA, origin);
  append_arrow(out, e.b, e.bc, glm::length(e.bc), kConstructionBC, origin);
  if (e.triangle_defined)  // the lecture's order at B: green when it follows the winding
    append_arrow(out, e.b, e.unit, size, e.agrees_with_winding ? kConstructionAgrees : kConstructionAgainst,
                 origin);
  if (!e.newell_defined) return;
  glm::dvec3 c(0.0);
  for (std::size_t i = 0; i < e.points; ++i) c += pts[i] / static_cast<double>(e.points);
  double reach = 0.0;  // the glyph fits inside the face: a third of its nearest vertex's distance
  for (std::size_t i = 0; i < e.points; ++i) {
    const double d = glm::length(pts[i] - c);
    reach = i == 0 ? d : std::min(reach, d);
  }
  const double r = std::min(reach / 3.0, size * 0.5);
  if (!(r > 0.0)) return;
  append_curl(out, c, e.newell, pts[0] - c, r, origin);
  push(out, c - e.newell * (0.5 * size), c, kConstructionGlyph, origin);  // the normal through the curl
  append_arrow(out, c, e.newell, size, kConstructionGlyph, origin);
}

}  // namespace pv
