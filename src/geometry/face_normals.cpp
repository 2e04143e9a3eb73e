// Flat face normals (first version: Newell about the centroid, guarded).
#include "geometry/face_normals.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace pv {

const char* normal_method_name(NormalMethod m) {
  switch (m) {
    case NormalMethod::TriangleFloat: return "triangle-float";
    case NormalMethod::TriangleDouble: return "triangle-double";
    case NormalMethod::TriangleKahan: return "triangle-kahan";
    case NormalMethod::NewellFloat: return "newell-float";
    case NormalMethod::NewellDouble: return "newell-double";
  }
  return "?";
}

FaceNormal polygon_normal(std::span<const glm::dvec3> pts, NormalMethod) {
  FaceNormal out;
  if (pts.size() < 3) return out;
  glm::dvec3 c(0.0);
  for (const auto& p : pts) c += p;
  c /= static_cast<double>(pts.size());
  glm::dvec3 n(0.0);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const glm::dvec3 a = pts[i] - c, b = pts[(i + 1) % pts.size()] - c;
    n += glm::cross(a, b);
  }
  const double len = glm::length(n);
  if (!(len > 0.0) || !std::isfinite(len)) return out;
  out.normal = n / len;
  out.degenerate = false;
  return out;
}

std::vector<FaceNormal> face_normals(const PolygonMesh& mesh, NormalMethod method) {
  std::vector<FaceNormal> out(mesh.face_count());
  std::vector<glm::dvec3> pts;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    mesh.face_points(f, pts);
    out[f] = polygon_normal(pts, method);
  }
  return out;
}

}  // namespace pv
