// Orbit camera invariants: orbit keeps target and distance, pan keeps the view
// direction and moves the target's image by the mouse's pixels, zoom keeps
// the zoom point on screen, frame puts the bounds in view.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "scene/orbit_camera.hpp"
#include "../support/cameras.hpp"

namespace pv {
namespace camera_orbit_test {
namespace {

// Pixel x, y of a world point in a w x h image (docs/contract.md, Camera and pixels).
glm::dvec2 project(const Camera& c, const glm::dvec3& p, int w, int h) {
  const glm::dvec4 clip =
      projection_matrix(c, double(w) / h) * view_matrix(c, glm::dvec3(0)) * glm::dvec4(p, 1.0);
  return {(clip.x / clip.w * 0.5 + 0.5) * w, (0.5 - clip.y / clip.w * 0.5) * h};
}

TEST(OrbitCamera, OrbitKeepsTargetAndDistance) {
  OrbitCamera cam(test::oblique_camera());
  const double d0 = cam.distance();
  for (int i = 0; i < 50; ++i) cam.orbit(0.3, 0.11);
  EXPECT_EQ(cam.camera().target, test::oblique_camera().target);
  EXPECT_NEAR(cam.distance(), d0, 1e-12 * d0);
}

TEST(OrbitCamera, PitchStopsShortOfThePole) {
  OrbitCamera cam(test::oblique_camera());
  cam.orbit(0.0, 10.0);  // far past straight above
  const glm::dvec3 dir = glm::normalize(cam.camera().eye - cam.camera().target);
  EXPECT_LT(glm::dot(dir, glm::dvec3(0, 1, 0)), 1.0 - 1e-6) << "the view would flip at the pole";
  EXPECT_GT(glm::dot(dir, glm::dvec3(0, 1, 0)), 0.99);
}

TEST(OrbitCamera, YawOfAFullTurnReturnsTheEye) {
  OrbitCamera cam(test::oblique_camera());
  for (int i = 0; i < 8; ++i) cam.orbit(M_PI / 4.0, 0.0);
  const glm::dvec3 e = cam.camera().eye, e0 = test::oblique_camera().eye;
  EXPECT_NEAR(glm::length(e - e0), 0.0, 1e-9);
}

TEST(OrbitCamera, PanMovesTheTargetImageByTheMousePixels) {
  const int w = 800, h = 600;
  OrbitCamera cam(test::oblique_camera());
  const glm::dvec3 old_target = cam.camera().target;
  const glm::dvec3 dir0 = cam.camera().target - cam.camera().eye;
  cam.pan(40.0, -25.0, h);
  const glm::dvec3 dir1 = cam.camera().target - cam.camera().eye;
  EXPECT_NEAR(glm::length(dir1 - dir0), 0.0, 1e-12) << "panning does not turn the view";
  // The old target (at the target's depth) follows the mouse: 40 right, 25 up.
  const glm::dvec2 p = project(cam.camera(), old_target, w, h);
  EXPECT_NEAR(p.x, w / 2.0 + 40.0, 1e-6);
  EXPECT_NEAR(p.y, h / 2.0 - 25.0, 1e-6);
}

TEST(OrbitCamera, ZoomTowardsAPointKeepsItOnScreen) {
  const int w = 640, h = 480;
  OrbitCamera cam(test::oblique_camera());
  const glm::dvec3 point(1.0, 0.4, -0.5);
  const glm::dvec2 before = project(cam.camera(), point, w, h);
  const double d0 = cam.distance();
  cam.zoom_towards(0.5, point);
  EXPECT_NEAR(cam.distance(), 0.5 * d0, 1e-12 * d0);
  const glm::dvec2 after = project(cam.camera(), point, w, h);
  EXPECT_NEAR(after.x, before.x, 1e-6);
  EXPECT_NEAR(after.y, before.y, 1e-6);
}

TEST(OrbitCamera, ZoomStopsOutsideTheNearPlane) {
  OrbitCamera cam(test::oblique_camera());
  cam.zoom_towards(1e-30, cam.camera().target);
  EXPECT_GE(cam.distance(), test::oblique_camera().near_plane * (1 - 1e-9));
}

TEST(OrbitCamera, FrameCentresTheBoundsAndShowsEveryCorner) {
  Bounds b;
  b.add({-3, 1, 2});
  b.add({5, 4, 7});
  OrbitCamera cam(test::oblique_camera());
  cam.frame(b);
  EXPECT_EQ(cam.camera().target, b.centre());
  const int w = 400, h = 400;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 corner(i & 1 ? b.hi.x : b.lo.x, i & 2 ? b.hi.y : b.lo.y, i & 4 ? b.hi.z : b.lo.z);
    const glm::dvec2 p = project(cam.camera(), corner, w, h);
    EXPECT_GE(p.x, 0.0);
    EXPECT_LE(p.x, w);
    EXPECT_GE(p.y, 0.0);
    EXPECT_LE(p.y, h);
  }
}

}  // namespace
}  // namespace camera_orbit_test
}  // namespace pv
