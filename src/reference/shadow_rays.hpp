// Shadow rays in double: the definition of vis (docs/contract.md, Light casters
// and shadows). vis = 0 when the open segment from O to the light (for a
// directional light, the ray from O towards -direction) meets a face other
// than O's own.
#pragma once
#include <optional>
#include <vector>

#include "reference/reference_renderer.hpp"
#include "scene/scene.hpp"

namespace pv {

struct ShadowRay {
  bool visible = true;                // vis = 1
  std::optional<SurfaceHit> blocker;  // the occluder nearest to O, when not visible
};

// Traces the shadow ray of light l from the surface point at (O on its face).
ShadowRay trace_shadow_ray(const SceneRaycaster& caster, const PhongLight& l, const SurfaceHit& at);

// vis per light at the hit, as phong_shade takes it; empty when the scene's
// shadows are off (every light visible). rays: the traced rays, when asked for.
std::vector<double> light_visibility(const Scene& scene, const SceneRaycaster& caster, const SurfaceHit& at,
                                     std::vector<ShadowRay>* rays = nullptr);

}  // namespace pv
