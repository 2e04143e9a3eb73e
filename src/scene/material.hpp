// The lighting model's inputs as a scene holds them: material and light
// parameters (the lecture's symbols in brackets) and the term switches.
// lighting/phong.hpp evaluates the model from these; no code here.
#pragma once
#include <glm/vec3.hpp>

namespace pv {

using rgb = glm::dvec3;  // linear RGB, channel-wise; values >= 0, may exceed 1

struct PhongMaterial {   // seed symbols in brackets
  rgb ambient{0.2};      // m_a
  rgb diffuse{0.8};      // m_d
  rgb specular{0.5};     // m_s
  double shininess = 32; // a >= 0; a == 0 means cos^a == 1 wherever lit
};

struct PhongLight {
  glm::dvec3 position{2.0, 2.0, 5.0};  // P_i
  rgb ambient{0.2};                     // l_a
  rgb diffuse{1.0};                     // l_d
  rgb specular{1.0};                    // l_s
};

// Which terms are evaluated (the UI's switches); the default is the contract.
struct PhongTerms {
  bool ambient = true;
  bool diffuse = true;
  bool specular = true;
  bool ungated_specular = false;  // teaching toggle: drop the cos_nl > 0 gate
};

}  // namespace pv
