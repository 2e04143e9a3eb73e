// Comparing the current view with the reference renderer.
#include "render/view_compare.hpp"

#include <chrono>

#include "gl/framebuffer.hpp"
#include "reference/reference_renderer.hpp"
#include "gl/gl.hpp"

namespace pv {

ViewComparison compare_view_with_reference(Renderer& renderer, const Scene& scene, const Camera& camera,
                                           const FrameOptions& options, int width, int height) {
  GLint previous_fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_fbo);
  Scene view = scene;
  view.camera = camera;
  view.has_camera = true;
  view.render.show_normals = false;  // the lit pass only
  view.render.show_edges = false;
  FrameOptions opt = options;
  opt.view = ViewMode::Lit;
  std::vector<std::uint8_t> rendered;
  {
    gl::OffscreenFramebuffer fb(width, height, view.render.msaa_samples);
    fb.bind_for_drawing();
    renderer.draw(view, camera, width, height, opt);
    rendered = fb.read_rgb8();
  }
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous_fbo));
  glViewport(0, 0, width, height);

  ViewComparison out;
  const auto t0 = std::chrono::steady_clock::now();
  ReferenceOptions ref_opt;
  ref_opt.terms = options.terms;
  const ReferenceImage ref = render_reference(view, width, height, ref_opt);
  out.reference_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  out.stats = compare_to_reference(ref, rendered);
  return out;
}

}  // namespace pv
