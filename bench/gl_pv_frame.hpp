// What the GL benchmarks share: the sphere scene, phongview's renderer on its
// own offscreen context and framebuffer, and the median of a run.
#pragma once
#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"
#include "geometry/uv_sphere.hpp"
#include "render/draw_chunk_tuner.hpp"
#include "render/renderer.hpp"

namespace pv::bench {

inline constexpr int kW = 1280, kH = 720;

inline Scene sphere_scene(std::size_t triangles, double specular) {
  Scene s;
  SceneObject o;
  o.name = "sphere";
  o.mesh = uv_sphere_of_about(triangles);
  o.material.ambient = rgb(0.1);
  o.material.diffuse = rgb(0.7, 0.5, 0.3);
  o.material.specular = rgb(specular);
  o.material.shininess = 32;
  s.objects.push_back(std::move(o));
  PhongLight l;
  l.position = {2, 3, 4};
  l.ambient = rgb(0.2);
  l.diffuse = rgb(1);
  l.specular = rgb(1);
  s.lights.push_back(l);
  return s;  // auto-framed camera, outside the sphere
}

// phongview's renderer on its own offscreen context and framebuffer.
class PvFrame {
 public:
  // change(driver) adjusts the driver profile the renderer picked before the upload.
  template <class Change>
  PvFrame(OffscreenBackend backend, const Scene& scene, Change change)
      : context_(create_offscreen_context(backend, 16, 16)), renderer_(context_->loader()), fb_(kW, kH) {
    DriverProfile driver = renderer_.driver();
    change(driver);
    renderer_.set_driver(driver);
    renderer_.upload(scene);
  }
  PvFrame(OffscreenBackend backend, const Scene& scene) : PvFrame(backend, scene, [](DriverProfile&) {}) {}
  Renderer& renderer() { return renderer_; }
  double draw(const Scene& scene, const FrameOptions& opt) {
    context_->make_current();
    fb_.bind_for_drawing();
    const auto t0 = std::chrono::steady_clock::now();
    renderer_.draw(scene, effective_camera(scene), kW, kH, opt);
    glFinish();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  const RenderStats& stats() const { return renderer_.stats(); }
  // Calls draw_each() until the renderer's draw-chunk
  // rounds are over (render/draw_chunk_tuner.hpp), as they are in the
  // viewer's first frames: the timed frames after it draw with the chunk kept.
  // draw_each draws one frame of each kind the benchmark times.
  template <class DrawEach>
  static void settle(DrawEach draw_each) {
    for (int k = 0; k <= DriverProfile::llvmpipe().tuning.probe_frames(); ++k) draw_each();
  }
  std::vector<std::uint8_t> read_rgb8() {
    context_->make_current();
    return fb_.read_rgb8();
  }

 private:
  std::unique_ptr<GlContext> context_;
  Renderer renderer_;
  gl::OffscreenFramebuffer fb_;
};

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace pv::bench
