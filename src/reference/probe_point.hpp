// The probe after the camera moved: the stored surface point O is projected
// again and the contract evaluated at O itself (docs/contract.md, Camera and
// pixels), instead of probing whatever now lies under the old pixel.
#pragma once
#include "reference/probe.hpp"

namespace pv {

enum class ProbeVisibility {
  Visible,    // O is in the image and nearest to the eye along its ray
  Hidden,     // O is in the image, but another face lies in front of it
  OffScreen,  // O projects outside the image, behind the eye, or outside [near, far]
};

const char* probe_visibility_name(ProbeVisibility v);  // "visible", "hidden", "off screen"

struct PointProbe {
  PixelProbe probe;  // hit: O (object, face, point unchanged); x, y: the pixel O falls on now
  ProbeVisibility visibility = ProbeVisibility::Visible;
  double pixel_x = 0, pixel_y = 0;  // O's exact image position (x from the left, y from the top)
};

// Evaluates the contract at the stored point O of a width x height image of the
// scene's camera: N of O's face, V from the current eye, every light; the pixel
// is where O projects, clamped into the image when it is off screen.
PointProbe probe_point(const Scene& scene, const SceneRaycaster& raycaster, int width, int height,
                       const SurfaceHit& o, const PhongTerms& terms = {});

}  // namespace pv
