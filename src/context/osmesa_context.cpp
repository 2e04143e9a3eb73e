// OSMesa: a core-profile GL 3.3 context rendering into client memory.
// libOSMesa is opened on first use, not linked: it pulls in LLVM, whose
// loading at start-up would cost every run its memory and time, also the
// runs on EGL that never use it.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <string>
#include <vector>

#include "context/gl_context.hpp"

namespace pv {
namespace {

// The four entry points phongview uses, resolved from libOSMesa.so.8.
struct OSMesaApi {
  decltype(&OSMesaCreateContextAttribs) create = nullptr;
  decltype(&OSMesaDestroyContext) destroy = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc = nullptr;
};

const OSMesaApi& osmesa_api() {
  static const OSMesaApi api = [] {
    OSMesaApi a;
    void* lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!lib) lib = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
    if (!lib) return a;  // kept open for the process: GL objects outlive contexts
    a.create = reinterpret_cast<decltype(a.create)>(dlsym(lib, "OSMesaCreateContextAttribs"));
    a.destroy = reinterpret_cast<decltype(a.destroy)>(dlsym(lib, "OSMesaDestroyContext"));
    a.make_current = reinterpret_cast<decltype(a.make_current)>(dlsym(lib, "OSMesaMakeCurrent"));
    a.get_proc = reinterpret_cast<decltype(a.get_proc)>(dlsym(lib, "OSMesaGetProcAddress"));
    return a;
  }();
  return api;
}

class OSMesaContextImpl final : public GlContext {
 public:
  OSMesaContextImpl(int w, int h) : width_(w), height_(h), buffer_(std::size_t(w) * h * 4) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           8,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    const OSMesaApi& api = osmesa_api();
    if (!api.create || !api.destroy || !api.make_current || !api.get_proc)
      throw GlContextError(std::string("osmesa: libOSMesa.so.8 could not be loaded: ") +
                           (dlerror() ? "missing entry points" : "not installed (libosmesa6)"));
    ctx_ = api.create(attribs, nullptr);
    if (!ctx_) throw GlContextError("osmesa: OSMesaCreateContextAttribs failed for GL 3.3 core");
    make_current();
  }
  ~OSMesaContextImpl() override { osmesa_api().destroy(ctx_); }
  OSMesaContextImpl(const OSMesaContextImpl&) = delete;
  OSMesaContextImpl& operator=(const OSMesaContextImpl&) = delete;

  const char* backend_name() const override { return "osmesa"; }
  GlLoader loader() const override {
    return [](const char* name) -> GlProc { return reinterpret_cast<GlProc>(osmesa_api().get_proc(name)); };
  }
  void make_current() override {
    if (!osmesa_api().make_current(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
      throw GlContextError("osmesa: OSMesaMakeCurrent failed");
  }
  void release_current() override { osmesa_api().make_current(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }
  int framebuffer_width() const override { return width_; }
  int framebuffer_height() const override { return height_; }

 private:
  OSMesaContext ctx_ = nullptr;
  int width_, height_;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context(int width, int height) {
  return std::make_unique<OSMesaContextImpl>(width, height);
}

}  // namespace pv
