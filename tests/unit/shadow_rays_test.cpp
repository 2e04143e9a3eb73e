// Shadow rays (vis) against cases worked out by hand: a plate over a floor.
#include <gtest/gtest.h>

#include <array>

#include "lighting_builders.hpp"
#include "reference/probe.hpp"
#include "reference/shadow_rays.hpp"
#include "../support/cameras.hpp"

namespace pv {
namespace shadow_rays_test {
namespace {

using test::grey_material;
using test::white_light;

// A square of half-size h centred at c in the plane z = c.z, N = +z.
std::array<glm::dvec3, 4> square(glm::dvec3 c, double h) {
  return {c + glm::dvec3{-h, -h, 0}, c + glm::dvec3{h, -h, 0}, c + glm::dvec3{h, h, 0},
          c + glm::dvec3{-h, h, 0}};
}

SceneObject plate(const char* name, glm::dvec3 c, double h) {
  SceneObject o;
  o.name = name;
  const auto q = square(c, h);
  o.mesh.add_polygon(q);
  o.material = grey_material(0.2, 0.6, 0.3, 8);
  return o;
}

// Floor [-2, 2]^2 at z = 0 (object 0), plate [-0.5, 0.5]^2 at z = 1 (object 1),
// light on the axis at z = 3. The plate's shadow on the floor: a point (x, y, 0)
// sees the light through z = 1 at (2/3)(x, y), so |x|, |y| < 0.75 is shadowed.
Scene plate_over_floor() {
  Scene s;
  s.render.shadows = true;
  s.objects.push_back(plate("floor", {0, 0, 0}, 2));
  s.objects.push_back(plate("plate", {0, 0, 1}, 0.5));
  s.lights.push_back(white_light({0, 0, 3}, 0.5, 1, 1));
  return s;
}

SurfaceHit on(std::size_t object, glm::dvec3 p) { return SurfaceHit{object, 0, p, 5.0}; }

TEST(ShadowRays, PlateShadowsTheFloorUnderIt) {
  const Scene s = plate_over_floor();
  const SceneRaycaster caster(s);
  const ShadowRay r = trace_shadow_ray(caster, s.lights[0], on(0, {0, 0, 0}));
  EXPECT_FALSE(r.visible);
  ASSERT_TRUE(r.blocker.has_value());
  EXPECT_EQ(r.blocker->object, 1u);
  EXPECT_EQ(r.blocker->face, 0u);
  EXPECT_NEAR(r.blocker->point.z, 1.0, 1e-12);  // where the segment crosses the plate
  EXPECT_NEAR(r.blocker->t, 1.0, 1e-12);
}

TEST(ShadowRays, ShadowBoundaryIsThePlateProjectedFromTheLight) {
  const Scene s = plate_over_floor();
  const SceneRaycaster caster(s);
  EXPECT_FALSE(trace_shadow_ray(caster, s.lights[0], on(0, {0.74, 0.74, 0})).visible);
  EXPECT_FALSE(trace_shadow_ray(caster, s.lights[0], on(0, {-0.74, 0.2, 0})).visible);
  EXPECT_TRUE(trace_shadow_ray(caster, s.lights[0], on(0, {0.76, 0, 0})).visible);
  EXPECT_TRUE(trace_shadow_ray(caster, s.lights[0], on(0, {1.5, -1.5, 0})).visible);
}

TEST(ShadowRays, OwnFaceNeverShadowsAndTheSegmentIsOpen) {
  Scene s = plate_over_floor();
  const SceneRaycaster caster(s);
  EXPECT_TRUE(trace_shadow_ray(caster, s.lights[0], on(1, {0, 0, 1})).visible);  // the plate's top
  PhongLight between = s.lights[0];
  between.position = {0, 0, 0.5};  // under the plate: nothing between it and the floor
  EXPECT_TRUE(trace_shadow_ray(caster, between, on(0, {0, 0, 0})).visible);
  PhongLight on_plate = s.lights[0];
  on_plate.position = {0, 0, 1};  // on the plate: the open segment ends before it
  EXPECT_TRUE(trace_shadow_ray(caster, on_plate, on(0, {0, 0, 0})).visible);
}

TEST(ShadowRays, DirectionalLightCastsTheRayToInfinity) {
  Scene s = plate_over_floor();
  PhongLight sun = white_light({0, 0, 0}, 0.5, 1, 1, LightType::Directional);
  sun.direction = {0, 0, -2};  // straight down: the shadow is the plate itself, |x|, |y| < 0.5
  const SceneRaycaster caster(s);
  EXPECT_FALSE(trace_shadow_ray(caster, sun, on(0, {0.49, 0, 0})).visible);
  EXPECT_TRUE(trace_shadow_ray(caster, sun, on(0, {0.51, 0, 0})).visible);
  sun.direction = {0, 0, 1};  // travelling up: the plate's point looks down at the floor
  const ShadowRay up = trace_shadow_ray(caster, sun, on(1, {0, 0, 1}));
  EXPECT_FALSE(up.visible);
  ASSERT_TRUE(up.blocker.has_value());
  EXPECT_EQ(up.blocker->object, 0u);
  EXPECT_FALSE(trace_shadow_ray(caster, sun, on(1, {0.4, 0.4, 1})).visible);
  EXPECT_TRUE(trace_shadow_ray(caster, sun, on(0, {1.5, 0, 0})).visible);  // nothing under the floor
}

TEST(ShadowRays, VisibilityIsEmptyWhenShadowsAreOff) {
  Scene s = plate_over_floor();
  s.render.shadows = false;
  const SceneRaycaster caster(s);
  EXPECT_TRUE(light_visibility(s, caster, on(0, {0, 0, 0})).empty());
  s.render.shadows = true;
  const auto vis = light_visibility(s, caster, on(0, {0, 0, 0}));
  ASSERT_EQ(vis.size(), 1u);
  EXPECT_EQ(vis[0], 0.0);
}

TEST(ShadowRays, ShadowRemovesDiffuseAndSpecularNeverAmbientOrEmission) {
  PhongMaterial m = grey_material(0.2, 0.6, 0.3, 8);
  m.emission = rgb(0.05);
  const PhongLight l = white_light({0, 0, 3}, 0.5, 1, 1);
  const std::array<double, 1> shadowed{0.0};
  PhongDetail d;
  const rgb I = phong_shade(m, std::span(&l, 1), SceneLighting{rgb(0.1), SpecularModel::Phong, false},
                            {0, 0, 0}, {0, 0, 1}, {0, 0, 5}, {}, &d, shadowed);
  // m_e + m_a g_a + m_a l_a = 0.05 + 0.02 + 0.1
  EXPECT_NEAR(I.r, 0.17, 1e-15);
  EXPECT_EQ(d.lights[0].visibility, 0.0);
  EXPECT_EQ(d.lights[0].diffuse, rgb(0.0));
  const rgb lit = phong_shade(m, std::span(&l, 1), SceneLighting{rgb(0.1), SpecularModel::Phong, false},
                              {0, 0, 0}, {0, 0, 1}, {0, 0, 5});
  // + m_d l_d cos_nl + m_s l_s (R.V)^8 with L = R = V = +z: 0.6 + 0.3
  EXPECT_NEAR(lit.r, 0.17 + 0.9, 1e-15);
}

// Camera on +z, 90 degrees, 4 x 4: pixel (x, y) meets z = 0 at 5 (sx, sy), with
// sx = (x + 0.5)/2 - 1 and sy = 1 - (y + 0.5)/2. Pixel (2, 1) sees the floor at
// (1.25, 1.25, 0); the light at (2.5, 2.5, 2) is seen from there through
// (1.875, 1.875, 1), the centre of a small plate that the eye ray (through
// (1, 1, 1)) misses.
TEST(ShadowRays, ProbeNamesTheBlocker) {
  Scene s;
  s.has_camera = true;
  s.camera = test::aimed_at_origin({0, 0, 5}, 90, 100);
  s.render.shadows = true;
  s.objects.push_back(plate("floor", {0, 0, 0}, 4));
  s.objects.push_back(plate("plate", {1.875, 1.875, 1}, 0.2));
  s.lights.push_back(white_light({2.5, 2.5, 2}, 0.5, 1, 1));
  const SceneRaycaster caster(s);
  const PixelProbe p = probe_pixel(s, caster, 4, 4, 2, 1);
  ASSERT_TRUE(p.hit.has_value());
  EXPECT_EQ(p.hit->object, 0u);
  EXPECT_NEAR(p.total.r, 0.2 * 0.5, 1e-15);  // m_a l_a only
  const nlohmann::json j = probe_json(s, p);
  EXPECT_EQ(j["lights"][0]["visible"], false);
  EXPECT_EQ(j["lights"][0]["blocked_by"]["object"], 1);
  EXPECT_EQ(j["lights"][0]["blocked_by"]["face"], 0);
  EXPECT_NEAR(j["lights"][0]["blocked_by"]["point"][0].get<double>(), 1.875, 1e-12);
  EXPECT_NEAR(j["lights"][0]["blocked_by"]["point"][2].get<double>(), 1.0, 1e-12);
  const PixelProbe lit = probe_pixel(s, caster, 4, 4, 1, 1);  // floor (-1.25, 1.25): seen past the plate
  EXPECT_EQ(probe_json(s, lit)["lights"][0]["visible"], true);
  EXPECT_TRUE(probe_json(s, lit)["lights"][0]["blocked_by"].is_null());
  EXPECT_GT(lit.total.r, 0.2 * 0.5 + 0.1);
}

}  // namespace
}  // namespace shadow_rays_test
}  // namespace pv
