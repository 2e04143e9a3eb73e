// Bounding boxes of polygon meshes, and whether a mesh is all triangles.
#include "geometry/polygon_mesh.hpp"

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace pv {

double Bounds::radius() const { return empty() ? 0.0 : 0.5 * glm::length(hi - lo); }

bool all_triangles(const PolygonMesh& mesh) {
  const std::size_t nf = mesh.face_count();
  if (mesh.face_indices.size() != 3 * nf) return false;
  for (std::size_t f = 0; f <= nf; ++f)
    if (mesh.face_offsets[f] != 3 * f) return false;
  return true;
}

Bounds mesh_bounds(const PolygonMesh& mesh) {
  Bounds b;
  for (const auto& p : mesh.positions) b.add(p);
  return b;
}

}  // namespace pv
