// Light markers: six-armed stars drawn by the line pass.
#include "render/light_markers.hpp"

#include <algorithm>

namespace pv {

void append_light_markers(std::vector<OverlayVertex>& out, std::span<const PhongLight> lights, double size,
                          const glm::dvec3& origin) {
  const glm::dvec3 axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.577, 0.577, 0.577}, {-0.577, 0.577, 0.577}};
  for (const PhongLight& l : lights) {
    // The colour is l_d scaled so its largest channel is 1 (white for a grey light).
    const double peak = std::max({l.diffuse.r, l.diffuse.g, l.diffuse.b, 1e-6});
    glm::vec3 colour(l.diffuse / peak);
    if (peak < 0.05) colour = glm::vec3(0.6f);  // a light with no diffuse part: grey
    for (const glm::dvec3& a : axes) {
      out.push_back({glm::vec3(l.position - a * size - origin), colour});
      out.push_back({glm::vec3(l.position + a * size - origin), colour});
    }
  }
}

}  // namespace pv
