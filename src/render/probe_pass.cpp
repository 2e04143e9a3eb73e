// Line segments over the image: arrow geometry and the GL pass that draws them.
#include "render/probe_pass.hpp"
#include "gl/gl.hpp"

#include <string_view>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace pv::shaders {
extern const std::string_view lines_vert, lines_frag;
}

namespace pv {

void append_arrow(std::vector<OverlayVertex>& out, const glm::dvec3& from, const glm::dvec3& dir, double len,
                  const glm::vec3& colour, const glm::dvec3& origin) {
  const double n = glm::length(dir);
  if (!(n > 0.0) || !(len > 0.0)) return;
  const glm::dvec3 d = dir / n;
  const glm::dvec3 tip = from + d * len;
  // Two head strokes in a plane containing d, 15% of the length back from the tip.
  glm::dvec3 side = glm::cross(d, glm::abs(d.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0));
  side = glm::normalize(side) * (0.06 * len);
  const glm::dvec3 back = tip - d * (0.15 * len);
  const auto push = [&](const glm::dvec3& a, const glm::dvec3& b) {
    out.push_back({glm::vec3(a - origin), colour});
    out.push_back({glm::vec3(b - origin), colour});
  };
  push(from, tip);
  push(tip, back + side);
  push(tip, back - side);
}

void LinePass::draw(gl::ProgramCache& programs, const glm::mat4& view_projection,
                    std::span<const OverlayVertex> lines, bool depth_test) {
  if (lines.empty()) return;
  static const gl::ProgramSource src{"lines", {shaders::lines_vert}, {shaders::lines_frag}};
  if (!vao_) {
    vao_ = gl::make_vertex_array();
    vbo_ = gl::make_buffer();
    glBindVertexArray(vao_.get());
    glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                          reinterpret_cast<const void*>(sizeof(glm::vec3)));
  }
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size_bytes()), lines.data(), GL_STREAM_DRAW);
  const GLuint prog = programs.get(src, {});
  glUseProgram(prog);
  glUniformMatrix4fv(glGetUniformLocation(prog, "u_view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  if (!depth_test) glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size()));
  glEnable(GL_DEPTH_TEST);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace pv
