// Light markers: six-armed stars drawn by the line pass.
#include "render/light_markers.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace pv {

static glm::vec3 marker_colour(const PhongLight& l) {
  // The colour is l_d scaled so its largest channel is 1 (white for a grey light).
  const double peak = std::max({l.diffuse.r, l.diffuse.g, l.diffuse.b, 1e-6});
  return peak < 0.05 ? glm::vec3(0.6f) : glm::vec3(l.diffuse / peak);  // no diffuse part: grey
}

void append_light_markers(std::vector<OverlayVertex>& out, std::span<const PhongLight> lights, double size,
                          const glm::dvec3& origin) {
  const glm::dvec3 axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.577, 0.577, 0.577}, {-0.577, 0.577, 0.577}};
  for (const PhongLight& l : lights) {
    if (l.type == LightType::Directional) continue;  // no position
    const glm::vec3 colour = marker_colour(l);
    for (const glm::dvec3& a : axes) {
      out.push_back({glm::vec3(l.position - a * size - origin), colour});
      out.push_back({glm::vec3(l.position + a * size - origin), colour});
    }
  }
}

void append_light_directions(std::vector<OverlayVertex>& out, std::span<const PhongLight> lights,
                             const glm::dvec3& centre, double radius, const glm::dvec3& origin) {
  for (const PhongLight& l : lights) {
    if (l.type == LightType::Point || !(glm::length(l.direction) > 0.0)) continue;
    const glm::dvec3 d = glm::normalize(l.direction);
    const glm::vec3 colour = marker_colour(l);
    if (l.type == LightType::Directional) {
      append_arrow(out, centre - 1.4 * radius * d, d, 0.8 * radius, colour, origin);
      continue;
    }
    append_arrow(out, l.position, d, 0.6 * radius, colour, origin);
    // Two unit vectors across the axis span the cone's rim.
    const glm::dvec3 a =
        glm::normalize(glm::cross(d, std::abs(d.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    const glm::dvec3 b = glm::cross(d, a);
    const double c = std::cos(glm::radians(l.cutoff_deg)), s = std::sin(glm::radians(l.cutoff_deg));
    for (const glm::dvec3& side : {a, -a, b, -b}) {
      out.push_back({glm::vec3(l.position - origin), colour * 0.6f});
      out.push_back({glm::vec3(l.position + 0.5 * radius * (c * d + s * side) - origin), colour * 0.6f});
    }
  }
}

}  // namespace pv
