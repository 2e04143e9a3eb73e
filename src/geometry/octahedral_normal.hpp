// Unit normals in two floats: the octahedral map (the unit sphere folded onto
// the square [-1, 1]^2), so the GPU holds 8 bytes per triangle instead of the
// 16 of an RGBA32F texel (GL 3.3 buffer textures have no 3-channel format).
// The shader's decode (shaders/lit.frag) mirrors decode_octahedral.
#pragma once
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace pv {

// A point outside the square marks the zero normal of a degenerate triangle.
inline constexpr float kOctahedralZero = 2.0f;

// n: a unit normal or zero. Encoded in double, rounded once to float.
glm::vec2 encode_octahedral(const glm::dvec3& n);
// The unit normal of an encoded point (zero for the marker), as the shader computes it.
glm::dvec3 decode_octahedral(const glm::vec2& e);

}  // namespace pv
