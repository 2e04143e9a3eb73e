// Light markers: a small three-axis star at each point or spot light, in its
// diffuse colour; arrows along the direction of directional and spot lights.
#pragma once
#include <span>
#include <vector>

#include "lighting/phong.hpp"
#include "render/probe_pass.hpp"

namespace pv {

// Appends the markers' segments; size in world units, positions relative to origin.
void append_light_markers(std::vector<OverlayVertex>& out, std::span<const PhongLight> lights, double size,
                          const glm::dvec3& origin);

// A directional light: an arrow along its direction ending at centre. A spot
// light: its axis from the light and four rays on the cone's edge. Lengths
// scale with radius; positions relative to origin.
void append_light_directions(std::vector<OverlayVertex>& out, std::span<const PhongLight> lights,
                             const glm::dvec3& centre, double radius, const glm::dvec3& origin);

}  // namespace pv
