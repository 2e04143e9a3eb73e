// Re-projecting a probed point O and deciding whether it is still what its pixel shows.
#include "reference/probe_point.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace pv {

const char* probe_visibility_name(ProbeVisibility v) {
  switch (v) {
    case ProbeVisibility::Visible:
      return "visible";
    case ProbeVisibility::Hidden:
      return "hidden";
    case ProbeVisibility::OffScreen:
      return "off screen";
  }
  return "visible";
}

PointProbe probe_point(const Scene& scene, const SceneRaycaster& raycaster, int width, int height,
                       const SurfaceHit& o, const PhongTerms& terms) {
  PointProbe out;
  const Camera cam = effective_camera(scene);
  // Image position by the projection the renderer uses (docs/contract.md, Camera and pixels).
  const glm::dvec4 clip = projection_matrix(cam, double(width) / height) * view_matrix(cam, glm::dvec3(0.0)) *
                          glm::dvec4(o.point, 1.0);
  const double depth = glm::dot(o.point - cam.eye, glm::normalize(cam.target - cam.eye));
  bool on_screen = clip.w > 0.0 && depth >= cam.near_plane && depth <= cam.far_plane;
  if (on_screen) {
    out.pixel_x = (clip.x / clip.w + 1.0) * 0.5 * width;
    out.pixel_y = (1.0 - clip.y / clip.w) * 0.5 * height;
    on_screen = out.pixel_x >= 0.0 && out.pixel_x < width && out.pixel_y >= 0.0 && out.pixel_y < height;
  }
  out.visibility = on_screen ? ProbeVisibility::Visible : ProbeVisibility::OffScreen;
  if (on_screen) {
    // Hidden when the ray from the eye meets another face before O (hits within
    // 1e-9 of the distance are the same surface, as for the probe and picking).
    const glm::dvec3 to_o = o.point - cam.eye;
    const double dist = glm::length(to_o);
    if (dist > 0.0) {
      const auto first = raycaster.intersect(Ray{cam.eye, to_o / dist}, 0.0, dist * (1.0 - 1e-9));
      if (first && (first->object != o.object || first->face != o.face))
        out.visibility = ProbeVisibility::Hidden;
    }
  }
  PixelProbe& p = out.probe;
  p.x = std::clamp(int(std::floor(out.pixel_x)), 0, width - 1);
  p.y = std::clamp(int(std::floor(out.pixel_y)), 0, height - 1);
  p.hit = o;
  shade_probe_hit(scene, raycaster, cam.eye, terms, p);
  return out;
}

}  // namespace pv
