// Generalised winding number and point-to-surface distance over a polygon mesh.
#include "analysis/inside_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace pv {

double triangle_solid_angle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  // tan(omega / 2) = a.(b x c) / (|a||b||c| + (a.b)|c| + (a.c)|b| + (b.c)|a|)
  const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
  const double num = glm::dot(a, glm::cross(b, c));
  const double den = la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
  // a.(b x c) = a.((b - a) x (c - a)): positive when the normal points away
  // from the origin, i.e. the origin lies behind the triangle.
  return 2.0 * std::atan2(num, den);
}

namespace {

// Distance from p to segment ab.
double point_segment_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

}  // namespace

double point_triangle_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                               const glm::dvec3& c) {
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double n2 = glm::dot(n, n);
  if (n2 > 0.0) {
    // Project p onto the plane; inside when the barycentric signs all agree.
    const double d = glm::dot(p - a, n) / n2;
    const glm::dvec3 q = p - d * n;
    const bool inside = glm::dot(glm::cross(b - a, q - a), n) >= 0.0 &&
                        glm::dot(glm::cross(c - b, q - b), n) >= 0.0 &&
                        glm::dot(glm::cross(a - c, q - c), n) >= 0.0;
    if (inside) return std::abs(d) * std::sqrt(n2);
  }
  return std::min(
      {point_segment_distance(p, a, b), point_segment_distance(p, b, c), point_segment_distance(p, c, a)});
}

PointMeshRelation relate_point_to_mesh(const PolygonMesh& mesh, const glm::dvec3& point) {
  PointMeshRelation r;
  double omega = 0.0;
  double dmin = HUGE_VAL;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto idx = mesh.face(f);
    if (idx.size() < 3) continue;
    const glm::dvec3& p0 = mesh.positions[idx[0]];
    for (std::size_t k = 1; k + 1 < idx.size(); ++k) {
      const glm::dvec3& p1 = mesh.positions[idx[k]];
      const glm::dvec3& p2 = mesh.positions[idx[k + 1]];
      omega += triangle_solid_angle(p0 - point, p1 - point, p2 - point);
      dmin = std::min(dmin, point_triangle_distance(point, p0, p1, p2));
    }
  }
  r.winding = omega / (4.0 * std::numbers::pi);
  r.min_distance = dmin;
  r.finite = std::isfinite(omega) && std::isfinite(dmin);
  return r;
}

}  // namespace pv
