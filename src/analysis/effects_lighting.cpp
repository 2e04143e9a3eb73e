// Which parts of the version 2 lighting equation a scene uses: emission, scene
// ambient, attenuation, spot and directional lights, Blinn's half vector.
#include <algorithm>

#include "analysis/effects.hpp"

namespace pv {
namespace {

void record(EffectSet& e, bool& flag, const char* name, bool used, bool full_shader,
            const std::string& why_not) {
  flag = full_shader || used;
  if (flag) e.needed.push_back(name);
  else e.skipped.push_back({name, why_not});
}

bool any_light(const Scene& s, LightType type) {
  return std::any_of(s.lights.begin(), s.lights.end(), [&](const PhongLight& l) { return l.type == type; });
}

// Why the attenuation code is not needed, or "" when it is.
std::string attenuation_unused(const Scene& s) {
  bool positional = false;
  for (const auto& l : s.lights) {
    if (l.type == LightType::Directional) continue;
    positional = true;
    if (l.attenuation != glm::dvec3(1.0, 0.0, 0.0)) return "";
  }
  return positional ? "every light has [1,0,0]" : "no point or spot lights (a directional light has att = 1)";
}

}  // namespace

void decide_lighting_effects(EffectSet& e, const Scene& s, const PhongTerms& terms, bool full_shader) {
  const bool emissive = std::any_of(s.objects.begin(), s.objects.end(),
                                    [](const SceneObject& o) { return nonzero(o.material.emission); });
  record(e, e.emission, "emission", emissive, full_shader, "every material has emission 0");

  bool ambient_lit = false;  // m_a * g_a nonzero in a channel for some material
  for (const auto& o : s.objects) ambient_lit = ambient_lit || nonzero(o.material.ambient * s.ambient);
  record(e, e.scene_ambient, "scene-ambient", terms.ambient && ambient_lit, full_shader,
         !terms.ambient        ? "switched off (ambient)"
         : !nonzero(s.ambient) ? "scene ambient is 0"
                               : "every material ambient is 0 where g_a is not");

  const std::string att = attenuation_unused(s);
  record(e, e.attenuation, "attenuation", att.empty() && !s.lights.empty(), full_shader,
         s.lights.empty() ? "no lights" : att);
  record(e, e.spot, "spot", any_light(s, LightType::Spot), full_shader, "no spot lights");
  record(e, e.directional, "directional", any_light(s, LightType::Directional), full_shader,
         "no directional lights");

  bool blinn = false;
  const bool wants_blinn = s.render.specular_model == SpecularModel::Blinn;
  record(e, blinn, "blinn", e.specular && wants_blinn, full_shader,
         !wants_blinn ? "specular model is phong" : "no specular term");
  e.specular_model = full_shader ? 2 : blinn ? 1 : 0;
}

void decide_shadows(EffectSet& e, const Scene& s, const GeometryFacts& g, const Camera& camera,
                    bool full_shader) {
  e.shadow_passes.clear();
  e.shadows = false;
  if (!s.render.shadows) {
    e.skipped.push_back({"shadows", "not asked for"});
    return;
  }
  if (full_shader) e.shadow_passes.assign(s.lights.size(), {true, "full shader"});
  else if (g.meshes.size() != s.objects.size())
    e.shadow_passes.assign(s.lights.size(),
                           {true, g.not_analysed.empty() ? "geometry not analysed" : g.not_analysed});
  else e.shadow_passes = decide_shadow_passes(s, g.shadow, camera.eye);
  for (const auto& d : e.shadow_passes) e.shadows = e.shadows || d.simulate;
  if (e.shadows) e.needed.push_back("shadows");
  else
    e.skipped.push_back(
        {"shadows", s.lights.empty() ? "no lights" : "no light can cast a shadow onto a face"});
}

}  // namespace pv
