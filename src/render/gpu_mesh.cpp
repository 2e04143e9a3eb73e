// Uploading flat vertex buffers.
#include "render/gpu_mesh.hpp"

#include <cstddef>

namespace pv {

GpuMesh::GpuMesh(const PolygonMesh& mesh, const glm::dvec3& origin) : origin_(origin) {
  FlatVertexBuffer flat;
  build_flat_vertex_buffer(mesh, origin, flat);
  triangles_ = flat.triangle_count();
  triangle_face_ = std::move(flat.triangle_face);
  face_normals_ = std::move(flat.face_normals);
  face_centroids_.resize(mesh.face_count());
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    glm::dvec3 c(0.0);
    const auto idx = mesh.face(f);
    for (auto i : idx) c += mesh.positions[i];
    face_centroids_[f] = idx.empty() ? c : c / static_cast<double>(idx.size());  // vertex average
  }
  vao_ = gl::make_vertex_array();
  vbo_ = gl::make_buffer();
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(flat.vertices.size() * sizeof(FlatVertex)),
               flat.vertices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(FlatVertex),
                        reinterpret_cast<const void*>(offsetof(FlatVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(FlatVertex),
                        reinterpret_cast<const void*>(offsetof(FlatVertex, normal)));
  glVertexAttrib3f(2, 0.f, 0.f, 0.f);
  glBindVertexArray(0);
  PV_GL_CHECK("GpuMesh upload");
}

void GpuMesh::ensure_centroids() {
  if (centroid_vbo_) return;
  std::vector<glm::vec3> per_vertex;
  per_vertex.reserve(triangles_ * 3);
  for (auto f : triangle_face_) {
    const glm::vec3 c(face_centroids_[f] - origin_);
    per_vertex.insert(per_vertex.end(), {c, c, c});
  }
  centroid_vbo_ = gl::make_buffer();
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, centroid_vbo_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(per_vertex.size() * sizeof(glm::vec3)), per_vertex.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glBindVertexArray(0);
}

void GpuMesh::draw() const {
  glBindVertexArray(vao_.get());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangles_ * 3));
}

}  // namespace pv
