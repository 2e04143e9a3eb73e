// One object's geometry on the GPU: the flat vertex buffer and, on demand,
// the per-vertex face centroids that per-face shading reads.
#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/flat_vertex_buffer.hpp"
#include "gl/handles.hpp"

namespace pv {

class GpuMesh {
 public:
  GpuMesh(const PolygonMesh& mesh, const glm::dvec3& origin);
  void draw() const;
  void ensure_centroids();  // builds attribute 2 the first time per-face shading asks
  std::size_t triangle_count() const { return triangles_; }
  std::size_t face_count() const { return face_centroids_.size(); }
  const std::vector<glm::dvec3>& face_centroids() const { return face_centroids_; }  // world space
  const std::vector<FaceNormal>& face_normals() const { return face_normals_; }

 private:
  gl::VertexArray vao_;
  gl::Buffer vbo_, centroid_vbo_;
  std::size_t triangles_ = 0;
  std::vector<std::uint32_t> triangle_face_;
  std::vector<glm::dvec3> face_centroids_;
  std::vector<FaceNormal> face_normals_;
  glm::dvec3 origin_;
};

}  // namespace pv
