// How a face of three or more corners is cut into triangles for drawing, the
// same for the flat vertex buffer and the indexed upload of polygon meshes:
// its Newell normal in double (triangle_normal, quad_normal or polygon_normal
// by its size), convex faces fanned as (0, i, i + 1), the others ear-clipped
// in the plane seen along the normal (geometry/triangulate.hpp).
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "geometry/face_normals.hpp"
#include "geometry/polygon_mesh.hpp"

namespace pv {

struct FaceCut {
  FaceNormal normal;
  bool fanned = false;  // (0, i, i + 1) for i = 1 .. size - 2; else the ears hold the triangles
};

// The cut of the face with corners pts (three or more). False when its normal
// is not finite or the cut would not give size - 2 triangles (a polygon with
// a repeated corner or one closed on its first, an ear-clipped one that loses
// a corner): the flat vertex buffer's general path then draws it.
bool cut_face(std::span<const glm::dvec3> pts, FaceCut& out, std::vector<std::uint32_t>& ears);

// The triangles of a mesh whose every face has three or more corners and
// cut_face accepts, as indices into its positions: face after face, each in
// its cut's order (what the flat vertex buffer draws, corner for corner),
// with each triangle's face normal octahedrally encoded (encode_octahedral).
// Two threads from kTwoHalvesMinItems faces. False, the outputs then
// unspecified, when a face has fewer than three corners or is refused.
bool cut_faces(const PolygonMesh& mesh, std::vector<std::uint32_t>& triangles,
               std::vector<glm::vec2>& normals);

}  // namespace pv
