// Framing into part of the viewport (the columns beside a panel): the bounding
// sphere projects inside the columns and the full height and touches a border
// (a tight fit), its centre lands mid-area, and orbiting turns about it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene/orbit_camera.hpp"
#include "../support/cameras.hpp"

namespace pv {
namespace camera_frame_area_test {
namespace {

constexpr int kW = 1280, kH = 720;

// The sphere's outline as seen from the eye: the points where the lines from
// the eye touch it (the tangent cone), 720 of them.
std::vector<glm::dvec3> silhouette(const glm::dvec3& eye, const glm::dvec3& c, double r) {
  const glm::dvec3 axis = glm::normalize(c - eye);
  const double d = glm::length(c - eye);
  const glm::dvec3 u =
      glm::normalize(glm::cross(axis, std::abs(axis.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0)));
  const glm::dvec3 v = glm::cross(axis, u);
  // A tangent point lies r^2/d back from the centre towards the eye, at radius r*sqrt(1 - r^2/d^2).
  const glm::dvec3 base = c - axis * (r * r / d);
  const double rho = r * std::sqrt(1.0 - r * r / (d * d));
  std::vector<glm::dvec3> out;
  for (int i = 0; i < 720; ++i) {
    const double t = 2.0 * M_PI * i / 720.0;
    out.push_back(base + rho * (std::cos(t) * u + std::sin(t) * v));
  }
  return out;
}

TEST(FrameArea, SphereFitsTheColumnsBesideAPanel) {
  Bounds b;
  b.add({-3, 1, 2});
  b.add({5, 4, 7});
  OrbitCamera cam(test::oblique_camera());
  const FrameArea area{double(kW) / kH, 0.3, 1.0};
  cam.frame(b, area);
  const Camera& c = cam.camera();
  const glm::dvec2 centre = test::glm_pixel(c, kW, kH, b.centre());
  EXPECT_NEAR(centre.x, 0.65 * kW, 1e-6) << "the centre sits mid-area";
  EXPECT_NEAR(centre.y, 0.5 * kH, 1e-6);
  EXPECT_EQ(cam.pivot(), b.centre());
  double slack = 1e300;
  for (const glm::dvec3& p : silhouette(c.eye, b.centre(), b.radius())) {
    const glm::dvec2 q = test::glm_pixel(c, kW, kH, p);
    EXPECT_GE(q.x, 0.3 * kW - 1e-6);
    EXPECT_LE(q.x, kW + 1e-6);
    EXPECT_GE(q.y, -1e-6);
    EXPECT_LE(q.y, kH + 1e-6);
    slack = std::min({slack, q.x - 0.3 * kW, kW - q.x, q.y, kH - q.y});
  }
  EXPECT_LT(slack, 0.5) << "the sphere should touch a border of the area";
  // The view direction is the one it had.
  const glm::dvec3 d0 = glm::normalize(test::oblique_camera().target - test::oblique_camera().eye);
  EXPECT_NEAR(glm::length(glm::normalize(c.target - c.eye) - d0), 0.0, 1e-12);
}

TEST(FrameArea, ANarrowAreaIsLimitedByItsWidth) {
  Bounds b;
  b.add({-1, -1, -1});
  b.add({1, 1, 1});
  OrbitCamera cam(test::oblique_camera());
  cam.frame(b, FrameArea{double(kW) / kH, 0.8, 1.0});  // 256 pixels wide, 720 high
  const Camera& c = cam.camera();
  double x0 = 1e300, x1 = -1e300;
  for (const glm::dvec3& p : silhouette(c.eye, b.centre(), b.radius())) {
    const glm::dvec2 q = test::glm_pixel(c, kW, kH, p);
    x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
  }
  EXPECT_GE(x0, 0.8 * kW - 1e-6);
  EXPECT_LE(x1, kW + 1e-6);
  EXPECT_LT(std::min(x0 - 0.8 * kW, kW - x1), 0.5) << "a side touches";
}

TEST(FrameArea, OrbitAndPanKeepThePivotOnItsPixel) {
  Bounds b;
  b.add({-1, -1, -1});
  b.add({1, 2, 1});
  OrbitCamera cam(test::oblique_camera());
  cam.frame(b, FrameArea{double(kW) / kH, 0.3, 1.0});
  const glm::dvec2 p0 = test::glm_pixel(cam.camera(), kW, kH, cam.pivot());
  const double dist = cam.distance();
  cam.orbit(0.7, -0.3);
  const glm::dvec2 p1 = test::glm_pixel(cam.camera(), kW, kH, cam.pivot());
  EXPECT_NEAR(p1.x, p0.x, 1e-6);
  EXPECT_NEAR(p1.y, p0.y, 1e-6);
  EXPECT_NEAR(cam.distance(), dist, 1e-9 * dist);
  EXPECT_NEAR(glm::length(cam.pivot() - b.centre()), 0.0, 0.0) << "orbit turns about the pivot";
  cam.pan(30, -10, kH);  // the pivot moves with the view: same pixel, another point
  const glm::dvec2 p2 = test::glm_pixel(cam.camera(), kW, kH, cam.pivot());
  EXPECT_NEAR(p2.x, p0.x, 1e-6);
  EXPECT_NEAR(p2.y, p0.y, 1e-6);
}

TEST(FrameArea, SetMakesTheTargetThePivotAgain) {
  OrbitCamera cam(test::oblique_camera());
  EXPECT_EQ(cam.pivot(), test::oblique_camera().target);
  const glm::dvec3 t0 = cam.camera().target;
  cam.orbit(0.4, 0.2);
  EXPECT_EQ(cam.camera().target, t0) << "without framing, orbit keeps the target";
}

}  // namespace
}  // namespace camera_frame_area_test
}  // namespace pv
