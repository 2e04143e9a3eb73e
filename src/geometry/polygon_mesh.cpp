// Bounding boxes of polygon meshes, and whether a mesh is all triangles.
#include "geometry/polygon_mesh.hpp"

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace pv {

void Bounds::add(const glm::dvec3& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
  lo = glm::min(lo, p);
  hi = glm::max(hi, p);
}

double Bounds::radius() const { return empty() ? 0.0 : 0.5 * glm::length(hi - lo); }

bool all_triangles(const PolygonMesh& mesh) {
  const std::size_t nf = mesh.face_count();
  if (mesh.face_indices.size() != 3 * nf) return false;
  for (std::size_t f = 0; f <= nf; ++f)
    if (mesh.face_offsets[f] != 3 * f) return false;
  return true;
}

Bounds mesh_bounds(const PolygonMesh& mesh) {
  // Bounds::add for every position, as one loop the compiler can keep in registers.
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& p : mesh.positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    for (int i = 0; i < 3; ++i) {
      lo[i] = p[i] < lo[i] ? p[i] : lo[i];
      hi[i] = hi[i] < p[i] ? p[i] : hi[i];
    }
  }
  Bounds b;
  b.lo = {lo[0], lo[1], lo[2]};
  b.hi = {hi[0], hi[1], hi[2]};
  return b;
}

}  // namespace pv
