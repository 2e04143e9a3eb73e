// Loading GL through glad and checking GL errors.
#include "gl/gl.hpp"

#include <cstdio>
#include <cstdlib>

namespace pv::gl {

bool load(GLADloadfunc loader) { return gladLoadGL(loader) != 0; }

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
