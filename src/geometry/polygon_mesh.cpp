// Bounding boxes of polygon meshes.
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

Bounds mesh_bounds(const PolygonMesh& mesh) {
  Bounds b;
  for (const auto& p : mesh.positions) b.add(p);
  return b;
}

}  // namespace pv
