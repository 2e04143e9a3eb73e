// Offscreen framebuffers and read-back.
#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pv::gl {

OffscreenFramebuffer::OffscreenFramebuffer(int width, int height, int samples, bool float_color,
                                           DepthFormat depth)
    : width_(width),
      height_(height),
      samples_(samples > 1 ? samples : 0),
      float_color_(float_color),
      depth_format_(depth) {
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::min(samples_, static_cast<int>(max_samples));
  const GLenum format = float_color ? GL_RGBA32F : GL_RGBA8;
  fbo_ = make_framebuffer();
  color_ = make_renderbuffer();
  depth_ = make_renderbuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
  glBindRenderbuffer(GL_RENDERBUFFER, color_.get());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, format, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.get());
  glBindRenderbuffer(GL_RENDERBUFFER, depth_.get());
  // 8 stencil bits beside the depth: the exact shadow method counts shadow volumes there.
  const GLenum depth_format = depth == DepthFormat::Float32 ? GL_DEPTH32F_STENCIL8 : GL_DEPTH24_STENCIL8;
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, depth_format, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_.get());
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("offscreen framebuffer " + std::to_string(width) + "x" + std::to_string(height) +
                             " is incomplete");
  if (samples_ > 0) {
    resolve_fbo_ = make_framebuffer();
    resolve_color_ = make_renderbuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_.get());
    glBindRenderbuffer(GL_RENDERBUFFER, resolve_color_.get());
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color_.get());
  }
  PV_GL_CHECK("OffscreenFramebuffer");
}

void OffscreenFramebuffer::bind_for_drawing() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
  glViewport(0, 0, width_, height_);
}

FramebufferBindingScope::FramebufferBindingScope() {
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_);
  glGetIntegerv(GL_VIEWPORT, viewport_);
}

FramebufferBindingScope::~FramebufferBindingScope() {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw_));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_));
  glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
}

void OffscreenFramebuffer::resolve() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.get());
  if (samples_ > 0) {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.get());
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_.get());
  }
}

void OffscreenFramebuffer::blit_color_to(Id target) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, target);
}

Id bound_draw_framebuffer() {
  GLint fb = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fb);
  return static_cast<Id>(fb);
}

BoundDepth bound_depth() {
  BoundDepth d;
  GLint fb = 0, type = 0, bits = 0, samples = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fb);
  d.framebuffer = static_cast<Id>(fb);
  // A surfaceless context has no default framebuffer to ask about.
  if (glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) return d;
  const GLenum attachment = fb == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT;
  GLint object = GL_NONE;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &object);
  if (object == GL_NONE) return d;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment,
                                        GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &type);
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE,
                                        &bits);
  glGetIntegerv(GL_SAMPLES, &samples);
  GLint stencil_object = GL_NONE, stencil = 0;
  const GLenum stencil_attachment = fb == 0 ? GL_STENCIL : GL_STENCIL_ATTACHMENT;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, stencil_attachment,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &stencil_object);
  if (stencil_object != GL_NONE)
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, stencil_attachment,
                                          GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencil);
  d.stencil_bits = stencil;
  d.bits = bits;
  d.samples = samples;
  d.present = bits > 0;
  d.format = type == GL_FLOAT ? DepthFormat::Float32 : DepthFormat::Fixed24;
  return d;
}

template <typename T>
static void flip_rows(std::vector<T>& px, int width, int height, int channels) {
  const std::size_t row = std::size_t(width) * channels;
  for (int y = 0; y < height / 2; ++y)
    std::swap_ranges(px.begin() + y * row, px.begin() + (y + 1) * row, px.begin() + (height - 1 - y) * row);
}

std::vector<std::uint8_t> read_bound_rgb8(int width, int height) {
  std::vector<std::uint8_t> px(std::size_t(width) * height * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, px.data());
  flip_rows(px, width, height, 3);  // GL counts rows from the bottom
  return px;
}

std::vector<std::uint8_t> OffscreenFramebuffer::read_rgb8() {
  resolve();
  return read_bound_rgb8(width_, height_);
}

std::vector<float> OffscreenFramebuffer::read_rgb_float() {
  resolve();
  std::vector<float> px(std::size_t(width_) * height_ * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_FLOAT, px.data());
  flip_rows(px, width_, height_, 3);
  return px;
}

std::vector<float> OffscreenFramebuffer::read_depth() {
  std::vector<float> d(std::size_t(width_) * height_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  flip_rows(d, width_, height_, 1);
  return d;
}

std::array<std::uint8_t, 3> read_bound_pixel_rgb8(int x, int y, int height) {
  std::array<std::uint8_t, 3> px{};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, height - 1 - y, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, px.data());  // GL rows from the bottom
  return px;
}

void finish() { glFinish(); }

}  // namespace pv::gl
