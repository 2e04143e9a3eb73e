// The Phong lighting contract on the CPU (docs/contract.md, Lighting).
// shaders/phong.glsl is the same function in GLSL, step for step: there the
// material, O, N and E are arguments as here, while the lights arrive as a
// uniform array and two-sidedness and the term switches as variant defines.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/material.hpp"

namespace pv {

// Everything one light contributes at point O, for the probe and the tests.
struct PhongLightTerms {
  glm::dvec3 to_light{0.0};   // L = normalize(P - O); zero when the light is at O
  glm::dvec3 reflected{0.0};  // R = 2 cos_nl N - L
  double cos_nl = 0;          // dot(N, L), unclamped
  double cos_vr = 0;          // max(dot(R, V), 0)
  rgb ambient{0.0}, diffuse{0.0}, specular{0.0};  // I_a, I_d, I_s
};

struct PhongDetail {
  glm::dvec3 normal{0.0};     // N as used (flipped towards V when two-sided)
  glm::dvec3 to_viewer{0.0};  // V = normalize(E - O)
  std::vector<PhongLightTerms> lights;
};

// I at point O with face normal N (unit, or zero for a degenerate face, which
// gets ambient only), seen from eye E. Returns the unclamped sum over lights.
rgb phong_shade(const PhongMaterial& m, std::span<const PhongLight> lights,
                const glm::dvec3& point, const glm::dvec3& normal, const glm::dvec3& eye,
                bool two_sided, const PhongTerms& terms = {}, PhongDetail* detail = nullptr);

// cos^a with the contract's a == 0 rule (1 wherever lit, also at cos == 0).
double specular_power(double cos_vr, double shininess);

// 8-bit channel = round(255 * clamp(I, 0, 1)); NaN maps to 0.
std::uint8_t to_rgb8(double channel);

}  // namespace pv
