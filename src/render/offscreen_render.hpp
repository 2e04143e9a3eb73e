// One offscreen render of a scene: context, renderer, framebuffer, read-back.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "context/gl_context.hpp"
#include "gl/framebuffer.hpp"
#include "render/renderer.hpp"

namespace pv {

struct OffscreenImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb8;  // rows from the top
  std::string backend;             // which context produced it
  std::string gl_description;
  RenderStats stats;
  double draw_ms = 0, readback_ms = 0;
};

// A context plus a renderer that can draw several frames of one scene.
class OffscreenSession {
 public:
  OffscreenSession(OffscreenBackend backend, int width, int height);
  ~OffscreenSession();
  Renderer& renderer() { return *renderer_; }
  GlContext& context() { return *context_; }
  // Uploads (when upload is true), draws and reads back. draw_ms covers the
  // frame up to glFinish, less the waits that stats report on their own
  // (analysis_wait_ms, program_ms, jit_ms).
  OffscreenImage render(const Scene& scene, const FrameOptions& opt = {}, bool upload = true);
  // The depth buffer of later renders (32-bit float unless asked otherwise; the bench compares).
  void set_depth_format(DepthFormat format) { depth_format_ = format; }

 private:
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Renderer> renderer_;
  int width_, height_;
  DepthFormat depth_format_ = DepthFormat::Float32;
  std::unique_ptr<gl::OffscreenFramebuffer> framebuffer_;  // kept between renders of the same sample count
};

}  // namespace pv
