// The one include of the glad GL 3.3 core loader (with ARB_clip_control), plus GL error checking.
#pragma once
#include <glad/gl.h>

#include <string>

namespace pv::gl {

// Loads GL entry points through the context's loader; returns false on failure.
bool load(GLADloadfunc loader);

// Whether glClipControl can be called: GL 4.5, or GL_ARB_clip_control (after load()).
bool has_clip_control();

// Whether a buffer texture may have the GL_RGB32F format (one texel per vec3):
// GL 4.0, or GL_ARB_texture_buffer_object_rgb32 (after load()).
bool has_rgb32_buffer_textures();

// "OpenGL 3.3 core: llvmpipe (LLVM 15.0.6, 256 bits)" style description.
std::string describe_context();

// In debug builds, aborts with the GL error and where it happened.
void check_error(const char* where);

}  // namespace pv::gl

#ifdef NDEBUG
#define PV_GL_CHECK(where) ((void)0)
#else
#define PV_GL_CHECK(where) ::pv::gl::check_error(where)
#endif
