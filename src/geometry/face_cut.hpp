// How a face of three or more corners is cut into triangles for drawing, the
// same for the flat vertex buffer and the indexed upload of polygon meshes:
// its Newell normal in double (triangle_normal, quad_normal or polygon_normal
// by its size), convex faces fanned as (0, i, i + 1), the others ear-clipped
// in the plane seen along the normal (geometry/triangulate.hpp).
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "geometry/face_normals.hpp"
#include "geometry/polygon_mesh.hpp"
#include "geometry/undrawn_triangles.hpp"

namespace pv {

struct FaceCut {
  FaceNormal normal;
  bool fanned = false;  // (0, i, i + 1) for i = 1 .. size - 2; else the ears hold the triangles
};

// A face's corner positions gathered for cut_face: on the stack up to four
// corners (most faces), in a vector it keeps for the larger ones.
class FacePoints {
 public:
  std::span<const glm::dvec3> gather(const glm::dvec3* pos, const std::uint32_t* corners, std::uint32_t n) {
    if (n <= small_.size()) {
      for (std::uint32_t k = 0; k < n; ++k) small_[k] = pos[corners[k]];
      return {small_.data(), n};
    }
    large_.clear();
    for (std::uint32_t k = 0; k < n; ++k) large_.push_back(pos[corners[k]]);
    return large_;
  }

 private:
  std::array<glm::dvec3, 4> small_;
  std::vector<glm::dvec3> large_;
};

// The cut of the face with corners pts (three or more). False when its normal
// is not finite or the cut would not give size - 2 triangles (a polygon with
// a repeated corner or one closed on its first, a triangle among them, an
// ear-clipped one that loses a corner): the flat vertex buffer's general path
// then draws it (ears then holds what it draws, nothing for a closed triangle).
bool cut_face(std::span<const glm::dvec3> pts, FaceCut& out, std::vector<std::uint32_t>& ears);

// A mesh's triangles: three indices into its positions each, and each
// one's face normal octahedrally encoded (encode_octahedral).
struct CutTriangles {
  std::unique_ptr<std::uint32_t[]> corners;  // 3 * count
  std::unique_ptr<glm::vec2[]> normals;      // count
  std::size_t count = 0;
};

// The triangles of a mesh whose every face has three or more corners, as
// the flat vertex buffer draws them, corner for corner: face after face, each
// in its cut's order; a face that cut_face refuses as the buffer's general
// path draws it (nothing for a normal that is not finite, else the ear
// clipper's fewer triangles). Two threads from kTwoThreadMinItems faces, each
// writing (and so faulting in) its own part of the arrays. False, the output
// then unspecified, only when a face has fewer than three corners.
//
// With a test (one frame's, geometry/undrawn_triangles.hpp), only the
// triangles it keeps are written, in their order, and *dropped counts the
// others: a triangle is tested before its normal is made, a quad as a whole
// first (UndrawnTest::quad), so a face that goes costs no normal, cut or
// write. The triangles kept are those the plain cut would keep.
bool cut_faces(const PolygonMesh& mesh, CutTriangles& out, const UndrawnTest* test = nullptr,
               UndrawnCount* dropped = nullptr);

// The first face of four or more corners that cut_face refuses (the flat
// buffer draws it as fewer than size - 2 triangles, or not at all), else
// face_count(): a mesh closed as its faces list it may be drawn with a hole
// there (a quad folded over seen along its normal loses one of its halves).
// Two threads from kTwoThreadMinItems faces when two_threads.
std::size_t first_face_drawn_short(const PolygonMesh& mesh, bool two_threads = true);

}  // namespace pv
