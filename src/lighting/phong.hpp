// The lighting equation on the CPU (docs/contract.md, Lighting; Light casters
// and shadows). shaders/phong.glsl is the same function in GLSL, step for
// step: there the material, O, N and E are arguments as here, while the lights
// arrive as a uniform array and two-sidedness and the term switches as
// variant defines.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/material.hpp"

namespace pv {

// Everything one light contributes at point O, for the probe and the tests.
struct PhongLightTerms {
  glm::dvec3 to_light{0.0};     // L = normalize(P - O), or -normalize(direction); zero when the light is at O
  glm::dvec3 reflected{0.0};    // R = 2 cos_nl N - L
  glm::dvec3 half_vector{0.0};  // H = normalize(L + V) (Blinn); zero when L + V = 0
  double cos_nl = 0;            // dot(N, L), unclamped
  double cos_vr = 0;            // max(dot(R, V), 0)
  double cos_nh = 0;            // max(dot(N, H), 0) (Blinn)
  double distance = 0;          // d = |P - O| (0 for a directional light)
  double attenuation = 1;       // att = 1 / (k_c + k_l d + k_q d^2); 1 for a directional light
  double spot_cos = 0;          // s = dot(-L, normalize(direction)) (spot lights)
  double spot = 1;              // s >= cos(cutoff) ? s^e : 0 for a spot light, else 1
  double visibility = 1;        // vis: 0 where the light is shadowed (render.shadows)
  rgb ambient{0.0}, diffuse{0.0}, specular{0.0};  // att*spot*I_a, att*spot*I_d, att*spot*I_s
};

struct PhongDetail {
  glm::dvec3 normal{0.0};     // N as used (flipped towards V when two-sided)
  glm::dvec3 to_viewer{0.0};  // V = normalize(E - O)
  rgb emission{0.0};          // m_e
  rgb scene_ambient{0.0};     // m_a * g_a
  std::vector<PhongLightTerms> lights;
};

// Attenuation never exceeds this, so no product of it is Inf (or NaN at 0 * Inf).
inline constexpr double kMaxAttenuation = 1e30;

// I at point O with face normal N (unit, or zero for a degenerate face, which
// gets emission and ambient only), seen from eye E. Returns the unclamped
// I = m_e + m_a*g_a + sum_i att*spot*(m_a*l_a + vis_i*(m_d*l_d*max(cos_nl, 0) + m_s*l_s*spec)).
// visibility: vis_i per light (the reference's shadow rays); empty means every light is visible.
rgb phong_shade(const PhongMaterial& m, std::span<const PhongLight> lights, const SceneLighting& scene,
                const glm::dvec3& point, const glm::dvec3& normal, const glm::dvec3& eye,
                const PhongTerms& terms = {}, PhongDetail* detail = nullptr,
                std::span<const double> visibility = {});

// cos^a with the contract's a == 0 rule (1 wherever lit, also at cos == 0).
double specular_power(double cos_vr, double shininess);

// The spot factor of light l for s = dot(-L, normalize(direction)): 1 unless l is a spot light.
double spot_factor(const PhongLight& l, double s);

// 8-bit channel = round(255 * clamp(I, 0, 1)); NaN maps to 0.
std::uint8_t to_rgb8(double channel);

}  // namespace pv
