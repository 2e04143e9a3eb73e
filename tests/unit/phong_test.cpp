// The CPU Phong contract against values derived by hand from the formula.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "lighting/phong.hpp"
#include "lighting_builders.hpp"

namespace pv {
namespace phong_test {
namespace {

using test::grey_material;
using test::kOrigin;
using test::kPhong;
using test::kPhongTwoSided;
using test::kUp;
using test::white_light;

TEST(Phong, LightStraightAboveEyeStraightAbove) {
  // N = L = V = +z: cos_nl = 1, R = 2N - L = +z, cos_vr = 1.
  // I = 0.1*0.5 + 0.6*1*1 + 0.3*1*1 = 0.95
  auto m = grey_material(0.1, 0.6, 0.3, 20);
  std::array l{white_light({0, 0, 3}, 0.5, 1, 1)};
  PhongDetail d;
  rgb I = phong_shade(m, l, kPhong, kOrigin, kUp, {0, 0, 7}, {}, &d);
  EXPECT_DOUBLE_EQ(I.r, 0.95);
  EXPECT_DOUBLE_EQ(d.lights[0].cos_nl, 1.0);
  EXPECT_DOUBLE_EQ(d.lights[0].cos_vr, 1.0);
  EXPECT_DOUBLE_EQ(d.lights[0].reflected.z, 1.0);
}

TEST(Phong, LightAt45DegreesEyeAboveDiffuseAndSpecular) {
  // L = (1,0,1)/sqrt2, cos_nl = 1/sqrt2; R = 2 cos N - L = (-1,0,1)/sqrt2;
  // V = +z: cos_vr = 1/sqrt2; cos^2 = 1/2.
  auto m = grey_material(0, 1, 1, 2);
  std::array l{white_light({1, 0, 1}, 0, 1, 1)};
  PhongDetail d;
  rgb I = phong_shade(m, l, kPhong, kOrigin, kUp, {0, 0, 4}, {}, &d);
  EXPECT_NEAR(d.lights[0].diffuse.r, 1.0 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(d.lights[0].specular.r, 0.5, 1e-15);
  EXPECT_NEAR(d.lights[0].reflected.x, -1.0 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(I.g, 1.0 / std::sqrt(2.0) + 0.5, 1e-15);
}

TEST(Phong, LightBehindFaceGivesAmbientOnly) {
  // cos_nl = -1: diffuse max(-1,0) = 0, specular gated to 0 even though
  // R = -2N - L = ... would line up with V on the lit side.
  auto m = grey_material(0.2, 0.8, 0.9, 10);
  std::array l{white_light({0, 0, -2}, 0.5, 1, 1)};
  PhongDetail d;
  rgb I = phong_shade(m, l, kPhong, kOrigin, kUp, {0, 0, 3}, {}, &d);
  EXPECT_DOUBLE_EQ(I.r, 0.1);
  EXPECT_DOUBLE_EQ(d.lights[0].cos_nl, -1.0);
  EXPECT_EQ(d.lights[0].specular.r, 0.0);
}

TEST(Phong, UngatedSpecularShowsSpuriousHighlight) {
  // Light and eye both below a face whose normal is +z (one-sided): cos_nl = -1/sqrt2.
  // R = 2 cos_nl N - L = (0,0,-sqrt2) - (1,0,-1)/sqrt2 = (-1,0,-1)/sqrt2 = V, so cos_vr = 1:
  // ungated shaders draw a full highlight on the unlit side; the contract's gate draws none.
  auto m = grey_material(0, 0, 1, 1);
  std::array l{white_light({1, 0, -1}, 0, 0, 1)};
  PhongTerms ungated;
  ungated.ungated_specular = true;
  PhongDetail d;
  rgb I = phong_shade(m, l, kPhong, kOrigin, kUp, {-1, 0, -1}, ungated, &d);
  // R = (-1,0,-1)/sqrt2, V = (-1,0,-1)/sqrt2: cos_vr = 1, a = 1.
  EXPECT_NEAR(I.r, 1.0, 1e-15);
  rgb J = phong_shade(m, l, kPhong, kOrigin, kUp, {-1, 0, -1});
  EXPECT_EQ(J.r, 0.0);
}

TEST(Phong, GrazingLightGivesNoDiffuseNoSpecular) {
  // L in the plane: cos_nl = 0 -> diffuse 0, and the gate (cos_nl > 0) drops specular.
  auto m = grey_material(0.25, 1, 1, 0);
  std::array l{white_light({5, 0, 0}, 0.4, 1, 1)};
  PhongDetail d;
  rgb I = phong_shade(m, l, kPhong, kOrigin, kUp, {0, 0, 1}, {}, &d);
  EXPECT_DOUBLE_EQ(d.lights[0].cos_nl, 0.0);
  EXPECT_DOUBLE_EQ(I.r, 0.1);
}

TEST(Phong, ExponentZeroGivesFactorOneWhereLit) {
  // a = 0: cos^0 = 1 wherever lit, even where cos_vr = 0 (pow(0,0) undefined in GLSL).
  // Light at (1,0,1), eye at (-1,0,1)... R = (-1,0,1)/sqrt2 = V -> choose eye at (1,0,1)
  // so that dot(R, V) = 0 exactly: V = (1,0,1)/sqrt2, R = (-1,0,1)/sqrt2.
  auto m = grey_material(0, 0, 0.7, 0);
  std::array l{white_light({1, 0, 1}, 0, 0, 1)};
  PhongDetail d;
  rgb I = phong_shade(m, l, kPhong, kOrigin, kUp, {1, 0, 1}, {}, &d);
  EXPECT_NEAR(d.lights[0].cos_vr, 0.0, 1e-16);
  EXPECT_DOUBLE_EQ(I.r, 0.7);
  EXPECT_EQ(specular_power(0.0, 0.0), 1.0);
  EXPECT_EQ(specular_power(0.0, 5.0), 0.0);
}

TEST(Phong, LightAtThePointAddsOnlyAmbient) {
  auto m = grey_material(0.5, 1, 1, 8);
  std::array l{white_light({0, 0, 0}, 0.4, 1, 1)};
  rgb I = phong_shade(m, l, kPhong, kOrigin, kUp, {0, 0, 1});
  EXPECT_DOUBLE_EQ(I.r, 0.2);
  EXPECT_TRUE(std::isfinite(I.g));
}

TEST(Phong, DegenerateFaceGetsAmbientOnly) {
  auto m = grey_material(0.5, 1, 1, 8);
  std::array l{white_light({0, 0, 2}, 0.4, 1, 1)};
  rgb I = phong_shade(m, l, kPhong, kOrigin, glm::dvec3(0.0), {0, 0, 1});
  EXPECT_DOUBLE_EQ(I.b, 0.2);
}

TEST(Phong, SeveralLightsAreSummedChannelByChannel) {
  // Light 1 red from above: I = 0.5*1 (diffuse) ; light 2 green from above: 0.5*1.
  // Ambient 0.1 * (0.2 + 0.3) per channel.
  PhongMaterial m = grey_material(0.1, 0.5, 0, 1);
  PhongLight l1 = white_light({0, 0, 1}, 0.2, 0, 0);
  l1.diffuse = rgb(1, 0, 0);
  PhongLight l2 = white_light({0, 0, 2}, 0.3, 0, 0);
  l2.diffuse = rgb(0, 1, 0);
  std::array l{l1, l2};
  rgb I = phong_shade(m, l, kPhong, kOrigin, kUp, {0, 0, 1});
  EXPECT_NEAR(I.r, 0.5 + 0.05, 1e-15);
  EXPECT_NEAR(I.g, 0.5 + 0.05, 1e-15);
  EXPECT_NEAR(I.b, 0.05, 1e-15);
}

TEST(Phong, SeenFromBehindOneSidedVersusTwoSided) {
  // Face normal +z, light and eye below: one-sided keeps N = +z (light behind), ambient only;
  // two-sided flips N to -z: diffuse 1, specular 1 (V = L = R).
  auto m = grey_material(0.1, 0.5, 0.25, 4);
  std::array l{white_light({0, 0, -3}, 1, 1, 1)};
  rgb one = phong_shade(m, l, kPhong, kOrigin, kUp, {0, 0, -5});
  rgb two = phong_shade(m, l, kPhongTwoSided, kOrigin, kUp, {0, 0, -5});
  EXPECT_DOUBLE_EQ(one.r, 0.1);
  EXPECT_DOUBLE_EQ(two.r, 0.1 + 0.5 + 0.25);
}

TEST(Phong, ClampingToEightBits) {
  EXPECT_EQ(to_rgb8(-0.5), 0);
  EXPECT_EQ(to_rgb8(0.0), 0);
  EXPECT_EQ(to_rgb8(1.0), 255);
  EXPECT_EQ(to_rgb8(7.0), 255);
  EXPECT_EQ(to_rgb8(0.5), 128);  // round(127.5) = 128
  EXPECT_EQ(to_rgb8(100.0 / 255.0), 100);
  EXPECT_EQ(to_rgb8(std::nan("")), 0);
  EXPECT_EQ(to_rgb8(INFINITY), 255);
}

}  // namespace
}  // namespace phong_test
}  // namespace pv
