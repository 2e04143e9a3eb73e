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

namespace {
// One glGen* call for one object, wrapped in its handle.
template <class H>
H make_one(void (*gen)(GLsizei, GLuint*)) {
  GLuint id = 0;
  gen(1, &id);
  return H(id);
}
}  // namespace

Buffer make_buffer() { return make_one<Buffer>(glGenBuffers); }
VertexArray make_vertex_array() { return make_one<VertexArray>(glGenVertexArrays); }
Renderbuffer make_renderbuffer() { return make_one<Renderbuffer>(glGenRenderbuffers); }
Framebuffer make_framebuffer() { return make_one<Framebuffer>(glGenFramebuffers); }

}  // namespace pv::gl
