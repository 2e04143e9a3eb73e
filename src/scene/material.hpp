// The lighting model's inputs as a scene holds them: material and light
// parameters (the lecture's symbols in brackets) and the term switches.
// lighting/phong.hpp evaluates the model from these; no code here.
#pragma once
#include <glm/vec3.hpp>

namespace pv {

using rgb = glm::dvec3;  // linear RGB, channel-wise; values >= 0, may exceed 1

struct PhongMaterial {    // seed symbols in brackets
  rgb ambient{0.2};       // m_a
  rgb diffuse{0.8};       // m_d
  rgb specular{0.5};      // m_s
  double shininess = 32;  // a >= 0; a == 0 means cos^a == 1 wherever lit
  rgb emission{0.0};      // m_e, added unlit (docs/contract.md, Light casters and shadows)
};

// docs/contract.md, Light casters and shadows: a point light shines from P_i
// every way; a directional one travels along `direction` from infinitely far;
// a spot light is a point light limited to a cone about `direction`.
enum class LightType { Point, Directional, Spot };

struct PhongLight {
  glm::dvec3 position{2.0, 2.0, 5.0};  // P_i (point and spot)
  rgb ambient{0.2};                    // l_a
  rgb diffuse{1.0};                    // l_d
  rgb specular{1.0};                   // l_s
  LightType type = LightType::Point;
  glm::dvec3 direction{0.0, 0.0, -1.0};   // the way the light travels, nonzero (directional, spot axis)
  double cutoff_deg = 45;                 // spot: half-angle of the cone, in (0, 90]
  double spot_exponent = 0;               // spot: e >= 0, falloff s^e towards the cone's edge
  glm::dvec3 attenuation{1.0, 0.0, 0.0};  // [k_c, k_l, k_q] >= 0, not all 0: att = 1/(k_c + k_l d + k_q d^2)
};

enum class SpecularModel { Phong, Blinn };  // max(R.V, 0)^a, or max(N.H, 0)^a with H = normalize(L + V)

// The scene-wide inputs of the lighting equation.
struct SceneLighting {
  rgb ambient{0.0};  // g_a, times m_a, unattenuated
  SpecularModel specular_model = SpecularModel::Phong;
  bool two_sided = false;  // N flipped towards V where dot(N, V) < 0
};

// Which terms are evaluated (the UI's switches); the default is the contract.
struct PhongTerms {
  bool ambient = true;
  bool diffuse = true;
  bool specular = true;
  bool ungated_specular = false;  // teaching toggle: drop the cos_nl > 0 gate
};

}  // namespace pv
