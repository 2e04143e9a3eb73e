// Bounding boxes of polygon meshes, and whether a mesh is all triangles.
#include "geometry/polygon_mesh.hpp"

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "base/parallel.hpp"

namespace pv {

double Bounds::radius() const { return empty() ? 0.0 : 0.5 * glm::length(hi - lo); }

bool all_triangles(const PolygonMesh& mesh) {
  const std::size_t nf = mesh.face_count();
  if (mesh.face_indices.size() != 3 * nf) return false;
  for (std::size_t f = 0; f <= nf; ++f)
    if (mesh.face_offsets[f] != 3 * f) return false;
  return true;
}

// Each half on its thread when large (a render asks for the bounds a few
// times, each a pass over every position), then the second half's
// box added to the first's: min and max keep the first of equal values, so
// this is the serial fold's box, bit for bit (-0 against +0 included).
Bounds mesh_bounds(const PolygonMesh& mesh) {
  const std::size_t n = mesh.positions.size(), mid = n / 2;
  const glm::dvec3* p = mesh.positions.data();
  Bounds part[2];
  in_two_parts(n, [&](int k) {
    Bounds b;  // a local, not part[k]: the two parts share a cache line
    for (std::size_t i = k ? mid : 0, e = k ? n : mid; i < e; ++i) b.add(p[i]);
    part[k] = b;
  });
  Bounds b = part[0];
  if (!part[1].empty()) {
    b.lo = glm::min(b.lo, part[1].lo);
    b.hi = glm::max(b.hi, part[1].hi);
  }
  return b;
}

}  // namespace pv
