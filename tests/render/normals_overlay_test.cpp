// The normals overlay pass: drawn only when shown, green arrows for faces
// turned towards the camera, a yellow cross on a degenerate face, and the lit
// image untouched elsewhere.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>

#include "backends.hpp"
#include "render/offscreen_render.hpp"
#include "../support/cameras.hpp"

namespace pv {
namespace normals_overlay_test {
namespace {

constexpr int kW = 160, kH = 120;

Scene quad_with_degenerate_face(bool show) {
  Scene s;
  s.has_camera = true;
  s.camera = test::aimed_at_origin({2.5, 0.8, 2.5}, 50, 20);
  s.background = rgb(0.0);
  SceneObject o;
  o.name = "quad";
  const std::array<glm::dvec3, 4> quad{glm::dvec3{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  const std::array<glm::dvec3, 3> collinear{glm::dvec3{-0.8, 0.6, 0.3}, {-0.5, 0.6, 0.3}, {-0.2, 0.6, 0.3}};
  o.mesh.add_polygon(quad);
  o.mesh.add_polygon(collinear);  // no area: degenerate, never drawn lit
  o.material.ambient = rgb(0.1);
  o.material.diffuse = rgb(0.2, 0.2, 0.6);  // blue-ish: far from the overlay's green and yellow
  o.material.specular = rgb(0.0);
  s.objects.push_back(o);
  PhongLight l;
  l.position = {0, 0, 3};
  s.lights.push_back(l);
  s.render.show_normals = show;
  s.render.normals_length = 0.5;  // of the bounding radius
  return s;
}

int count_near(const std::vector<std::uint8_t>& px, std::array<int, 3> c) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < px.size(); i += 3)
    if (std::abs(px[i] - c[0]) <= 2 && std::abs(px[i + 1] - c[1]) <= 2 && std::abs(px[i + 2] - c[2]) <= 2)
      ++n;
  return n;
}

class NormalsOverlayRender : public ::testing::TestWithParam<OffscreenBackend> {};

TEST_P(NormalsOverlayRender, DrawnOnlyWhenShownWithFacingColours) {
  OffscreenSession session(GetParam(), kW, kH);
  const OffscreenImage off = session.render(quad_with_degenerate_face(false));
  const OffscreenImage on = session.render(quad_with_degenerate_face(true));
  const std::array<int, 3> green{51, 230, 77}, yellow{255, 230, 26};  // (0.2, 0.9, 0.3), (1, 0.9, 0.1)
  EXPECT_EQ(count_near(off.rgb8, green), 0);
  EXPECT_EQ(count_near(off.rgb8, yellow), 0);
  EXPECT_GE(count_near(on.rgb8, green), 10) << "the quad's normal arrow faces the camera: green";
  EXPECT_GE(count_near(on.rgb8, yellow), 4) << "the degenerate face gets a yellow cross";
  // The overlay only adds thin lines: under 2 % of the pixels may change.
  int changed = 0;
  for (std::size_t i = 0; i < on.rgb8.size(); i += 3)
    if (on.rgb8[i] != off.rgb8[i] || on.rgb8[i + 1] != off.rgb8[i + 1] || on.rgb8[i + 2] != off.rgb8[i + 2])
      ++changed;
  EXPECT_LT(changed, kW * kH / 50) << "the overlay should only add thin lines";
  bool skipped = false;
  for (const auto& k : off.stats.effects.skipped) skipped = skipped || k.effect == "normals-overlay";
  EXPECT_TRUE(skipped) << "the pass is skipped, and reported so, when not shown";
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(NormalsOverlayRender);

}  // namespace
}  // namespace normals_overlay_test
}  // namespace pv
