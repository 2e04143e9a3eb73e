// Offscreen rendering into a framebuffer object and reading it back.
#include "render/offscreen_render.hpp"

#include <algorithm>
#include <chrono>

#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"
#include "render/png_write.hpp"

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

template <typename Draw>
OffscreenImage OffscreenSession::render_frame(const Scene& scene, Draw draw) {
  using clock = std::chrono::steady_clock;
  gl::OffscreenFramebuffer& fb = bind_framebuffer(scene, height_);
  const auto t0 = clock::now();
  draw();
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
  // The frame alone: waiting for the culling proof, compiling and the warm-up
  // draw are reported on their own (stats), and so is an upload made in the frame.
  img.draw_ms = std::chrono::duration<double, std::milli>(t1 - t0).count() - img.stats.analysis_wait_ms -
                img.stats.program_ms - img.stats.jit_ms;
  if (img.stats.upload_in_frame)
    img.draw_ms -= img.stats.normals_ms + img.stats.upload_ms + img.stats.undrawn_ms;
  img.readback_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  return img;
}

OffscreenImage OffscreenSession::render(const Scene& scene, const FrameOptions& opt, bool upload) {
  context_->make_current();
  if (upload) renderer_->upload(scene);
  return render_frame(scene, [&] { renderer_->draw(scene, effective_camera(scene), width_, height_, opt); });
}

OffscreenImage OffscreenSession::render_once(Scene&& scene, const FrameOptions& opt) {
  context_->make_current();
  const Camera camera = effective_camera(scene);
  return render_frame(scene, [&] { renderer_->draw_once(std::move(scene), camera, width_, height_, opt); });
}

void OffscreenSession::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  framebuffer_.reset();  // made again at the next render, at the new size
  width_ = width;
  height_ = height;
}

gl::OffscreenFramebuffer& OffscreenSession::bind_framebuffer(const Scene& scene, int rows) {
  const int samples = scene.render.msaa_samples > 1 ? scene.render.msaa_samples : 0;
  if (!framebuffer_ || framebuffer_->samples() != samples || framebuffer_->height() != rows ||
      framebuffer_->depth_format() != depth_format_) {
    framebuffer_.reset();  // the old one goes first: never two large targets at once
    framebuffer_ = std::make_unique<gl::OffscreenFramebuffer>(width_, rows, samples, false, depth_format_);
  }
  framebuffer_->bind_for_drawing();
  return *framebuffer_;
}

OffscreenImage OffscreenSession::render_bands(const Scene& scene, int band_rows, const BandSink& sink,
                                              const FrameOptions& opt) {
  using clock = std::chrono::steady_clock;
  band_rows = std::clamp(band_rows, 1, height_);
  OffscreenImage img;
  img.width = width_;
  img.height = height_;
  context_->make_current();
  renderer_->upload(scene);
  // Every band has band_rows rows (the last reaches past the image; its extra
  // rows are dropped), so the framebuffer is made once.
  gl::OffscreenFramebuffer& fb = bind_framebuffer(scene, band_rows);
  for (int y = 0; y < height_; y += band_rows) {
    FrameOptions band = opt;
    band.tile = {width_, height_, 0, y};
    const auto t0 = clock::now();
    renderer_->draw(scene, effective_camera(scene), width_, band_rows, band);
    glFinish();
    const auto t1 = clock::now();
    const std::vector<std::uint8_t> pixels = fb.read_rgb8();
    const auto t2 = clock::now();
    if (y == 0) img.stats = renderer_->stats();
    img.draw_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
    img.readback_ms += std::chrono::duration<double, std::milli>(t2 - t1).count();
    sink(pixels.data(), y, std::min(band_rows, height_ - y));
  }
  img.draw_ms -= img.stats.analysis_wait_ms + img.stats.program_ms + img.stats.jit_ms;
  img.backend = context_->backend_name();
  img.gl_description = renderer_->gl_description();
  return img;
}

DriverProfile expected_driver(OffscreenBackend) { return DriverProfile::llvmpipe(); }

int band_rows_for(int width) { return int(std::max(1ll, kBandedImagePixels / std::max(1, width))); }

FrameOptions scene_frame_options(const Scene& scene) {
  FrameOptions opt;
  opt.view = scene.render.view;
  opt.view_light = scene.render.view_light;
  opt.terms.ambient = scene.render.term_ambient;
  opt.terms.diffuse = scene.render.term_diffuse;
  opt.terms.specular = scene.render.term_specular;
  return opt;
}

bool drawn_in_bands(int width, int height, int band_rows) {
  return band_rows > 0 || static_cast<long long>(width) * height > kBandedImagePixels;
}

namespace {

OffscreenImage render_png_bands(OffscreenSession& session, const Scene& scene, const std::string& path,
                                double& encode_ms, int band_rows) {
  using clock = std::chrono::steady_clock;
  const int w = session.width(), h = session.height();
  PngStreamWriter png(path, w, h, 3);  // a temporary file until finish()
  encode_ms = 0;
  OffscreenImage img = session.render_bands(
      scene, band_rows > 0 ? band_rows : band_rows_for(w),
      [&](const std::uint8_t* band, int, int rows) {
        const auto t0 = clock::now();
        png.write_rows(band, rows);
        encode_ms += std::chrono::duration<double, std::milli>(clock::now() - t0).count();
      },
      scene_frame_options(scene));
  const auto t0 = clock::now();
  png.finish();
  encode_ms += std::chrono::duration<double, std::milli>(clock::now() - t0).count();
  return img;
}

OffscreenImage write_image(OffscreenImage img, const std::string& path, double& encode_ms) {
  const auto t0 = std::chrono::steady_clock::now();
  write_png(path, img.width, img.height, 3, img.rgb8.data());
  encode_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return img;
}

}  // namespace

OffscreenImage render_png(OffscreenSession& session, const Scene& scene, const std::string& path,
                          double& encode_ms, int band_rows) {
  if (drawn_in_bands(session.width(), session.height(), band_rows))
    return render_png_bands(session, scene, path, encode_ms, band_rows);
  return write_image(session.render(scene, scene_frame_options(scene)), path, encode_ms);
}

OffscreenImage render_png(OffscreenSession& session, Scene&& scene, const std::string& path,
                          double& encode_ms, int band_rows) {
  if (drawn_in_bands(session.width(), session.height(), band_rows))
    return render_png_bands(session, scene, path, encode_ms, band_rows);
  const FrameOptions opt = scene_frame_options(scene);
  return write_image(session.render_once(std::move(scene), opt), path, encode_ms);
}

}  // namespace pv
