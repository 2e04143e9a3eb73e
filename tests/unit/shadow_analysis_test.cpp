// The shadow-pass proofs: skipped where no light can shadow a face, simulated where an occluder exists.
#include <gtest/gtest.h>

#include <array>

#include "lighting_builders.hpp"
#include "analysis/effects.hpp"

namespace pv {
namespace shadow_analysis_test {
namespace {

using test::grey_material;
using test::white_light;

constexpr auto cube = &test::cube_object;
constexpr auto square = &test::square_object;

Scene with_camera(Scene s) {
  s.has_camera = true;
  s.camera.eye = {3, -6, 5};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.render.shadows = true;
  return s;
}

EffectSet effects(const Scene& s) {
  const GeometryFacts g = analyze_geometry(s);
  return analyze_effects(s, {}, false, g, effective_camera(s), 1.0);
}

TEST(ShadowAnalysis, ClosedConvexMeshLitFromOutsideSkipsItsPass) {
  Scene s;
  s.objects.push_back(cube("box", {0, 0, 0}, 1));
  s.lights.push_back(white_light({4, 3, 5}, 0.2, 1, 1));
  const EffectSet e = effects(with_camera(s));
  ASSERT_EQ(e.shadow_passes.size(), 1u);
  EXPECT_FALSE(e.shadow_passes[0].simulate);
  EXPECT_EQ(describe_shadow_pass(e.shadow_passes[0]),
            "skipped: object 0 (box) is closed and convex with the light and the eye outside it");
  EXPECT_FALSE(e.shadows);
}

TEST(ShadowAnalysis, LightInsideTheBoxIsNotProvenSafe) {
  Scene s;
  s.objects.push_back(cube("box", {0, 0, 0}, 1));
  s.lights.push_back(white_light({0.5, 0, 0}, 0.2, 1, 1));
  const EffectSet e = effects(with_camera(s));
  ASSERT_EQ(e.shadow_passes.size(), 1u);
  EXPECT_TRUE(e.shadow_passes[0].simulate);
  EXPECT_TRUE(e.shadows);
}

TEST(ShadowAnalysis, NonConvexClosedMeshIsSimulated) {
  Scene s;
  SceneObject o = cube("dented", {0, 0, 0}, 1);
  o.mesh.positions[7] = {0.2, 0.2, 0.2};  // the corner (+1, +1, +1) pushed in: a concave dent
  s.objects.push_back(o);
  s.lights.push_back(white_light({4, 3, 5}, 0.2, 1, 1));
  const EffectSet e = effects(with_camera(s));
  EXPECT_TRUE(e.shadow_passes.at(0).simulate);
  EXPECT_EQ(e.shadow_passes[0].reason, "object 0 (dented) may shadow itself");
}

TEST(ShadowAnalysis, PlateOverFloorIsSimulated) {
  Scene s;
  s.objects.push_back(square("floor", {0, 0, 0}, 2));
  s.objects.push_back(square("plate", {0, 0, 1}, 0.5));
  s.lights.push_back(white_light({0, 0, 3}, 0.2, 1, 1));
  const EffectSet e = effects(with_camera(s));
  EXPECT_TRUE(e.shadow_passes.at(0).simulate);
  EXPECT_EQ(describe_shadow_pass(e.shadow_passes[0]),
            "shadow pass: simulated (object 1 (plate) may stand between object 0 (floor) and the light)");
  EXPECT_NE(std::find(e.needed.begin(), e.needed.end(), "shadows"), e.needed.end());
}

TEST(ShadowAnalysis, AllFacesInOnePlane) {
  Scene s;
  s.objects.push_back(square("a", {0, 0, 0}, 1));
  s.objects.push_back(square("b", {3, 0, 0}, 1));
  s.lights.push_back(white_light({0, 0, 3}, 0.2, 1, 1));
  const EffectSet e = effects(with_camera(s));
  EXPECT_EQ(describe_shadow_pass(e.shadow_passes.at(0)), "skipped: all faces lie in one plane");
}

TEST(ShadowAnalysis, BoxesThatCannotMeetTheLightsViewAreSkipped) {
  Scene s;
  s.objects.push_back(cube("left", {-3, 0, 0}, 1));
  s.objects.push_back(cube("right", {3, 0, 0}, 1));
  s.lights.push_back(white_light({0, 0, 5}, 0.2, 1, 1));  // above, between them
  EffectSet e = effects(with_camera(s));
  EXPECT_FALSE(e.shadow_passes.at(0).simulate);
  EXPECT_NE(e.shadow_passes[0].reason.find("no object shadows itself"), std::string::npos);
  s.lights[0].position = {8, 0, 0};  // on the axis: the right cube stands between the left and the light
  e = effects(with_camera(s));
  EXPECT_TRUE(e.shadow_passes.at(0).simulate);
  EXPECT_EQ(e.shadow_passes[0].reason, "object 1 (right) may stand between object 0 (left) and the light");
}

TEST(ShadowAnalysis, SpotConeThatMissesEverythingIsSkipped) {
  Scene s;
  s.objects.push_back(square("floor", {0, 0, 0}, 2));
  s.objects.push_back(square("plate", {0, 0, 1}, 0.5));
  PhongLight spot = white_light({0, 0, 3}, 0.2, 1, 1, LightType::Spot);
  spot.direction = {0, 0, 1};  // pointing up, away from both
  spot.cutoff_deg = 30;
  s.lights.push_back(spot);
  const EffectSet e = effects(with_camera(s));
  EXPECT_FALSE(e.shadow_passes.at(0).simulate);
}

TEST(ShadowAnalysis, OffMeansNoPassesAndFullShaderRunsThemAll) {
  Scene s;
  s.objects.push_back(cube("box", {0, 0, 0}, 1));
  s.lights.push_back(white_light({4, 3, 5}, 0.2, 1, 1));
  s = with_camera(s);
  s.render.shadows = false;
  EffectSet e = effects(s);
  EXPECT_TRUE(e.shadow_passes.empty());
  bool skipped = false;
  for (const auto& k : e.skipped) skipped = skipped || (k.effect == "shadows" && k.reason == "not asked for");
  EXPECT_TRUE(skipped);
  s.render.shadows = true;
  e = analyze_effects(s, {}, true, analyze_geometry(s), effective_camera(s), 1.0);
  EXPECT_TRUE(e.shadow_passes.at(0).simulate);
}

}  // namespace
}  // namespace shadow_analysis_test
}  // namespace pv
