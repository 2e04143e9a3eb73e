// Camera rays and the pixel convention against hand-computed rays.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/camera.hpp"

namespace pv {
namespace camera_test {
namespace {

TEST(Camera, CentrePixelOfOddImageLooksAtTarget) {
  Camera c;  // eye (0,0,5) -> target 0, fov 45
  Ray r = pixel_ray(c, 3, 3, 1.5, 1.5);
  EXPECT_NEAR(r.direction.x, 0, 1e-15);
  EXPECT_NEAR(r.direction.y, 0, 1e-15);
  EXPECT_NEAR(r.direction.z, -1, 1e-15);
}

TEST(Camera, TopLeftCornerRay) {
  // fov 90: tan(45) = 1. W=4, H=2: aspect 2. Pixel corner (0,0) maps to
  // NDC (-1, +1): direction (-2, 1, -1)/sqrt6 in camera space = world here.
  Camera c;
  c.fov_y_deg = 90;
  Ray r = pixel_ray(c, 4, 2, 0.0, 0.0);
  const double s = std::sqrt(6.0);
  EXPECT_NEAR(r.direction.x, -2 / s, 1e-15);
  EXPECT_NEAR(r.direction.y, 1 / s, 1e-15);
  EXPECT_NEAR(r.direction.z, -1 / s, 1e-15);
}

TEST(Camera, PixelCentreOfFirstPixel) {
  // fov 90, 2x2 image: pixel (0,0) centre at (0.5,0.5) -> NDC (-0.5, 0.5).
  Camera c;
  c.fov_y_deg = 90;
  Ray r = pixel_ray(c, 2, 2, 0.5, 0.5);
  const double s = std::sqrt(1.5);
  EXPECT_NEAR(r.direction.x, -0.5 / s, 1e-15);
  EXPECT_NEAR(r.direction.y, 0.5 / s, 1e-15);
}

TEST(Camera, LookingAlongXWithUpZ) {
  // eye at origin looking +x, up +z: right = f x up = (1,0,0)x(0,0,1) = (0,-1,0).
  Camera c;
  c.eye = {0, 0, 0};
  c.target = {10, 0, 0};
  c.up = {0, 0, 1};
  c.fov_y_deg = 90;
  Ray r = pixel_ray(c, 2, 2, 2.0, 1.0);  // right edge, middle row -> NDC (1, 0)
  EXPECT_NEAR(r.direction.x, 1 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(r.direction.y, -1 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(r.direction.z, 0, 1e-15);
}

TEST(Camera, ProjectionAgreesWithRay) {
  // A point on a pixel's ray projects back to that pixel's centre.
  Camera c;
  c.eye = {1, 2, 3};
  c.target = {-1, 0.5, 0};
  c.fov_y_deg = 50;
  const int W = 64, H = 48;
  Ray r = pixel_ray(c, W, H, 10.5, 30.5);
  glm::dvec4 p(r.origin + 4.0 * r.direction, 1.0);
  glm::dvec4 clip = projection_matrix(c, double(W) / H) * view_matrix(c, glm::dvec3(0)) * p;
  double px = (clip.x / clip.w * 0.5 + 0.5) * W;
  double py = (1.0 - (clip.y / clip.w * 0.5 + 0.5)) * H;
  EXPECT_NEAR(px, 10.5, 1e-9);
  EXPECT_NEAR(py, 30.5, 1e-9);
}

TEST(Camera, FrameBoundsSeesTheBox) {
  Bounds b;
  b.add({-1, -1, -1});
  b.add({3, 1, 1});
  Camera c = frame_bounds(b);
  EXPECT_DOUBLE_EQ(c.target.x, 1.0);
  EXPECT_GT(c.eye.z, 1.0);
  EXPECT_LT(c.near_plane, c.eye.z - 1.0);
  EXPECT_GT(c.far_plane, c.eye.z + 1.0);
}

}  // namespace
}  // namespace camera_test
}  // namespace pv
