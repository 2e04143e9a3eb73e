// Cutting faces into triangles: one decision (cut_face) shared by the flat
// vertex buffer and the indexed upload of polygon meshes (cut_faces).
#include "geometry/face_cut.hpp"

#include <array>

#include "geometry/octahedral_normal.hpp"
#include "geometry/triangulate.hpp"
#include "geometry/two_halves.hpp"

namespace pv {
namespace {

// The largest polygon fanned without the ear clipper's check of its fan (a
// stack array of its corners in the flat buffer's direct fan).
constexpr std::size_t kMaxDirectFan = 64;

// A polygon of five or more corners, none equal to the next (nor the last to
// the first), that polygon_is_convex accepts: triangulate_polygon would fan it as (0, i, i + 1).
bool simple_and_convex(std::span<const glm::dvec3> pts, const glm::dvec3& normal) {
  const std::size_t n = pts.size();
  if (n < 5 || n > kMaxDirectFan || pts[n - 1] == pts[0]) return false;
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (pts[i] == pts[i + 1]) return false;
  return polygon_is_convex(pts, normal);
}

}  // namespace

bool cut_face(std::span<const glm::dvec3> pts, FaceCut& out, std::vector<std::uint32_t>& ears) {
  const std::size_t n = pts.size();
  ears.clear();
  if (n < 3) return false;
  if (n == 3) out.normal = triangle_normal(pts[0], pts[1], pts[2]);
  else if (n == 4) out.normal = quad_normal(pts[0], pts[1], pts[2], pts[3]);  // face_normals' choice
  else out.normal = polygon_normal(pts);
  if (out.normal.non_finite) return false;
  out.fanned = n == 3 || (n == 4 ? quad_is_convex(pts.first<4>(), out.normal.normal)
                                 : simple_and_convex(pts, out.normal.normal));
  if (out.fanned) return true;
  return triangulate_polygon(pts, out.normal.normal, ears) == n - 2;
}

bool cut_faces(const PolygonMesh& mesh, std::vector<std::uint32_t>& triangles,
               std::vector<glm::vec2>& normals) {
  const std::size_t nf = mesh.face_count();
  const std::uint32_t* off = mesh.face_offsets.data();
  for (std::size_t f = 0; f < nf; ++f)
    if (off[f + 1] - off[f] < 3) return false;
  const std::size_t count = mesh.face_indices.size() - 2 * nf;  // size - 2 each
  triangles.resize(3 * count);
  normals.resize(count);
  const std::uint32_t* idx = mesh.face_indices.data();
  const glm::dvec3* pos = mesh.positions.data();
  return in_two_halves(nf, [&](std::size_t begin, std::size_t end) {
    std::vector<glm::dvec3> pts;
    std::vector<std::uint32_t> ears;
    FaceCut cut;
    for (std::size_t f = begin; f < end; ++f) {
      const std::uint32_t* corner = idx + off[f];
      const std::uint32_t n = off[f + 1] - off[f];
      bool ok = false;
      if (n == 3) {
        const std::array<glm::dvec3, 3> p = {pos[corner[0]], pos[corner[1]], pos[corner[2]]};
        ok = cut_face(p, cut, ears);
      } else if (n == 4) {
        const std::array<glm::dvec3, 4> p = {pos[corner[0]], pos[corner[1]], pos[corner[2]], pos[corner[3]]};
        ok = cut_face(p, cut, ears);
      } else {
        pts.clear();
        for (std::uint32_t k = 0; k < n; ++k) pts.push_back(pos[corner[k]]);
        ok = cut_face(pts, cut, ears);
      }
      if (!ok) return false;
      const std::size_t t = off[f] - 2 * f;  // the faces before gave size - 2 each
      std::uint32_t* out = triangles.data() + 3 * t;
      if (cut.fanned) {
        for (std::uint32_t i = 1; i + 1 < n; ++i, out += 3)
          out[0] = corner[0], out[1] = corner[i], out[2] = corner[i + 1];
      } else {
        for (std::size_t k = 0; k < ears.size(); ++k) out[k] = corner[ears[k]];
      }
      const glm::vec2 e = encode_octahedral(cut.normal.normal);
      for (std::size_t k = t; k < t + n - 2; ++k) normals[k] = e;
    }
    return true;
  });
}

}  // namespace pv
