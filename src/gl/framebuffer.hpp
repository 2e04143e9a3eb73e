// An offscreen render target: colour and depth renderbuffers, optional MSAA
// with a resolve target, read-back top-down as docs/contract.md (Camera and pixels) counts rows.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "gl/handles.hpp"
#include "base/depth_format.hpp"

namespace pv::gl {

class OffscreenFramebuffer {
 public:
  // samples <= 1: no multisampling. float_color: GL_RGBA32F instead of RGBA8.
  // depth: GL_DEPTH32F_STENCIL8 (what reverse-Z needs) or GL_DEPTH24_STENCIL8; the
  // stencil is what the exact shadow method counts in.
  OffscreenFramebuffer(int width, int height, int samples = 0, bool float_color = false,
                       DepthFormat depth = DepthFormat::Float32);
  void bind_for_drawing() const;          // binds and sets the viewport
  std::vector<std::uint8_t> read_rgb8();  // 3 bytes per pixel, rows from the top
  std::vector<float> read_rgb_float();    // 3 floats per pixel, rows from the top
  std::vector<float> read_depth();        // window depth per pixel, rows from the top (not multisampled)
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  DepthFormat depth_format() const { return depth_format_; }
  // Copies the colour (resolving samples) into framebuffer target (0: the window's).
  void blit_color_to(Id target);

 private:
  void resolve();  // multisampled -> single-sampled, before reading
  int width_, height_, samples_;
  bool float_color_;
  DepthFormat depth_format_;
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

// The depth buffer of the bound draw framebuffer: its format (nothing when it has
// none, or a format other than 24-bit fixed or 32-bit float) and sample count.
struct BoundDepth {
  bool present = false;
  DepthFormat format = DepthFormat::Fixed24;
  int bits = 0, samples = 0;
  int stencil_bits = 0;  // the stencil beside it (the exact shadow method needs 8)
  Id framebuffer = 0;
};
BoundDepth bound_depth();
// The framebuffer bound for drawing (0: the window's).
Id bound_draw_framebuffer();

// Reads the currently bound read framebuffer (e.g. a window's), rows from the top.
std::vector<std::uint8_t> read_bound_rgb8(int width, int height);
// One pixel of the bound read framebuffer; y counts from the top of a height-row image.
std::array<std::uint8_t, 3> read_bound_pixel_rgb8(int x, int y, int height);
// Blocks until every GL command issued so far has completed (glFinish).
void finish();

}  // namespace pv::gl
