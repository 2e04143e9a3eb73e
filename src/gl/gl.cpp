// Loading GL through glad and checking GL errors.
#include "gl/gl.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace pv::gl {

bool load(GLADloadfunc loader) { return gladLoadGL(loader) != 0; }

bool has_clip_control() {
  // A 4.5 context offers it in core, which glad 3.3 does not check; Mesa lists the extension in both cases.
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  const bool core = major > 4 || (major == 4 && minor >= 5);
  return (GLAD_GL_ARB_clip_control || core) && glad_glClipControl != nullptr;
}

bool has_rgb32_buffer_textures() {
  GLint major = 0, count = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  if (major >= 4) return true;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const auto* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
    if (name && std::strcmp(name, "GL_ARB_texture_buffer_object_rgb32") == 0) return true;
  }
  return false;
}

std::string describe_context() {
  auto str = [](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(glGetString(e));
    return std::string(s ? s : "?");
  };
  return "OpenGL " + str(GL_VERSION) + ": " + str(GL_RENDERER);
}

void check_error(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    std::fprintf(stderr, "phongview: GL error 0x%04x at %s\n", e, where);
    std::abort();
  }
}

}  // namespace pv::gl
