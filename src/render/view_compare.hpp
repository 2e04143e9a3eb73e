// The error of the current view against the reference renderer, computed on
// request (not per frame): the lit pass offscreen versus the CPU contract in double.
#pragma once
#include "reference/image_compare.hpp"
#include "render/renderer.hpp"

namespace pv {

struct ViewComparison {
  ImageErrorStats stats;    // 8-bit levels on face interiors
  double reference_ms = 0;  // time the CPU reference took
};

// Draws the scene's lit pass (no overlays, view forced to Lit) into its own
// framebuffer of width x height, then restores the bound framebuffer.
ViewComparison compare_view_with_reference(Renderer& renderer, const Scene& scene, const Camera& camera,
                                           const FrameOptions& options, int width, int height);

}  // namespace pv
