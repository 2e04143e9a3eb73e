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
#include "render/second_half.hpp"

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
  // (analysis_wait_ms, program_ms, jit_ms, and a consuming upload's normals_ms
  // and upload_ms: RenderStats::upload_in_frame).
  OffscreenImage render(const Scene& scene, const FrameOptions& opt = {}, bool upload = true);
  // The helper context that may draw half of a large single frame (FrameOptions::second_half), made on
  // first use; render() merges its half into the image it reads back.
  SecondHalf& second_half();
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
  std::unique_ptr<SecondHalf> second_half_;
  int width_, height_;
  DepthFormat depth_format_ = DepthFormat::Float32;
  std::unique_ptr<gl::OffscreenFramebuffer> framebuffer_;  // kept between renders of the same sample count
  // Binds a width_ x rows framebuffer of the scene's sample count.
  gl::OffscreenFramebuffer& bind_framebuffer(const Scene& scene, int rows);
};

// Images above this many pixels are rendered and encoded in bands.
inline constexpr long long kBandedImagePixels = 4ll << 20;
// Rows per band for a width-pixel-wide image: about 4 MPixel per band.
int band_rows_for(int width);

// The frame options a scene file asks for (docs/contract.md, Scene files): its
// view, the light that view shows, and its I_a, I_d, I_s switches.
FrameOptions scene_frame_options(const Scene& scene);

// Renders scene (with scene_frame_options) and writes it as a PNG at path (scene/output_file.hpp: the old
// file survives any failure); in bands of band_rows rows when band_rows > 0,
// else when the image exceeds kBandedImagePixels. encode_ms: PNG time.
// release_geometry (the same scene): a single image frees its CPU meshes once
// they are no longer needed (FrameOptions::release_geometry); bands draw them again.
OffscreenImage render_png(OffscreenSession& session, const Scene& scene, const std::string& path,
                          double& encode_ms, int band_rows = 0, Scene* release_geometry = nullptr);

}  // namespace pv
