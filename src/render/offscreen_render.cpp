// Offscreen rendering into a framebuffer object and reading it back.
#include "render/offscreen_render.hpp"

#include <chrono>

#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"

namespace pv {

OffscreenSession::OffscreenSession(OffscreenBackend backend, int width, int height)
    : width_(width), height_(height) {
  context_ = create_offscreen_context(backend, 16, 16);  // drawing goes to our own FBO
  renderer_ = std::make_unique<Renderer>(context_->loader());
}

OffscreenSession::~OffscreenSession() {
  framebuffer_.reset();  // GL objects go before the context
  renderer_.reset();
  context_.reset();
}

OffscreenImage OffscreenSession::render(const Scene& scene, const FrameOptions& opt, bool upload) {
  using clock = std::chrono::steady_clock;
  context_->make_current();
  if (upload) renderer_->upload(scene);
  const int samples = scene.render.msaa_samples > 1 ? scene.render.msaa_samples : 0;
  if (!framebuffer_ || framebuffer_->samples() != samples || framebuffer_->depth_format() != depth_format_)
    framebuffer_ = std::make_unique<gl::OffscreenFramebuffer>(width_, height_, samples, false, depth_format_);
  gl::OffscreenFramebuffer& fb = *framebuffer_;
  fb.bind_for_drawing();
  const auto t0 = clock::now();
  renderer_->draw(scene, effective_camera(scene), width_, height_, opt);
  glFinish();
  const auto t1 = clock::now();
  OffscreenImage img;
  img.rgb8 = fb.read_rgb8();
  const auto t2 = clock::now();
  img.width = width_;
  img.height = height_;
  img.backend = context_->backend_name();
  img.gl_description = renderer_->gl_description();
  img.stats = renderer_->stats();
  // The frame alone: waiting for the culling proof, compiling and llvmpipe's
  // code generation are reported on their own (stats).
  img.draw_ms = std::chrono::duration<double, std::milli>(t1 - t0).count() - img.stats.analysis_wait_ms -
                img.stats.program_ms - img.stats.jit_ms;
  img.readback_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  return img;
}

}  // namespace pv
