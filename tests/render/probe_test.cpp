// The probe's explanation of a pixel against an independent ray-plane
// evaluation of the contract, and against the pixel the GPU rendered.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "backends.hpp"
#include "reference/probe.hpp"
#include "render/offscreen_render.hpp"

namespace pv {
namespace probe_test {
namespace {

constexpr int kW = 128, kH = 96;

// The chain's middle face CDEF lies in z = 0 with normal +z.
TEST(Probe, MiddleFaceOfTheDefaultSceneMatchesHandEvaluation) {
  const Scene s = default_scene();
  const SceneRaycaster rc(s);
  const Camera cam = effective_camera(s);
  int checked = 0;
  for (int x : {40, 64, 80}) {
    for (int y : {40, 48, 56}) {
      const PixelProbe p = probe_pixel(s, rc, kW, kH, x, y);
      const Ray r = pixel_ray(cam, kW, kH, x + 0.5, y + 0.5);
      const double t = -r.origin.z / r.direction.z;  // ray meets z = 0
      const glm::dvec3 O = r.origin + t * r.direction;
      if (std::abs(O.x) > 0.95 || std::abs(O.y) > 0.45) continue;  // keep to CDEF's interior
      ASSERT_TRUE(p.hit.has_value());
      EXPECT_EQ(p.hit->face, 1u);
      EXPECT_NEAR(glm::length(p.hit->point - O), 0.0, 1e-9);
      EXPECT_NEAR(p.detail.normal.z, 1.0, 1e-12);
      // Hand evaluation of the formula at O with N = +z and the scene's one light.
      const PhongLight& l = s.lights[0];
      const PhongMaterial& m = s.objects[0].material;
      const glm::dvec3 L = glm::normalize(l.position - O), V = glm::normalize(cam.eye - O);
      const double cos_nl = L.z;
      const glm::dvec3 R{-L.x, -L.y, L.z};  // 2 cos_nl N - L with N = +z
      const double cos_vr = std::max(glm::dot(R, V), 0.0);
      const rgb expected = m.ambient * l.ambient + m.diffuse * l.diffuse * cos_nl +
                           m.specular * l.specular * std::pow(cos_vr, m.shininess);
      EXPECT_NEAR(p.detail.lights[0].cos_nl, cos_nl, 1e-12);
      EXPECT_NEAR(p.detail.lights[0].cos_vr, cos_vr, 1e-12);
      EXPECT_NEAR(p.detail.lights[0].reflected.x, R.x, 1e-12);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.total[c], expected[c], 1e-12);
      ++checked;
    }
  }
  EXPECT_GE(checked, 4);
}

TEST(Probe, BackgroundPixelHasNoHitAndTheBackgroundColour) {
  const Scene s = default_scene();
  const SceneRaycaster rc(s);
  const PixelProbe p = probe_pixel(s, rc, kW, kH, 2, 2);
  EXPECT_FALSE(p.hit.has_value());
  for (int c = 0; c < 3; ++c) EXPECT_EQ(p.expected_rgb8[c], to_rgb8(s.background[c]));
  const auto j = probe_json(s, p);
  EXPECT_EQ(j["hit"], false);
  EXPECT_TRUE(j["lights"].empty());
}

class ProbeRendered : public ::testing::TestWithParam<OffscreenBackend> {};

TEST_P(ProbeRendered, RenderedPixelAgreesWithExpected) {
  const Scene s = default_scene();
  const SceneRaycaster rc(s);
  OffscreenSession session(GetParam(), kW, kH);
  const OffscreenImage img = session.render(s);
  const std::pair<int, int> pixels[] = {{64, 48}, {50, 70}, {70, 25}, {3, 90}};
  for (const auto& [x, y] : pixels) {
    const PixelProbe p = probe_pixel(s, rc, kW, kH, x, y);
    for (int c = 0; c < 3; ++c) {
      const int got = img.rgb8[(std::size_t(y) * kW + x) * 3 + c];
      EXPECT_LE(std::abs(got - int(p.expected_rgb8[c])), 1) << "pixel " << x << "," << y << " channel " << c;
    }
  }
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(ProbeRendered);

}  // namespace
}  // namespace probe_test
}  // namespace pv
