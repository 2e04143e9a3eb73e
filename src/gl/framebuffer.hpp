// An offscreen render target: colour and depth renderbuffers, optional MSAA
// with a resolve target, read-back top-down as docs/contract.md (Camera and pixels) counts rows.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "gl/handles.hpp"

namespace pv::gl {

class OffscreenFramebuffer {
 public:
  // samples <= 1: no multisampling. float_color: GL_RGBA32F instead of RGBA8.
  OffscreenFramebuffer(int width, int height, int samples = 0, bool float_color = false);
  void bind_for_drawing() const;                 // binds and sets the viewport
  std::vector<std::uint8_t> read_rgb8();         // 3 bytes per pixel, rows from the top
  std::vector<float> read_rgb_float();           // 3 floats per pixel, rows from the top
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  void resolve();  // multisampled -> single-sampled, before reading
  int width_, height_, samples_;
  bool float_color_;
  Framebuffer fbo_, resolve_fbo_;
  Renderbuffer color_, depth_, resolve_color_;
};

// Keeps the bound draw and read framebuffers and the viewport, and binds them
// again when it goes out of scope (drawing elsewhere in the middle of a frame).
class FramebufferBindingScope {
 public:
  FramebufferBindingScope();
  ~FramebufferBindingScope();
  FramebufferBindingScope(const FramebufferBindingScope&) = delete;
  FramebufferBindingScope& operator=(const FramebufferBindingScope&) = delete;

 private:
  int draw_ = 0, read_ = 0;
  int viewport_[4] = {0, 0, 0, 0};
};

// Reads the currently bound read framebuffer (e.g. a window's), rows from the top.
std::vector<std::uint8_t> read_bound_rgb8(int width, int height);
// One pixel of the bound read framebuffer; y counts from the top of a height-row image.
std::array<std::uint8_t, 3> read_bound_pixel_rgb8(int x, int y, int height);
// Blocks until every GL command issued so far has completed (glFinish).
void finish();

}  // namespace pv::gl
