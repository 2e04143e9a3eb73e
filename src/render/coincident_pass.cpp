// Saving and restoring the depth around the priority pass.
#include "render/coincident_pass.hpp"

#include <stdexcept>

#include "gl/gl.hpp"

namespace pv {

void CoincidentPass::capture_depth(const gl::BoundDepth& bound, int width, int height) {
  target_ = bound.framebuffer;
  const bool stencil = bound.stencil_bits > 0;  // a depth blit needs the same depth-stencil format
  if (!depth_ || width != width_ || height != height_ || bound.format != format_ || stencil != stencil_) {
    width_ = width, height_ = height, format_ = bound.format, stencil_ = stencil;
    GLuint tex = 0;
    glGenTextures(1, &tex);
    depth_ = gl::Texture(tex);
    const bool f32 = format_ == DepthFormat::Float32;
    const GLenum format = stencil ? (f32 ? GL_DEPTH32F_STENCIL8 : GL_DEPTH24_STENCIL8)
                                  : (f32 ? GL_DEPTH_COMPONENT32F : GL_DEPTH_COMPONENT24);
    const GLenum pixel_format = stencil ? GL_DEPTH_STENCIL : GL_DEPTH_COMPONENT;
    const GLenum type = stencil ? (f32 ? GL_FLOAT_32_UNSIGNED_INT_24_8_REV : GL_UNSIGNED_INT_24_8) : GL_FLOAT;
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, format, width, height, 0, pixel_format, type, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    fbo_ = gl::make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                           GL_TEXTURE_2D, tex, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("the depth copy for coincident faces is incomplete");
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_.get());
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, target_);
  PV_GL_CHECK("CoincidentPass::capture_depth");
}

void CoincidentPass::restore_depth() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, target_);
  PV_GL_CHECK("CoincidentPass::restore_depth");
}

void CoincidentPass::use(gl::Id prog, int unit, const Camera& camera, DepthMapping mapping) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D, depth_.get());
  glActiveTexture(GL_TEXTURE0);
  const bool reversed = mapping == DepthMapping::Reversed;
  // Window depth is a + b / d under both mappings; |w - a| * tolerance is the relative gap in depth units.
  const double n = camera.near_plane, f = camera.far_plane;
  const double at_infinity = reversed ? -n / (f - n) : f / (f - n);
  glUniform1i(glGetUniformLocation(prog, "u_nearest_depth"), unit);
  glUniform1f(glGetUniformLocation(prog, "u_depth_sign"), reversed ? 1.0f : -1.0f);
  glUniform1f(glGetUniformLocation(prog, "u_depth_at_infinity"), float(at_infinity));
  glUniform1f(glGetUniformLocation(prog, "u_tie_rel"), float(kCoincidentTolerance));
  // Near 1 the classic mapping stores steps of 2^-24 (fixed or float): a few of them always tie.
  glUniform1f(glGetUniformLocation(prog, "u_tie_abs"), reversed ? 0.0f : float(4.0 / 16777216.0));
}

}  // namespace pv
