// The version 2 lighting equation on the CPU (attenuation, spot and directional
// lights, emission, scene ambient, Blinn) against values derived by hand.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "lighting/phong.hpp"
#include "lighting_builders.hpp"

namespace pv {
namespace light_casters_test {
namespace {

using test::kBlinn;
using test::kOrigin;
using test::kPhong;
using test::kUp;
PhongMaterial material(double ma, double md, double ms, double a) {
  return test::grey_material(ma, md, ms, a);
}
PhongLight light(LightType type, glm::dvec3 pos, double la, double ld, double ls) {
  return test::white_light(pos, la, ld, ls, type);
}

TEST(LightCasters, AttenuationDividesEveryTerm) {
  // d = 2: k_c + k_l d + k_q d^2 = 1 + 0.5*2 + 0.25*4 = 3, att = 1/3;
  // cos_nl = 1: I = (0.3*1 + 0.6*1*1) / 3 = 0.3.
  std::array l{light(LightType::Point, {0, 0, 2}, 1, 1, 1)};
  l[0].attenuation = {1, 0.5, 0.25};
  PhongDetail d;
  const rgb I = phong_shade(material(0.3, 0.6, 0, 8), l, kPhong, kOrigin, kUp, {0, 0, 5}, {}, &d);
  EXPECT_NEAR(I.r, 0.3, 1e-15);
  EXPECT_NEAR(d.lights[0].attenuation, 1.0 / 3.0, 1e-15);
  EXPECT_DOUBLE_EQ(d.lights[0].distance, 2.0);
}

TEST(LightCasters, SpotInsideConeUsesExponentOutsideGivesZero) {
  // Light at (0,0,2) aimed down -z, cutoff 30 deg, e = 2.
  // O = (1,0,0): L = (-1,0,2)/sqrt5, s = 2/sqrt5 (26.57 deg, inside), spot = s^2 = 0.8;
  // cos_nl = 2/sqrt5: I = 0.8 * (0.5*0.2 + 1*1*2/sqrt5).
  std::array l{light(LightType::Spot, {0, 0, 2}, 0.2, 1, 0)};
  l[0].direction = {0, 0, -3};  // not unit: normalized by the equation
  l[0].cutoff_deg = 30;
  l[0].spot_exponent = 2;
  const PhongMaterial m = material(0.5, 1, 0, 8);
  PhongDetail d;
  const rgb in = phong_shade(m, l, kPhong, {1, 0, 0}, kUp, {0, 0, 5}, {}, &d);
  EXPECT_NEAR(d.lights[0].spot_cos, 2.0 / std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(d.lights[0].spot, 0.8, 1e-15);
  EXPECT_NEAR(in.r, 0.8 * (0.1 + 2.0 / std::sqrt(5.0)), 1e-15);
  // O = (2,0,0): s = 2/sqrt8 (45 deg, outside): even the ambient term is 0.
  const rgb out = phong_shade(m, l, kPhong, {2, 0, 0}, kUp, {0, 0, 5});
  EXPECT_EQ(out.r, 0.0);
}

TEST(LightCasters, SpotExponentZeroIsOneInsideTheCone) {
  std::array l{light(LightType::Spot, {0, 0, 2}, 0, 1, 0)};
  l[0].cutoff_deg = 30;
  // O = (1,0,0): inside (26.57 deg); spot = 1, cos_nl = 2/sqrt5.
  EXPECT_NEAR(phong_shade(material(0, 1, 0, 8), l, kPhong, {1, 0, 0}, kUp, {0, 0, 5}).g, 2.0 / std::sqrt(5.0),
              1e-15);
}

TEST(LightCasters, DirectionalIgnoresDistanceAndAttenuation) {
  // direction (-1,0,-1): L = (1,0,1)/sqrt2 everywhere, att = 1 whatever [k_c,k_l,k_q] says.
  std::array l{light(LightType::Directional, {0, 0, 0.001}, 0, 1, 0)};
  l[0].direction = {-1, 0, -1};
  l[0].attenuation = {0, 0, 5};
  PhongDetail d;
  const rgb I = phong_shade(material(0, 1, 0, 8), l, kPhong, {100, 50, 0}, kUp, {0, 0, 5}, {}, &d);
  EXPECT_NEAR(I.r, 1.0 / std::sqrt(2.0), 1e-15);
  EXPECT_EQ(d.lights[0].attenuation, 1.0);
  EXPECT_NEAR(d.lights[0].to_light.x, 1.0 / std::sqrt(2.0), 1e-15);
}

TEST(LightCasters, DirectionalParallelToFaceGivesAmbientOnly) {
  // direction (1,0,0) in the face's plane: cos_nl = 0, so no diffuse and the gate closes
  // the specular even at a = 0; the ambient term stays: 0.5 * 0.4.
  std::array l{light(LightType::Directional, {}, 0.4, 1, 1)};
  l[0].direction = {1, 0, 0};
  PhongDetail d;
  const rgb I = phong_shade(material(0.5, 1, 1, 0), l, kPhong, kOrigin, kUp, {-1, 0, 1}, {}, &d);
  EXPECT_EQ(d.lights[0].cos_nl, 0.0);
  EXPECT_EQ(d.lights[0].specular.r, 0.0);
  EXPECT_DOUBLE_EQ(I.r, 0.2);
}

TEST(LightCasters, LightOnTheFaceWithZeroConstantTermAddsNothing) {
  // The light at O: L undefined, only the ambient term, times att = 1/k_c; k_c = 0 gives 0.
  std::array l{light(LightType::Point, kOrigin, 0.5, 1, 1)};
  l[0].attenuation = {0, 1, 1};
  const PhongMaterial m = material(0.4, 1, 1, 8);
  EXPECT_EQ(phong_shade(m, l, kPhong, kOrigin, kUp, {0, 0, 5}).r, 0.0);
  l[0].attenuation = {2, 1, 1};  // att = 1/2: I = 0.4*0.5/2
  EXPECT_DOUBLE_EQ(phong_shade(m, l, kPhong, kOrigin, kUp, {0, 0, 5}).r, 0.1);
  // A spot light at O: spot = 1 whatever its axis.
  l[0].type = LightType::Spot;
  l[0].direction = {0, 0, 1};
  l[0].cutoff_deg = 1;
  EXPECT_DOUBLE_EQ(phong_shade(m, l, kPhong, kOrigin, kUp, {0, 0, 5}).r, 0.1);
}

TEST(LightCasters, ZeroConstantTermNearTheLightStaysFinite) {
  // k_q only, d = 0.5: att = 1/0.25 = 4; cos_nl = 1: I = 4 * 0.2 * 1.
  std::array l{light(LightType::Point, {0, 0, 0.5}, 0, 1, 0)};
  l[0].attenuation = {0, 0, 1};
  EXPECT_DOUBLE_EQ(phong_shade(material(0, 0.2, 0, 8), l, kPhong, kOrigin, kUp, {0, 0, 5}).r, 0.8);
  // d = 1e-160: 1/d^2 = 1e320 overflows double; att is capped, never Inf.
  l[0].position = {0, 0, 1e-160};
  PhongDetail d;
  const rgb I = phong_shade(material(0, 0.2, 0, 8), l, kPhong, kOrigin, kUp, {0, 0, 5}, {}, &d);
  EXPECT_TRUE(std::isfinite(I.r));
  EXPECT_EQ(d.lights[0].attenuation, kMaxAttenuation);
  EXPECT_GT(I.r, 1.0);  // saturates
}

TEST(LightCasters, BlinnUsesTheHalfVector) {
  // L = (1,0,1)/sqrt2, V = +z: H bisects them, 22.5 deg from N;
  // cos^2(22.5 deg) = (1 + cos 45 deg)/2 = (1 + 1/sqrt2)/2.
  std::array l{light(LightType::Point, {1, 0, 1}, 0, 0, 1)};
  PhongDetail d;
  const rgb I = phong_shade(material(0, 0, 1, 2), l, kBlinn, kOrigin, kUp, {0, 0, 4}, {}, &d);
  EXPECT_NEAR(d.lights[0].cos_nh, std::cos(M_PI / 8), 1e-15);
  EXPECT_NEAR(I.r, (1 + 1 / std::sqrt(2.0)) / 2, 1e-15);
  // Phong's R.V for the same geometry: R = (-1,0,1)/sqrt2, cos^2 = 1/2.
  EXPECT_NEAR(phong_shade(material(0, 0, 1, 2), l, kPhong, kOrigin, kUp, {0, 0, 4}).r, 0.5, 1e-15);
}

TEST(LightCasters, BlinnWithLPlusVZeroHasNoHighlight) {
  // Light straight above, eye straight below (one-sided: the face keeps N = +z,
  // cos_nl = 1): V = -L, H undefined, spec = 0 also at a = 0; diffuse stays 1 * 0.6.
  std::array l{light(LightType::Point, {0, 0, 3}, 0, 1, 1)};
  for (double a : {0.0, 10.0}) {
    PhongDetail d;
    const rgb I = phong_shade(material(0, 0.6, 1, a), l, kBlinn, kOrigin, kUp, {0, 0, -3}, {}, &d);
    EXPECT_EQ(d.lights[0].half_vector, glm::dvec3(0.0));
    EXPECT_EQ(d.lights[0].specular.r, 0.0) << "a = " << a;
    EXPECT_DOUBLE_EQ(I.r, 0.6);
  }
}

TEST(LightCasters, EmissionAndSceneAmbientNeedNoLight) {
  // No lights: I = m_e + m_a * g_a = (0.1,0.2,0.3) + 0.5*(0.2,0.4,0); also on a degenerate face.
  PhongMaterial m = material(0.5, 1, 1, 8);
  m.emission = {0.1, 0.2, 0.3};
  const SceneLighting scene{rgb(0.2, 0.4, 0.0), SpecularModel::Phong, false};
  for (const glm::dvec3& n : {kUp, glm::dvec3(0.0)}) {
    const rgb I = phong_shade(m, {}, scene, kOrigin, n, {0, 0, 5});
    EXPECT_DOUBLE_EQ(I.r, 0.2);
    EXPECT_DOUBLE_EQ(I.g, 0.4);
    EXPECT_DOUBLE_EQ(I.b, 0.3);
  }
  // Scene ambient is not attenuated: a light with att = 1/3 adds only its own share.
  std::array l{light(LightType::Point, {0, 0, 2}, 0.3, 0, 0)};
  l[0].attenuation = {3, 0, 0};
  EXPECT_DOUBLE_EQ(phong_shade(m, l, scene, kOrigin, kUp, {0, 0, 5}).r, 0.1 + 0.5 * 0.2 + 0.5 * 0.3 / 3);
}

TEST(LightCasters, SceneAmbientFollowsTheAmbientSwitch) {
  PhongMaterial m = material(0.5, 0, 0, 8);
  PhongTerms off;
  off.ambient = false;
  const SceneLighting scene{rgb(1.0), SpecularModel::Phong, false};
  EXPECT_EQ(phong_shade(m, {}, scene, kOrigin, kUp, {0, 0, 5}, off).r, 0.0);
}

}  // namespace
}  // namespace light_casters_test
}  // namespace pv
