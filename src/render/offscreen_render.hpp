// One offscreen render of a scene: context, renderer, framebuffer, read-back.
#pragma once
#include <cstdint>
#include <functional>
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
  // Later renders draw width x height images with the same context and renderer
  // (with the context current: the old framebuffer is deleted).
  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  // Uploads (when upload is true), draws and reads back. draw_ms covers the
  // frame up to glFinish, less the waits that stats report on their own
  // (analysis_wait_ms, program_ms, jit_ms).
  OffscreenImage render(const Scene& scene, const FrameOptions& opt = {}, bool upload = true);
  // The one frame of a scene handed over (Renderer::draw_once): its meshes
  // are consumed or freed where the frame's plan allows. draw_ms as above,
  // less the upload's normals_ms, upload_ms and undrawn_ms too.
  OffscreenImage render_once(Scene&& scene, const FrameOptions& opt = {});
  // The depth buffer of later renders (32-bit float unless asked otherwise; the bench compares).
  void set_depth_format(DepthFormat format) { depth_format_ = format; }

  // The same image drawn in bands of band_rows full-width rows, each handed to
  // sink (3 bytes per pixel, rows from the top) as soon as it is read back:
  // memory holds one band, never the whole image. The result has no pixels;
  // its stats are the first band's, draw_ms and readback_ms the sums.
  using BandSink = std::function<void(const std::uint8_t* pixels, int first_row, int rows)>;
  OffscreenImage render_bands(const Scene& scene, int band_rows, const BandSink& sink,
                              const FrameOptions& opt = {});

 private:
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Renderer> renderer_;
  int width_, height_;
  DepthFormat depth_format_ = DepthFormat::Float32;
  std::unique_ptr<gl::OffscreenFramebuffer> framebuffer_;  // kept between renders of the same sample count
  // Binds a width_ x rows framebuffer of the scene's sample count.
  gl::OffscreenFramebuffer& bind_framebuffer(const Scene& scene, int rows);
  // Draws (draw(fb)) and reads back one frame of width_ x height_.
  template <typename Draw>
  OffscreenImage render_frame(const Scene& scene, Draw draw);
};

// The driver profile a context of this backend is expected to give, before
// one exists (the renderer takes the real one from GL_RENDERER): Mesa's
// software rasteriser, which OSMesa always is and EGL is without a GPU.
DriverProfile expected_driver(OffscreenBackend backend);

// Images above this many pixels are rendered and encoded in bands.
inline constexpr long long kBandedImagePixels = 4ll << 20;
// Rows per band for a width-pixel-wide image: about 4 MPixel per band.
int band_rows_for(int width);

// The frame options a scene file asks for (docs/contract.md, Scene files): its
// view, the light that view shows, and its I_a, I_d, I_s switches.
FrameOptions scene_frame_options(const Scene& scene);

// Whether render_png draws a width x height image in bands.
bool drawn_in_bands(int width, int height, int band_rows = 0);

// Renders scene (with scene_frame_options) and writes it as a PNG at path (io/output_file.hpp: the old
// file survives any failure); in bands of band_rows rows when band_rows > 0,
// else when the image exceeds kBandedImagePixels. encode_ms: PNG time.
OffscreenImage render_png(OffscreenSession& session, const Scene& scene, const std::string& path,
                          double& encode_ms, int band_rows = 0);
// The same for a scene handed over: a single image is its one frame
// (OffscreenSession::render_once), which may consume its meshes; bands draw them again.
OffscreenImage render_png(OffscreenSession& session, Scene&& scene, const std::string& path,
                          double& encode_ms, int band_rows = 0);

}  // namespace pv
