// OSMesa: a core-profile GL 3.3 context rendering into client memory.
#include <GL/osmesa.h>

#include <vector>

#include "context/gl_context.hpp"

namespace pv {
namespace {

class OSMesaContextImpl final : public GlContext {
 public:
  OSMesaContextImpl(int w, int h) : width_(w), height_(h), buffer_(std::size_t(w) * h * 4) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw GlContextError("osmesa: OSMesaCreateContextAttribs failed for GL 3.3 core");
    make_current();
  }
  ~OSMesaContextImpl() override { OSMesaDestroyContext(ctx_); }
  OSMesaContextImpl(const OSMesaContextImpl&) = delete;
  OSMesaContextImpl& operator=(const OSMesaContextImpl&) = delete;

  const char* backend_name() const override { return "osmesa"; }
  GlLoader loader() const override {
    return [](const char* name) -> GlProc { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); };
  }
  void make_current() override {
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
      throw GlContextError("osmesa: OSMesaMakeCurrent failed");
  }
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
