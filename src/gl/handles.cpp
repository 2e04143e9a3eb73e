// The GL calls behind the RAII handles of handles.hpp.
#include "gl/handles.hpp"

#include <type_traits>

#include "gl/gl.hpp"

namespace pv::gl {

static_assert(std::is_same_v<Id, GLuint>, "gl::Id must be GLuint");

void delete_buffer(Id id) { glDeleteBuffers(1, &id); }
void delete_vertex_array(Id id) { glDeleteVertexArrays(1, &id); }
void delete_texture(Id id) { glDeleteTextures(1, &id); }
void delete_renderbuffer(Id id) { glDeleteRenderbuffers(1, &id); }
void delete_framebuffer(Id id) { glDeleteFramebuffers(1, &id); }
void delete_program(Id id) { glDeleteProgram(id); }
void delete_shader(Id id) { glDeleteShader(id); }

Buffer make_buffer() {
  GLuint id = 0;
  glGenBuffers(1, &id);
  return Buffer(id);
}
VertexArray make_vertex_array() {
  GLuint id = 0;
  glGenVertexArrays(1, &id);
  return VertexArray(id);
}
Renderbuffer make_renderbuffer() {
  GLuint id = 0;
  glGenRenderbuffers(1, &id);
  return Renderbuffer(id);
}
Framebuffer make_framebuffer() {
  GLuint id = 0;
  glGenFramebuffers(1, &id);
  return Framebuffer(id);
}

}  // namespace pv::gl
