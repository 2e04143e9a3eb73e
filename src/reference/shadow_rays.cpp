// Shadow rays through the reference BVH, skipping the face the ray leaves.
#include "reference/shadow_rays.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "reference/bvh.hpp"

namespace pv {

ShadowRay trace_shadow_ray(const SceneRaycaster& caster, const PhongLight& l, const SurfaceHit& at) {
  ShadowRay r;
  glm::dvec3 to_light;
  double t_max = 1e300;  // a directional light: the whole ray
  if (l.type == LightType::Directional) {
    to_light = -glm::normalize(l.direction);
  } else {
    const double d = glm::length(l.position - at.point);
    if (!(d > 0.0) || !std::isfinite(d)) return r;  // a light at O adds ambient only: nothing to block
    to_light = (l.position - at.point) / d;
    t_max = d * (1.0 - 1e-12);  // the open segment: the light's own position is not on it
  }
  // O was rounded onto its face; hits closer than this relative gap are that
  // rounding (docs/contract.md, Visibility treats them as one surface).
  const double scale = std::max({glm::length(at.point), at.t, 1e-300});
  const double t_min = kCoincidentRelative * scale;
  if (!(t_min < t_max)) return r;
  const auto hit = caster.intersect_skipping(Ray{at.point, to_light}, t_min, t_max, at.object, at.face);
  if (hit) {
    r.visible = false;
    r.blocker = hit;
  }
  return r;
}

std::vector<double> light_visibility(const Scene& scene, const SceneRaycaster& caster, const SurfaceHit& at,
                                     std::vector<ShadowRay>* rays) {
  if (rays) rays->clear();
  if (!scene.render.shadows) return {};
  std::vector<double> vis;
  vis.reserve(scene.lights.size());
  for (const PhongLight& l : scene.lights) {
    const ShadowRay r = trace_shadow_ray(caster, l, at);
    vis.push_back(r.visible ? 1.0 : 0.0);
    if (rays) rays->push_back(r);
  }
  return vis;
}

}  // namespace pv
