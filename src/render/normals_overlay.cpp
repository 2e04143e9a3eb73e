// The normals overlay pass: an arrow per face, drawn only when shown.
#include "render/normals_overlay.hpp"

#include <string_view>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "render/renderer.hpp"

namespace pv::shaders {
extern const std::string_view lines_vert, lines_frag;
}

namespace pv {

static const gl::ProgramSource& lines_source() {
  static const gl::ProgramSource src{"lines", {shaders::lines_vert}, {shaders::lines_frag}};
  return src;
}

void NormalsOverlay::draw(Renderer& r, const Scene& scene, const Camera& camera) {
  // One line per face from its centroid along its normal; green when the face
  // turns its front to the camera, red when its back; degenerate faces get a yellow tick.
  struct LineVertex { glm::vec3 p, c; };
  std::vector<LineVertex> lines;
  const double len = scene.render.normals_length * r.scene_radius();
  const glm::dvec3 origin = r.origin();
  for (const auto& m : r.meshes()) {
    for (std::size_t f = 0; f < m.face_count(); ++f) {
      const glm::dvec3 c = m.face_centroids()[f];
      const FaceNormal& fn = m.face_normals()[f];
      glm::dvec3 tip = c + fn.normal * len;
      glm::vec3 colour(1.0f, 0.9f, 0.1f);
      if (fn.degenerate) tip = c + glm::dvec3(len * 0.2, len * 0.2, 0.0);
      else colour = glm::dot(fn.normal, camera.eye - c) >= 0.0 ? glm::vec3(0.2f, 0.9f, 0.3f) : glm::vec3(0.95f, 0.2f, 0.2f);
      lines.push_back({glm::vec3(c - origin), colour});
      lines.push_back({glm::vec3(tip - origin), colour});
    }
  }
  if (!vao_) {
    vao_ = gl::make_vertex_array();
    vbo_ = gl::make_buffer();
    glBindVertexArray(vao_.get());
    glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex), reinterpret_cast<const void*>(sizeof(glm::vec3)));
  }
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(LineVertex)), lines.data(), GL_STREAM_DRAW);
  const GLuint prog = r.programs().get(lines_source(), {});
  glUseProgram(prog);
  glUniformMatrix4fv(glGetUniformLocation(prog, "u_view_projection"), 1, GL_FALSE, glm::value_ptr(r.view_projection()));
  glDisable(GL_CULL_FACE);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size()));
}

}  // namespace pv
