// The lecture's construction of one face's normal drawn over the image: BA
// and BC as arrows from B, BA x BC (normalized) at B, and a right-hand-rule
// glyph on the face: a curled arrow along the winding with the normal through it.
#pragma once
#include <span>
#include <vector>

#include "geometry/normal_explain.hpp"
#include "render/probe_pass.hpp"

namespace pv {

// The overlay's colours, also used by the panel and the labels.
inline constexpr glm::vec3 kConstructionBA{1.0f, 0.55f, 0.1f};     // orange
inline constexpr glm::vec3 kConstructionBC{0.2f, 0.8f, 1.0f};      // sky blue
inline constexpr glm::vec3 kConstructionAgrees{0.3f, 1.0f, 0.3f};  // the order that follows the winding
inline constexpr glm::vec3 kConstructionAgainst{1.0f, 0.25f, 0.25f};
inline constexpr glm::vec3 kConstructionGlyph{1.0f, 1.0f, 0.3f};  // curled arrow and normal

// Appends the segments for the face whose points are pts (winding order) and
// whose explanation is e; size is the normal arrows' length in world units.
void append_normal_construction(std::vector<OverlayVertex>& out, std::span<const glm::dvec3> pts,
                                const NormalExplanation& e, double size, const glm::dvec3& origin);

}  // namespace pv
