// Which version 2 lighting effects a scene calls for, and why the others are skipped.
#include <gtest/gtest.h>

#include <algorithm>

#include "analysis/effects.hpp"

namespace pv {
namespace effects_lighting_test {
namespace {

Scene one_quad() {
  Scene s;
  SceneObject o;
  o.mesh.add_polygon(std::vector<glm::dvec3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  s.objects.push_back(o);
  s.lights.push_back(PhongLight{});
  return s;
}

std::string reason(const EffectSet& e, const std::string& name) {
  for (const auto& k : e.skipped)
    if (k.effect == name) return k.reason;
  return std::find(e.needed.begin(), e.needed.end(), name) != e.needed.end() ? "(needed)" : "(absent)";
}

TEST(EffectsLighting, VersionOneSceneSkipsEveryNewTermWithItsReason) {
  const EffectSet e = analyze_effects(one_quad());
  EXPECT_FALSE(e.emission || e.scene_ambient || e.attenuation || e.spot || e.directional);
  EXPECT_EQ(e.specular_model, 0);
  EXPECT_EQ(reason(e, "attenuation"), "every light has [1,0,0]");
  EXPECT_EQ(reason(e, "spot"), "no spot lights");
  EXPECT_EQ(reason(e, "directional"), "no directional lights");
  EXPECT_EQ(reason(e, "emission"), "every material has emission 0");
  EXPECT_EQ(reason(e, "scene-ambient"), "scene ambient is 0");
  EXPECT_EQ(reason(e, "blinn"), "specular model is phong");
  EXPECT_EQ(reason(e, "shadows"), "not asked for");
}

TEST(EffectsLighting, EachIsNeededWhereSomethingUsesIt) {
  Scene s = one_quad();
  s.lights[0].attenuation = {1, 0, 0.1};
  s.lights.push_back(PhongLight{});
  s.lights[1].type = LightType::Spot;
  s.lights.push_back(PhongLight{});
  s.lights[2].type = LightType::Directional;
  s.objects[0].material.emission = rgb(0, 0, 0.1);
  s.ambient = rgb(0.2);
  s.render.specular_model = SpecularModel::Blinn;
  const EffectSet e = analyze_effects(s);
  EXPECT_TRUE(e.emission && e.scene_ambient && e.attenuation && e.spot && e.directional);
  EXPECT_EQ(e.specular_model, 1);
  for (const char* n : {"emission", "scene-ambient", "attenuation", "spot", "directional", "blinn"})
    EXPECT_EQ(reason(e, n), "(needed)") << n;
}

TEST(EffectsLighting, DirectionalLightsNeedNoAttenuation) {
  Scene s = one_quad();
  s.lights[0].type = LightType::Directional;
  s.lights[0].attenuation = {0, 0, 1};  // kept, but a directional light has att = 1
  const EffectSet e = analyze_effects(s);
  EXPECT_FALSE(e.attenuation);
  EXPECT_EQ(reason(e, "attenuation"), "no point or spot lights (a directional light has att = 1)");
}

TEST(EffectsLighting, SceneAmbientNeedsAMaterialAmbientAndTheSwitch) {
  Scene s = one_quad();
  s.ambient = rgb(0.3, 0, 0);
  s.objects[0].material.ambient = rgb(0, 0.5, 0.5);  // no common channel
  EXPECT_EQ(reason(analyze_effects(s), "scene-ambient"), "every material ambient is 0 where g_a is not");
  s.objects[0].material.ambient = rgb(0.5);
  s.lights.clear();  // g_a lights without any light
  EXPECT_TRUE(analyze_effects(s).scene_ambient);
  PhongTerms off;
  off.ambient = false;
  EXPECT_EQ(reason(analyze_effects(s, off), "scene-ambient"), "switched off (ambient)");
}

TEST(EffectsLighting, BlinnNeedsASpecularTerm) {
  Scene s = one_quad();
  s.render.specular_model = SpecularModel::Blinn;
  s.objects[0].material.specular = rgb(0);
  const EffectSet e = analyze_effects(s);
  EXPECT_EQ(e.specular_model, 0);
  EXPECT_EQ(reason(e, "blinn"), "no specular term");
}

TEST(EffectsLighting, FullShaderCompilesEverythingIn) {
  const EffectSet e = analyze_effects(one_quad(), {}, true);
  EXPECT_TRUE(e.emission && e.scene_ambient && e.attenuation && e.spot && e.directional);
  EXPECT_EQ(e.specular_model, 2);  // Phong or Blinn at run time
}

}  // namespace
}  // namespace effects_lighting_test
}  // namespace pv
