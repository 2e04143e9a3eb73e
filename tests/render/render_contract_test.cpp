// GPU renders on OSMesa and EGL against the CPU contract at every face-interior
// pixel centre: at most 1 level off, RMSE <= 0.5 level.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>

#include "backends.hpp"
#include "reference/image_compare.hpp"
#include "reference/reference_renderer.hpp"
#include "planar_reference.hpp"
#include "render/offscreen_render.hpp"
#include "../support/cameras.hpp"

namespace pv {
namespace render_contract_test {
namespace {

constexpr int kW = 160, kH = 120;

SceneObject quad(double z, bool facing_camera, PhongMaterial m) {
  SceneObject o;
  o.name = "quad";
  std::array<glm::dvec3, 4> p{glm::dvec3{-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, 1, z}};
  if (!facing_camera) std::swap(p[1], p[3]);  // clockwise seen from +z: normal -z
  o.mesh.add_polygon(p);
  o.material = m;
  return o;
}

PhongMaterial material(double ma, rgb md, double ms, double a) {
  PhongMaterial m;
  m.ambient = rgb(ma);
  m.diffuse = md;
  m.specular = rgb(ms);
  m.shininess = a;
  return m;
}

PhongLight light(glm::dvec3 pos, double la = 0.2, rgb ld = rgb(1), rgb ls = rgb(1)) {
  PhongLight l;
  l.position = pos;
  l.ambient = rgb(la);
  l.diffuse = ld;
  l.specular = ls;
  return l;
}

Scene base_scene() {
  Scene s;
  s.has_camera = true;
  s.camera = test::aimed_at_origin({0.3, 0.2, 3.0}, 60, 20);
  s.background = rgb(0.05, 0.1, 0.15);
  return s;
}

class RenderContract : public ::testing::TestWithParam<OffscreenBackend> {
 protected:
  // Renders on the backend under test and checks every interior pixel.
  void expect_matches_contract(const Scene& scene, const std::string& name) {
    OffscreenSession session(GetParam(), kW, kH);  // throws (fails the test) without a context
    const OffscreenImage img = session.render(scene);
    const std::string backend = img.backend;
    ASSERT_EQ(backend, GetParam() == OffscreenBackend::EGL ? "egl" : "osmesa");
    const test::PlanarReference ref = test::planar_reference(scene, kW, kH);
    const test::PixelComparison cmp = test::compare_interiors(ref, img.rgb8);
    EXPECT_GT(cmp.face_pixels, kW * kH / 5) << "too few face-interior pixels to mean anything";
    const bool ok = cmp.max_error <= 1 && cmp.rmse <= 0.5;
    std::string where;
    if (!ok) where = test::write_failure_images(name + "_" + backend, ref, img.rgb8);
    EXPECT_TRUE(ok) << name << " on " << backend << ": max error " << cmp.max_error << " levels at ("
                    << cmp.worst_x << "," << cmp.worst_y << "), RMSE " << cmp.rmse << " over " << cmp.compared
                    << " pixels; images: " << where;
    // The same image against the BVH reference renderer (the independent double-precision oracle).
    const ReferenceImage bvh_ref = render_reference(scene, kW, kH);
    const ImageErrorStats vs_ref = compare_to_reference(bvh_ref, img.rgb8);
    EXPECT_GT(vs_ref.pixels, 1000u);
    EXPECT_LE(vs_ref.max_error, 1) << name << " on " << backend << " against the reference renderer";
    EXPECT_LE(vs_ref.rmse, 0.5);
    std::printf(
        "[ stats    ] %s on %s against the reference renderer: max %d, RMSE %.3f over %zu face pixels\n",
        name.c_str(), backend.c_str(), vs_ref.max_error, vs_ref.rmse, vs_ref.pixels);
    std::printf(
        "[ stats    ] %s on %s: max error %d levels, RMSE %.3f over %d interior pixels (%d on faces)\n",
        name.c_str(), backend.c_str(), cmp.max_error, cmp.rmse, cmp.compared, cmp.face_pixels);
  }
};

TEST_P(RenderContract, QuadFacingTheCamera) {
  Scene s = base_scene();
  s.objects.push_back(quad(0, true, material(0.1, rgb(0.8, 0.5, 0.3), 0.6, 24)));
  s.lights.push_back(light({0.5, 0.8, 1.5}));
  expect_matches_contract(s, "quad_facing");
}

TEST_P(RenderContract, QuadSeenFromBehindOneSided) {
  // Its normal points away from the viewer: the light in front is behind the face.
  Scene s = base_scene();
  s.objects.push_back(quad(0, false, material(0.3, rgb(0.8), 0.6, 24)));
  s.lights.push_back(light({0.5, 0.8, 1.5}));
  expect_matches_contract(s, "quad_behind_one_sided");
}

TEST_P(RenderContract, QuadSeenFromBehindTwoSided) {
  Scene s = base_scene();
  s.render.two_sided = true;
  s.objects.push_back(quad(0, false, material(0.3, rgb(0.8), 0.6, 24)));
  s.lights.push_back(light({0.5, 0.8, 1.5}));
  expect_matches_contract(s, "quad_behind_two_sided");
}

TEST_P(RenderContract, ExponentZero) {
  Scene s = base_scene();
  s.objects.push_back(quad(0, true, material(0.05, rgb(0.3), 0.4, 0)));
  s.lights.push_back(light({-0.5, 0.3, 1.0}));
  expect_matches_contract(s, "exponent_zero");
}

TEST_P(RenderContract, LightBehindTheFace) {
  Scene s = base_scene();
  s.objects.push_back(quad(0, true, material(0.4, rgb(0.9), 0.9, 8)));
  s.lights.push_back(light({0.2, 0.1, -1.0}, 0.5));
  expect_matches_contract(s, "light_behind");
}

TEST_P(RenderContract, TwoColouredLights) {
  Scene s = base_scene();
  s.objects.push_back(quad(0, true, material(0.1, rgb(0.7), 0.5, 40)));
  s.lights.push_back(light({-1.0, 0.5, 1.2}, 0.1, rgb(1, 0.2, 0.1), rgb(1, 0.5, 0.5)));
  s.lights.push_back(light({1.0, -0.5, 0.8}, 0.1, rgb(0.1, 0.3, 1), rgb(0.5, 0.5, 1)));
  expect_matches_contract(s, "two_lights");
}

TEST_P(RenderContract, FoldedPairOfFaces) {
  Scene s = base_scene();
  SceneObject o;
  o.name = "fold";
  const std::array<glm::dvec3, 4> left{glm::dvec3{-1.2, -1, 0.6}, {0, -1, 0}, {0, 1, 0}, {-1.2, 1, 0.6}};
  const std::array<glm::dvec3, 4> right{glm::dvec3{0, -1, 0}, {1.2, -1, 0.6}, {1.2, 1, 0.6}, {0, 1, 0}};
  o.mesh.add_polygon(left);
  o.mesh.add_polygon(right);
  o.material = material(0.15, rgb(0.6, 0.7, 0.9), 0.7, 64);
  s.objects.push_back(o);
  s.lights.push_back(light({0.8, 0.6, 2.0}));
  expect_matches_contract(s, "folded_pair");
}

TEST_P(RenderContract, DefaultSceneFacesEachShowTheirOwnColour) {
  const Scene s = default_scene();
  OffscreenSession session(GetParam(), kW, kH);
  const OffscreenImage img = session.render(s);
  const test::PlanarReference ref = test::planar_reference(s, kW, kH);
  // The colour at each face's interior centre: the three faces differ from
  // each other and from the background by more than a few levels.
  std::array<std::array<int, 3>, 3> face_rgb{};
  std::array<int, 3> found{};
  for (int y = 0; y < kH; ++y)
    for (int x = kW / 2 - 2; x <= kW / 2 + 2; ++x) {
      const int id = ref.face_id[std::size_t(y) * kW + x];
      if (id < 0 || found[id]++) continue;
      for (int c = 0; c < 3; ++c) face_rgb[id][c] = img.rgb8[(std::size_t(y + 3) * kW + x) * 3 + c];
    }
  for (int f = 0; f < 3; ++f) ASSERT_GT(found[f], 0) << "face " << f << " not visible";
  auto dist = [](const std::array<int, 3>& a, const std::array<int, 3>& b) {
    return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
  };
  const std::array<int, 3> bg{26, 26, 26};
  for (int a = 0; a < 3; ++a) {
    EXPECT_GT(dist(face_rgb[a], bg), 30) << "face " << a << " looks like background";
    for (int b = a + 1; b < 3; ++b)
      EXPECT_GT(dist(face_rgb[a], face_rgb[b]), 6) << "faces " << a << " and " << b;
  }
  const test::PixelComparison cmp = test::compare_interiors(ref, img.rgb8);
  EXPECT_LE(cmp.max_error, 1);
  EXPECT_LE(cmp.rmse, 0.5);
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(RenderContract);

}  // namespace
}  // namespace render_contract_test
}  // namespace pv
