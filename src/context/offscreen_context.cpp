// Choosing an offscreen backend: EGL first (the path forward), then OSMesa.
#include "context/gl_context.hpp"
#include "base/input_error.hpp"

namespace pv {

OffscreenBackend parse_backend(const std::string& name) {
  if (name == "auto") return OffscreenBackend::Auto;
  if (name == "osmesa") return OffscreenBackend::OSMesa;
  if (name == "egl") return OffscreenBackend::EGL;
  throw InputError("", "--backend", "expected auto, osmesa or egl, got '" + name + "'");
}

std::unique_ptr<GlContext> create_offscreen_context(OffscreenBackend which, int width, int height) {
  std::string tried;
  auto attempt = [&](auto&& make) -> std::unique_ptr<GlContext> {
    try {
      return make();
    } catch (const GlContextError& e) {
      tried += (tried.empty() ? "" : "; ") + std::string(e.what());
      return nullptr;
    }
  };
  std::unique_ptr<GlContext> ctx;
  if (which != OffscreenBackend::OSMesa) ctx = attempt([] { return create_egl_context(); });
  if (!ctx && which != OffscreenBackend::EGL)
    ctx = attempt([&] { return create_osmesa_context(width, height); });
  if (!ctx) throw GlContextError("no GL 3.3 core context could be created (tried " + tried + ")");
  return ctx;
}

}  // namespace pv
