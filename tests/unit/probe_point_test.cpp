// probe_point: the stored point O projected again (pixel by the pinhole
// formula), the contract evaluated at O from the current eye, and O reported
// hidden behind a face in front of it or off screen.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "reference/probe_point.hpp"
#include "../support/cameras.hpp"

namespace pv {
namespace probe_point_test {
namespace {

constexpr int kW = 200, kH = 100;

SceneObject square(const std::string& name, const glm::dvec3& c, double half) {
  SceneObject o;
  o.name = name;
  const glm::dvec3 pts[] = {c + glm::dvec3(-half, -half, 0), c + glm::dvec3(half, -half, 0),
                            c + glm::dvec3(half, half, 0), c + glm::dvec3(-half, half, 0)};  // N = +Z
  o.mesh.add_polygon(pts);
  return o;
}

Scene quad_scene() {
  Scene s;
  s.objects.push_back(square("quad", {0, 0, 0}, 1.0));
  PhongLight l;
  l.position = {0.5, 1.0, 2.0};
  s.lights.push_back(l);
  s.camera = test::aimed_at_origin({0, 0, 3}, 60, 100);
  s.has_camera = true;
  return s;
}

const SurfaceHit kO{0, 0, {0.25, 0.1, 0.0}, 3.0};

TEST(ProbePoint, ProjectsOByThePinholeFormula) {
  const Scene s = quad_scene();
  const SceneRaycaster rc(s);
  const PointProbe p = probe_point(s, rc, kW, kH, kO);
  // Seen from (0, 0, 3) down -Z: x_ndc = (x / 3) / (aspect tan 30deg), y_ndc = (y / 3) / tan 30deg.
  const double t = std::tan(M_PI / 6.0), aspect = double(kW) / kH;
  const double px = (0.25 / 3.0 / (aspect * t) + 1.0) * 0.5 * kW;  // 107.2169
  const double py = (1.0 - 0.1 / 3.0 / t) * 0.5 * kH;              // 47.1133
  EXPECT_NEAR(p.pixel_x, px, 1e-9);
  EXPECT_NEAR(p.pixel_y, py, 1e-9);
  EXPECT_EQ(p.probe.x, 107);
  EXPECT_EQ(p.probe.y, 47);
  EXPECT_EQ(p.visibility, ProbeVisibility::Visible);
  ASSERT_TRUE(p.probe.hit);
  EXPECT_EQ(p.probe.hit->point, kO.point);
  EXPECT_EQ(p.probe.detail.normal, glm::dvec3(0, 0, 1));
  const glm::dvec3 l = glm::normalize(glm::dvec3(0.5, 1.0, 2.0) - kO.point);
  EXPECT_NEAR(p.probe.detail.lights[0].cos_nl, l.z, 1e-15);  // N = +Z
}

TEST(ProbePoint, AnotherEyeGivesAnotherViewVectorAtTheSameO) {
  Scene s = quad_scene();
  s.camera.eye = {2, 1, 2};
  const SceneRaycaster rc(s);
  const PointProbe p = probe_point(s, rc, kW, kH, kO);
  EXPECT_EQ(p.visibility, ProbeVisibility::Visible);
  EXPECT_EQ(p.probe.hit->point, kO.point);
  const glm::dvec3 v = glm::normalize(glm::dvec3(2, 1, 2) - kO.point);
  EXPECT_NEAR(glm::length(p.probe.detail.to_viewer - v), 0.0, 1e-15);
}

TEST(ProbePoint, AFaceInFrontHidesO) {
  Scene s = quad_scene();
  // The eye's ray to O crosses z = 1 at (0, 0, 3) + (O - (0, 0, 3)) * 2/3.
  const glm::dvec3 m = glm::dvec3(0, 0, 3) + (kO.point - glm::dvec3(0, 0, 3)) * (2.0 / 3.0);
  s.objects.push_back(square("occluder", m, 0.05));
  const SceneRaycaster rc(s);
  EXPECT_EQ(probe_point(s, rc, kW, kH, kO).visibility, ProbeVisibility::Hidden);
  // Moved aside by 0.2 (more than its half size), it no longer covers O.
  s.objects[1] = square("occluder", m + glm::dvec3(0.2, 0, 0), 0.05);
  const SceneRaycaster rc2(s);
  EXPECT_EQ(probe_point(s, rc2, kW, kH, kO).visibility, ProbeVisibility::Visible);
}

TEST(ProbePoint, BehindTheEyeOrOutsideTheImageIsOffScreen) {
  Scene s = quad_scene();
  s.camera.target = {0, 0, 6};  // looking away from the quad
  const SceneRaycaster rc(s);
  const PointProbe behind = probe_point(s, rc, kW, kH, kO);
  EXPECT_EQ(behind.visibility, ProbeVisibility::OffScreen);
  EXPECT_EQ(behind.probe.hit->point, kO.point) << "O is kept";
  Scene side = quad_scene();
  side.camera.eye = {10, 0, 3};
  side.camera.target = {10, 0, 0};  // O is 9.75 to the left: outside a 60 degree view from 3 away
  const SceneRaycaster rc3(side);
  const PointProbe p = probe_point(side, rc3, kW, kH, kO);
  EXPECT_EQ(p.visibility, ProbeVisibility::OffScreen);
  EXPECT_GE(p.probe.x, 0);
  EXPECT_LT(p.probe.x, kW);
  Scene far = quad_scene();
  far.camera.far_plane = 2.5;  // O's view depth is 3
  const SceneRaycaster rc4(far);
  EXPECT_EQ(probe_point(far, rc4, kW, kH, kO).visibility, ProbeVisibility::OffScreen);
}

TEST(ProbePoint, VisibilityNames) {
  EXPECT_STREQ(probe_visibility_name(ProbeVisibility::Visible), "visible");
  EXPECT_STREQ(probe_visibility_name(ProbeVisibility::Hidden), "hidden");
  EXPECT_STREQ(probe_visibility_name(ProbeVisibility::OffScreen), "off screen");
}

}  // namespace
}  // namespace probe_point_test
}  // namespace pv
