// The exact shadow method (stencil shadow volumes) on OSMesa and EGL against the
// reference's shadow rays (double): 0 face-interior pixels more than 1 level off
// outside 2 pixels of a shadow boundary, on a plate over a floor, a box resting on
// it (contact shadows), grazing and close lights, a thin occluder seen edge-on and
// the eye inside a shadow.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>

#include <glm/geometric.hpp>

#include "backends.hpp"
#include "full_shader.hpp"
#include "geometry/uv_sphere.hpp"
#include "reference/image_compare.hpp"
#include "reference/reference_renderer.hpp"
#include "reference/shadow_rays.hpp"
#include "render/offscreen_render.hpp"
#include "shadow_scenes.hpp"

namespace pv {
namespace shadows_render_test {
namespace {

using test::away_from_shadow_edges;
using test::plate_and_box;
using test::point_light;

constexpr int kW = 161, kH = 121;

class ExactShadows : public ::testing::TestWithParam<OffscreenBackend> {
 protected:
  // min_shadowed: compared pixels in some light's shadow (so a test without shadows fails).
  void expect_exact(Scene s, const std::string& name, std::size_t min_shadowed) {
    s.render.shadow_method = ShadowMethod::Exact;
    OffscreenSession session(GetParam(), kW, kH);
    const OffscreenImage img = session.render(s);
    const ReferenceImage ref = render_reference(s, kW, kH);
    std::size_t shadowed = 0;
    const auto mask = away_from_shadow_edges(s, ref, kW, kH, shadowed);
    const ImageErrorStats e = compare_rgb8(img.rgb8, ref.rgb8, mask, kW, kH);
    EXPECT_GT(e.pixels, std::size_t(kW * kH / 5)) << name;
    EXPECT_GE(shadowed, min_shadowed) << name << ": too few shadowed pixels to test";
    EXPECT_EQ(e.above_1, 0u) << name << " on " << img.backend << ": max " << e.max_error << " levels at ("
                             << e.worst_x << "," << e.worst_y << ")";
    const OffscreenImage f = test::render_full_shader(session, s);
    const ImageErrorStats ef = compare_rgb8(img.rgb8, f.rgb8, mask, kW, kH);
    EXPECT_LE(ef.max_error, 1) << name << ": specialised against full shader";
    std::printf("[ stats    ] %s on %s: %zu pixels (%zu shadowed), max %d levels, %zu above 1, RMSE %.3f\n",
                name.c_str(), img.backend.c_str(), e.pixels, shadowed, e.max_error, e.above_1, e.rmse);
  }
};

TEST_P(ExactShadows, PlateAndBoxOverAFloor) {
  Scene s = plate_and_box();
  expect_exact(s, "plate and box", 200);
  s.render.shadows = false;  // the same scene without shadows differs where they fall
  OffscreenSession session(GetParam(), kW, kH);
  const OffscreenImage lit = session.render(s);
  s.render.shadows = true;
  const OffscreenImage shadowed = session.render(s);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < lit.rgb8.size(); ++i) differ += lit.rgb8[i] != shadowed.rgb8[i];
  EXPECT_GT(differ, 1000u);
}

TEST_P(ExactShadows, GrazingDirectionalLight) {
  expect_exact(test::grazing_directional(), "grazing directional", 500);
}

TEST_P(ExactShadows, LightAt89DegreesShowsNoAcne) {
  expect_exact(test::light_at_89_degrees(), "89 degrees", 0);
}

TEST_P(ExactShadows, LightVeryCloseToAFace) {
  expect_exact(test::light_close_to_a_face(), "close light", 2000);
}

TEST_P(ExactShadows, ThinOccluderEdgeOnCastsNothingAndObliquelyABand) {
  expect_exact(test::thin_wall({0, 0.3, 3}), "edge-on occluder", 0);  // the light in the wall's plane
  expect_exact(test::thin_wall({1, 0.3, 3}), "thin occluder", 150);   // off it: a band x in [-0.67, -0.07]
}

TEST_P(ExactShadows, EyeInsideAShadow) {
  Scene s = plate_and_box();
  s.camera.eye = {-0.6, -0.5, 0.4};  // under the plate, in its shadow
  s.camera.target = {0.5, 2, 0};
  expect_exact(s, "eye in shadow", 500);
}

// Coplanar receiver and occluder: the floor cut into two abutting quads (one object
// each) under a light 89 degrees from their normal; a segment leaving one never meets
// the other, so no pixel of either may be shadowed except by the plate.
TEST_P(ExactShadows, CoplanarNeighboursNeverShadowEachOther) {
  expect_exact(test::coplanar_neighbours(), "coplanar neighbours", 0);
}

// Coplanar overlapping faces under a shadowed light: only the contract's winner (the
// first object, the floor) may add the light, in the light's pass as in the base pass.
TEST_P(ExactShadows, CoincidentFacesGetEachLightOnce) {
  expect_exact(test::coincident_patch(), "coincident patch", 200);
}

// An indexed, closed triangle mesh: its volumes get sides only over silhouette edges.
TEST_P(ExactShadows, ClosedTriangleMeshCastsThroughItsSilhouette) {
  Scene s = plate_and_box();
  s.objects.resize(1);
  SceneObject ball;
  ball.name = "ball";
  ball.mesh = uv_sphere_of_about(2000);
  for (auto& p : ball.mesh.positions) p = p * 0.7 + glm::dvec3(0.2, 0.3, 1.1);
  ball.material = s.objects[0].material;
  s.objects.push_back(ball);
  expect_exact(s, "sphere", 300);
  s.lights[0].position = {-1.5, 0.5, 1.2};  // low: a long shadow, and the ball's own terminator
  expect_exact(s, "sphere, low light", 800);
}

// The shadow view: lit (pale yellow), shadowed (blue), facing away (grey) for one
// light, against the reference's shadow rays on face interiors away from shadow edges.
TEST_P(ExactShadows, ShadowViewClassifiesEveryPixelAsTheShadowRaysDo) {
  Scene s = plate_and_box();
  s.render.shadow_method = ShadowMethod::Exact;
  s.lights.push_back(point_light({2.5, -1, 2}));
  OffscreenSession session(GetParam(), kW, kH);
  const ReferenceImage ref = render_reference(s, kW, kH);
  std::size_t shadowed = 0;
  const auto mask = away_from_shadow_edges(s, ref, kW, kH, shadowed);
  for (int light = 0; light < 2; ++light) {
    FrameOptions opt;
    opt.view = ViewMode::Shadow;
    opt.view_light = light;
    const OffscreenImage img = session.render(s, opt);
    const test::ShadowViewCount n = test::check_shadow_view(s, light, img.rgb8, mask, kW, kH);
    EXPECT_EQ(n.wrong, 0u) << "light " << light << " on " << img.backend;
    EXPECT_GT(n.lit, 1000u) << "light " << light;
    EXPECT_GT(n.shadowed, 100u) << "light " << light;
    std::printf(
        "[ stats    ] shadow view, light %d on %s: %zu lit, %zu shadowed, %zu facing away, %zu wrong\n",
        light, img.backend.c_str(), n.lit, n.shadowed, n.away, n.wrong);
  }
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(ExactShadows);

}  // namespace
}  // namespace shadows_render_test
}  // namespace pv
