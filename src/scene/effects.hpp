// What a scene calls for (SPEC section 7): the terms that can be non-zero,
// the light count, sidedness, shading frequency, passes. No GL here.
#pragma once
#include <string>
#include <vector>

#include "lighting/phong.hpp"
#include "scene/scene.hpp"

namespace pv {

struct SkippedEffect {
  std::string effect;  // "specular", "normals-overlay", ...
  std::string reason;  // why it cannot change the image
};

struct EffectSet {
  bool ambient = true, diffuse = true, specular = true;
  bool ungated_specular = false;
  int light_count = 0;
  bool two_sided = false;
  ShadingFrequency shading = ShadingFrequency::Fragment;
  bool normals_overlay = false;
  int msaa_samples = 0;
  bool depth_test = true;
  bool cull_back_faces = false;
  std::string cull_reason;              // why culling is (not) safe
  std::vector<std::string> needed;      // names of the effects simulated
  std::vector<SkippedEffect> skipped;   // names of the effects left out, with reasons
};

// The effects to simulate. terms are the UI's switches (all on by default).
// full_shader: every term compiled in regardless (the reference variant).
EffectSet analyze_effects(const Scene& scene, const PhongTerms& terms = {}, bool full_shader = false);

}  // namespace pv
