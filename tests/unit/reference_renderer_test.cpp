// The reference renderer against pixels of small scenes worked out by hand.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "reference/reference_renderer.hpp"
#include "../support/cameras.hpp"

namespace pv {
namespace reference_renderer_test {
namespace {

// A square [-h, h]^2 in the plane z = z0, counter-clockwise seen from +z (N = +z).
std::array<glm::dvec3, 4> square(double h, double z0) {
  return {glm::dvec3{-h, -h, z0}, {h, -h, z0}, {h, h, z0}, {-h, h, z0}};
}

// Eye on +z looking at the origin, 90 degree field of view: with a 4 x 4
// image, tan(45) = 1 and pixel centre (x + 0.5, y + 0.5) looks along
// (sx, sy, -1) with sx = (x + 0.5) / 2 - 1, sy = 1 - (y + 0.5) / 2, which
// meets z = 0 at 5 * (sx, sy) = (+-1.25 or +-3.75, ...).
Scene one_quad_scene() {
  Scene s;
  s.has_camera = true;
  s.camera = test::aimed_at_origin({0, 0, 5}, 90, 100);
  s.background = rgb(0.2, 0.4, 0.6);
  PhongLight l;
  l.position = {1.25, 1.25, 4};
  l.ambient = rgb(0.5);
  l.diffuse = rgb(1.0);
  l.specular = rgb(1.0);
  s.lights.push_back(l);
  SceneObject o;
  o.name = "quad";
  const auto q = square(2, 0);
  o.mesh.add_polygon(q);
  o.material.ambient = rgb(0.1);
  o.material.diffuse = rgb(0.4, 0.2, 0.1);
  o.material.specular = rgb(0.3);
  o.material.shininess = 2;
  s.objects.push_back(std::move(o));
  return s;
}

std::size_t at(int x, int y) { return static_cast<std::size_t>(y) * 4 + x; }

TEST(ReferenceRenderer, PixelUnderTheLight) {
  // Pixel (2, 1) hits O = (1.25, 1.25, 0), straight below the light:
  // L = N = R = +z, cos_nl = 1. V = (-1.25, -1.25, 5) / sqrt(28.125), so
  // cos_vr = 5 / sqrt(28.125) and cos^2 = 25 / 28.125 = 8/9.
  // I = 0.1*0.5 + (0.4, 0.2, 0.1) + 0.3 * 8/9 = (0.71667, 0.51667, 0.41667)
  // -> round(255 I) = (182.75 -> 183, 131.75 -> 132, 106.25 -> 106).
  const ReferenceImage img = render_reference(one_quad_scene(), 4, 4);
  const glm::vec3 I = img.linear[at(2, 1)];
  const double spec = 0.3 * 8.0 / 9.0;
  EXPECT_NEAR(I.r, 0.05 + 0.4 + spec, 1e-6);
  EXPECT_NEAR(I.g, 0.05 + 0.2 + spec, 1e-6);
  EXPECT_NEAR(I.b, 0.05 + 0.1 + spec, 1e-6);
  EXPECT_EQ(img.rgb8[3 * at(2, 1) + 0], 183);
  EXPECT_EQ(img.rgb8[3 * at(2, 1) + 1], 132);
  EXPECT_EQ(img.rgb8[3 * at(2, 1) + 2], 106);
  EXPECT_EQ(img.face_id[at(2, 1)], 0);
}

TEST(ReferenceRenderer, PixelBesideTheLight) {
  // Pixel (1, 1) hits O = (-1.25, 1.25, 0). P - O = (2.5, 0, 4), length
  // sqrt(22.25): cos_nl = 4 / sqrt(22.25). R = (-2.5, 0, 4) / sqrt(22.25);
  // V = (1.25, -1.25, 5) / sqrt(28.125); R.V = (-3.125 + 20) / (sqrt(22.25) sqrt(28.125)).
  const ReferenceImage img = render_reference(one_quad_scene(), 4, 4);
  const double cos_nl = 4.0 / std::sqrt(22.25);
  const double cos_vr = 16.875 / (std::sqrt(22.25) * std::sqrt(28.125));
  const double spec = 0.3 * cos_vr * cos_vr;
  const glm::vec3 I = img.linear[at(1, 1)];
  EXPECT_NEAR(I.r, 0.05 + 0.4 * cos_nl + spec, 1e-6);
  EXPECT_NEAR(I.g, 0.05 + 0.2 * cos_nl + spec, 1e-6);
  EXPECT_NEAR(I.b, 0.05 + 0.1 * cos_nl + spec, 1e-6);
  EXPECT_EQ(img.rgb8[3 * at(1, 1) + 0], std::lround(255 * (0.05 + 0.4 * cos_nl + spec)));
}

TEST(ReferenceRenderer, OuterPixelsAreBackground) {
  // The outer ring of pixels meets z = 0 at |x| or |y| = 3.75 > 2: background
  // (0.2, 0.4, 0.6) -> (51, 102, 153), face id -1.
  const ReferenceImage img = render_reference(one_quad_scene(), 4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const bool inner = (x == 1 || x == 2) && (y == 1 || y == 2);
      EXPECT_EQ(img.face_id[at(x, y)], inner ? 0 : -1) << x << "," << y;
      if (inner) continue;
      EXPECT_EQ(img.rgb8[3 * at(x, y) + 0], 51);
      EXPECT_EQ(img.rgb8[3 * at(x, y) + 1], 102);
      EXPECT_EQ(img.rgb8[3 * at(x, y) + 2], 153);
      EXPECT_NEAR(img.linear[at(x, y)].b, 0.6, 1e-7);
    }
}

TEST(ReferenceRenderer, BackFaceIsOneSidedUnlessTwoSided) {
  // Seen from -z, N = +z points away: cos_nl < 0 for a light on the eye's
  // side, so one-sided gives ambient only (0.05); two-sided flips N to -z.
  Scene s = one_quad_scene();
  s.camera.eye = {0, 0, -5};
  s.lights[0].position = {0, 0, -5};
  const ReferenceImage one = render_reference(s, 4, 4);
  EXPECT_NEAR(one.linear[at(1, 1)].r, 0.05, 1e-7);
  s.render.two_sided = true;
  const ReferenceImage two = render_reference(s, 4, 4);
  EXPECT_GT(two.linear[at(1, 1)].r, 0.3);
}

TEST(ReferenceRenderer, GlobalFaceIdsCountEarlierObjects) {
  // Object 0 has two faces far off to the side; object 1's face 0 is id 2.
  Scene s = one_quad_scene();
  SceneObject side;
  const std::array<glm::dvec3, 3> t1{glm::dvec3{50, 0, 0}, {51, 0, 0}, {50, 1, 0}};
  const std::array<glm::dvec3, 3> t2{glm::dvec3{60, 0, 0}, {61, 0, 0}, {60, 1, 0}};
  side.mesh.add_polygon(t1);
  side.mesh.add_polygon(t2);
  s.objects.insert(s.objects.begin(), std::move(side));
  const ReferenceImage img = render_reference(s, 4, 4);
  EXPECT_EQ(img.face_id[at(1, 2)], 2);
  EXPECT_EQ(img.face_id[at(0, 0)], -1);
}

TEST(ReferenceRenderer, NearPlaneClipsTheCloserQuad) {
  // A second, smaller quad at z = 2 (view depth 3) in front of the first
  // (depth 5). With near = 4 GL clips it away and the far quad shows; with
  // near = 0.1 the near quad wins. Its object index is 1, face id 1.
  Scene s = one_quad_scene();
  SceneObject front;
  const auto q = square(1.5, 2);
  front.mesh.add_polygon(q);
  s.objects.push_back(std::move(front));
  EXPECT_EQ(render_reference(s, 4, 4).face_id[at(1, 1)], 1);
  s.camera.near_plane = 4;
  EXPECT_EQ(render_reference(s, 4, 4).face_id[at(1, 1)], 0);
  ReferenceOptions no_clip;
  no_clip.honour_near_far = false;
  EXPECT_EQ(render_reference(s, 4, 4, no_clip).face_id[at(1, 1)], 1);
}

TEST(ReferenceRenderer, FarPlaneIsViewDepthNotDistance) {
  // The quad lies at view depth 5 everywhere. Pixel (1, 1) is at distance
  // sqrt(1.25^2 * 2 + 25) = 5.30 from the eye: far = 5.05 keeps it (depth
  // 5 <= 5.05), far = 4.95 clips the whole quad.
  Scene s = one_quad_scene();
  s.camera.far_plane = 5.05;
  EXPECT_EQ(render_reference(s, 4, 4).face_id[at(1, 1)], 0);
  s.camera.far_plane = 4.95;
  const ReferenceImage img = render_reference(s, 4, 4);
  EXPECT_EQ(img.face_id[at(1, 1)], -1);
  EXPECT_EQ(img.rgb8[3 * at(1, 1) + 0], 51);
}

}  // namespace
}  // namespace reference_renderer_test
}  // namespace pv
