// Cutting faces into triangles: one decision (cut_face) shared by the flat
// vertex buffer and the indexed upload of polygon meshes (cut_faces).
#include "geometry/face_cut.hpp"

#include <cstring>

#include "geometry/octahedral_normal.hpp"
#include "geometry/triangulate.hpp"
#include "base/parallel.hpp"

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
  // A triangle closed on its first corner ([a, b, a]) is, to the general
  // path, two points and no triangle: refused, with no ears, it gives none here either.
  if (n == 3 && pts[2] == pts[0]) {
    out.fanned = false;
    return false;
  }
  out.fanned = n == 3 || (n == 4 ? quad_is_convex(pts.first<4>(), out.normal.normal)
                                 : simple_and_convex(pts, out.normal.normal));
  if (out.fanned) return true;
  return triangulate_polygon(pts, out.normal.normal, ears) == n - 2;
}

bool cut_faces(const PolygonMesh& mesh, CutTriangles& out, const UndrawnTest* test, UndrawnCount* dropped) {
  const std::size_t nf = mesh.face_count();
  const std::uint32_t* off = mesh.face_offsets.data();
  for (std::size_t f = 0; f < nf; ++f)
    if (off[f + 1] - off[f] < 3) return false;
  const std::size_t count = mesh.face_indices.size() - 2 * nf;               // size - 2 each
  out.corners = std::make_unique_for_overwrite<std::uint32_t[]>(3 * count);  // untouched until written
  out.normals = std::make_unique_for_overwrite<glm::vec2[]>(count);
  if (test && !test->active()) test = nullptr;
  const std::uint32_t* idx = mesh.face_indices.data();
  const glm::dvec3* pos = mesh.positions.data();
  // Faces [begin, end) write their triangles from the first of face begin on; part k's counts.
  const std::size_t mid = nf / 2;
  UndrawnCount part[2];
  auto range = [&](std::size_t begin, std::size_t end, UndrawnCount& counts) -> void {
    UndrawnCount n;  // here, not in counts: the two parts' counts share a cache line
    FacePoints pts;
    std::vector<std::uint32_t> ears;
    FaceCut cut;
    std::size_t t = off[begin] - 2 * begin;  // the faces before gave size - 2 each
    for (std::size_t f = begin; f < end; ++f) {
      const std::uint32_t* corner = idx + off[f];
      const std::uint32_t size = off[f + 1] - off[f];
      if (test && size <= 4) {  // the whole face first
        const UndrawnTest::Verdict v =
            size == 3 ? test->triangle(corner[0], corner[1], corner[2]) : test->quad(corner);
        if (v != UndrawnTest::Verdict::Kept) {
          (v == UndrawnTest::Verdict::BackFace ? n.back_faces : n.no_centre) += size - 2;
          continue;
        }
      }
      const bool ok = cut_face(pts.gather(pos, corner, size), cut, ears);
      // Refused: what the flat buffer's general path draws of it, nothing for a
      // normal that is not finite, else the ear clipper's fewer triangles (in ears).
      if (!ok && cut.normal.non_finite) continue;
      const glm::vec2 e = encode_octahedral(cut.normal.normal);
      auto put = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (test && size > 3) {  // a triangle alone goes as its face went
          const UndrawnTest::Verdict v = test->triangle(a, b, c);
          if (v != UndrawnTest::Verdict::Kept) {
            ++(v == UndrawnTest::Verdict::BackFace ? n.back_faces : n.no_centre);
            return;
          }
        }
        std::uint32_t* tri = out.corners.get() + 3 * t;
        tri[0] = a, tri[1] = b, tri[2] = c;
        out.normals[t++] = e;
        ++n.kept;
      };
      if (cut.fanned) {
        for (std::uint32_t i = 1; i + 1 < size; ++i) put(corner[0], corner[i], corner[i + 1]);
      } else {
        for (std::size_t k = 0; k < ears.size(); k += 3)
          put(corner[ears[k]], corner[ears[k + 1]], corner[ears[k + 2]]);
      }
    }
    counts = n;
  };
  in_two_parts(nf, [&](int k) { k ? range(mid, nf, part[1]) : range(0, mid, part[0]); });
  // Part 1 wrote from its first face's first triangle on: its kept ones follow part 0's.
  const std::size_t t_mid = off[mid] - 2 * mid;
  if (part[1].kept && t_mid != part[0].kept) {
    std::memmove(out.corners.get() + 3 * part[0].kept, out.corners.get() + 3 * t_mid,
                 3 * part[1].kept * sizeof(std::uint32_t));
    std::memmove(out.normals.get() + part[0].kept, out.normals.get() + t_mid,
                 part[1].kept * sizeof(glm::vec2));
  }
  out.count = part[0].kept + part[1].kept;
  if (dropped)
    *dropped = {out.count, part[0].back_faces + part[1].back_faces, part[0].no_centre + part[1].no_centre};
  return true;
}

std::size_t first_face_drawn_short(const PolygonMesh& mesh, bool two_threads) {
  const std::size_t nf = mesh.face_count(), mid = nf / 2;
  std::size_t found[2] = {nf, nf};
  auto range = [&](std::size_t begin, std::size_t end) {
    FacePoints pts;
    std::vector<std::uint32_t> ears;
    FaceCut cut;
    const std::uint32_t* off = mesh.face_offsets.data();
    for (std::size_t f = begin; f < end; ++f) {
      const std::uint32_t n = off[f + 1] - off[f];
      if (n < 4) continue;  // a triangle is drawn whole
      if (!cut_face(pts.gather(mesh.positions.data(), mesh.face_indices.data() + off[f], n), cut, ears))
        return f;
    }
    return nf;
  };
  in_two_parts(
      nf, [&](int k) { found[k] = k ? range(mid, nf) : range(0, mid); }, two_threads);
  return std::min(found[0], found[1]);
}

}  // namespace pv
