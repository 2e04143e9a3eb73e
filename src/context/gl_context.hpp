// A GL 3.3 core context from somewhere (GLFW window, OSMesa, EGL surfaceless).
// The renderer sees only this: a loader, a framebuffer size and make-current.
#pragma once
#include <memory>
#include <stdexcept>
#include <string>

namespace pv {

// No GL context could be created: exit status 3, message says what was tried.
struct GlContextError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using GlProc = void (*)();
using GlLoader = GlProc (*)(const char* name);

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual const char* backend_name() const = 0;  // "osmesa", "egl", "glfw"
  virtual GlLoader loader() const = 0;           // for gladLoadGL
  virtual void make_current() = 0;
  // Leaves the calling thread with no current context, so that another thread can make it current.
  virtual void release_current() {}
  virtual int framebuffer_width() const = 0;   // the default framebuffer (offscreen: the
  virtual int framebuffer_height() const = 0;  // renderer draws into its own FBO anyway)
};

enum class OffscreenBackend { Auto, OSMesa, EGL };

// Parses "auto" | "osmesa" | "egl"; throws InputError otherwise.
OffscreenBackend parse_backend(const std::string& name);

// An offscreen context of at least width x height. Auto tries EGL, then
// OSMesa. Throws GlContextError listing each backend tried and why it failed.
std::unique_ptr<GlContext> create_offscreen_context(OffscreenBackend which, int width, int height);

std::unique_ptr<GlContext> create_osmesa_context(int width, int height);  // throws GlContextError
std::unique_ptr<GlContext> create_egl_context();                          // throws GlContextError

}  // namespace pv
