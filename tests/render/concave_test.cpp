// A concave polygon renders with its notch empty: triangulation is not a fan.
#include <gtest/gtest.h>

#include <array>

#include "backends.hpp"
#include "render/offscreen_render.hpp"
#include "../support/cameras.hpp"

namespace pv {
namespace concave_test {
namespace {

constexpr int kW = 120, kH = 120;

// A U shape in z = 0, listed from the reflex corner (0.4, -0.2): a fan from
// there would cover the notch x in (-0.4, 0.4), y in (-0.2, 1).
Scene u_shape_scene() {
  Scene s;
  s.has_camera = true;
  s.camera = test::aimed_at_origin({0, 0, 3}, 60, 10);
  s.background = rgb(0.0, 0.0, 0.5);
  SceneObject o;
  o.name = "u";
  const std::array<glm::dvec3, 8> u{glm::dvec3{0.4, -0.2, 0},
                                    {-0.4, -0.2, 0},
                                    {-0.4, 1, 0},
                                    {-1, 1, 0},
                                    {-1, -1, 0},
                                    {1, -1, 0},
                                    {1, 1, 0},
                                    {0.4, 1, 0}};
  o.mesh.add_polygon(u);
  o.material.ambient = rgb(0.3);
  o.material.diffuse = rgb(0.7);
  o.material.specular = rgb(0.0);
  s.objects.push_back(o);
  PhongLight l;
  l.position = {0, 0, 2};
  s.lights.push_back(l);
  return s;
}

class ConcaveRender : public ::testing::TestWithParam<OffscreenBackend> {};

TEST_P(ConcaveRender, NotchStaysEmptyAndArmsAreFilled) {
  const Scene s = u_shape_scene();
  OffscreenSession session(GetParam(), kW, kH);
  const OffscreenImage img = session.render(s);
  const Camera cam = effective_camera(s);
  int notch = 0, arms = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const Ray r = pixel_ray(cam, kW, kH, x + 0.5, y + 0.5);
      const double t = -r.origin.z / r.direction.z;  // the plane z = 0
      const double X = r.origin.x + t * r.direction.x, Y = r.origin.y + t * r.direction.y;
      const std::uint8_t* px = &img.rgb8[(std::size_t(y) * kW + x) * 3];
      const bool is_background = px[0] == 0 && px[1] == 0 && px[2] == 128;
      const double m = 0.05;  // keep clear of edges
      const bool in_notch = X > -0.4 + m && X < 0.4 - m && Y > -0.2 + m && Y < 1 - m;
      const bool in_arm =
          Y > -1 + m && Y < 1 - m && ((X > -1 + m && X < -0.4 - m) || (X > 0.4 + m && X < 1 - m));
      const bool in_base = X > -1 + m && X < 1 - m && Y > -1 + m && Y < -0.2 - m;
      if (in_notch) {
        ++notch;
        EXPECT_TRUE(is_background) << "notch pixel " << x << "," << y << " is drawn";
      } else if (in_arm || in_base) {
        ++arms;
        EXPECT_FALSE(is_background) << "polygon pixel " << x << "," << y << " is empty";
      }
    }
  }
  EXPECT_GT(notch, 500);
  EXPECT_GT(arms, 1500);
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(ConcaveRender);

}  // namespace
}  // namespace concave_test
}  // namespace pv
