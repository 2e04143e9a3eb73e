// The flat-shaded vertex buffer: every triangle vertex carries its polygon's
// normal; positions are relative to a local origin so float keeps precision.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/face_normals.hpp"
#include "geometry/polygon_mesh.hpp"

namespace pv {

struct FlatVertex {
  glm::vec3 position;  // world position minus the origin, float
  glm::vec3 normal;    // the polygon's unit normal; zero for a degenerate face
};
static_assert(sizeof(FlatVertex) == 24, "FlatVertex is uploaded as is");

struct FlatVertexBuffer {
  std::vector<FlatVertex> vertices;          // 3 per triangle
  std::vector<std::uint32_t> triangle_face;  // the face each triangle came from
  std::vector<FaceNormal> face_normals;      // one per face, double
  std::size_t triangle_count() const { return triangle_face.size(); }
};

// Computes face normals, triangulates every polygon and expands to flat vertices.
// Triangle meshes take a fast path (two threads above 200k faces) that keeps
// one triangle per face, collapsing a face with NaN/Inf coordinates to a zero
// triangle; other meshes drop such faces. A degenerate face is drawn with a
// zero normal (ambient only). Reusing out at the same size allocates nothing.
void build_flat_vertex_buffer(const PolygonMesh& mesh, const glm::dvec3& origin, FlatVertexBuffer& out,
                              NormalMethod method = NormalMethod::NewellDouble);

}  // namespace pv
