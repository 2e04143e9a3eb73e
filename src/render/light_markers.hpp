// Light markers: a small three-axis star at each light, in its diffuse colour.
#pragma once
#include <span>
#include <vector>

#include "lighting/phong.hpp"
#include "render/probe_pass.hpp"

namespace pv {

// Appends the markers' segments; size in world units, positions relative to origin.
void append_light_markers(std::vector<OverlayVertex>& out, std::span<const PhongLight> lights, double size,
                          const glm::dvec3& origin);

}  // namespace pv
