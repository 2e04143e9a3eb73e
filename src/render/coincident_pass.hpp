// The tie-break for coincident surfaces (docs/contract.md, Visibility): after a
// depth-only pass, a second pass keeps the fragments within a tolerance of the
// nearest depth and lets the lowest (object, face) win through a depth test on
// the priority. Only drawn when the analysis found coplanar overlapping faces.
#pragma once
#include "gl/framebuffer.hpp"
#include "gl/handles.hpp"
#include "scene/camera.hpp"

namespace pv {

// Fragments this close to the nearest depth (relative to their view depth)
// count as coincident: above the float noise of two triangulations of one plane
// (about 1e-7), below the 1e-5 the contract separates.
inline constexpr double kCoincidentTolerance = 2e-6;

class CoincidentPass {
 public:
  // Copies the depth of the bound draw framebuffer (single-sampled, width x height,
  // as bound_depth describes it) into a texture; the framebuffer stays bound.
  void capture_depth(const gl::BoundDepth& bound, int width, int height);
  // Copies the captured depth back, so the overlays test against the surfaces.
  void restore_depth();
  // Binds the captured depth to texture unit `unit` and sets the pass's uniforms on prog.
  void use(gl::Id prog, int unit, const Camera& camera, DepthMapping mapping) const;

 private:
  gl::Framebuffer fbo_;
  gl::Texture depth_;
  int width_ = 0, height_ = 0;
  DepthFormat format_ = DepthFormat::Float32;
  bool stencil_ = false;  // the copy is depth-stencil, as the framebuffer it copies
  gl::Id target_ = 0;
};

}  // namespace pv
