// Gouraud (per-vertex) and per-face shading on OSMesa and EGL against an
// independent evaluation, not against the full shader: for a quad drawn as
// the fan (0,1,2), (0,2,3), each pixel's ray is intersected with the quad's
// plane here; per vertex, I is the barycentric blend of the contract at the
// hit triangle's corners (perspective-correct, as GLSL interpolates); per
// face, the contract once at the vertex average. Face interiors within 1 level.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>

#include "backends.hpp"
#include "lighting/phong.hpp"
#include "reference/image_compare.hpp"
#include "render/offscreen_render.hpp"
#include "../support/cameras.hpp"

namespace pv {
namespace shading_frequency_test {
namespace {

constexpr int kW = 128, kH = 96;
const std::array<glm::dvec3, 4> kQuad{glm::dvec3{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};

Scene quad_scene(ShadingFrequency shading) {
  Scene s;
  s.has_camera = true;
  s.camera = test::aimed_at_origin({0.2, -0.3, 2.2}, 70, 10);
  s.background = rgb(0);
  SceneObject o;
  o.mesh.add_polygon(kQuad);
  o.material.ambient = rgb(0.1);
  o.material.diffuse = rgb(0.7, 0.5, 0.3);
  o.material.specular = rgb(0.6);
  o.material.shininess = 12;
  s.objects.push_back(o);
  PhongLight l;
  l.position = {0.3, 0.2, 0.6};  // close to the quad: the three frequencies differ a lot
  s.lights.push_back(l);
  s.render.shading = shading;
  return s;
}

rgb contract_at(const Scene& s, const glm::dvec3& p) {
  return phong_shade(s.objects[0].material, s.lights, scene_lighting(s), p, {0, 0, 1}, s.camera.eye);
}

// The expected image and a per-pixel triangle id (-1 off the quad).
void expected_image(const Scene& s, std::vector<std::uint8_t>& rgb8, std::vector<std::int64_t>& id) {
  rgb8.assign(std::size_t(kW) * kH * 3, 0);
  id.assign(std::size_t(kW) * kH, -1);
  const std::array<std::array<int, 3>, 2> tris{{{0, 1, 2}, {0, 2, 3}}};
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const Ray r = pixel_ray(s.camera, kW, kH, x, y);
      const double t = -r.origin.z / r.direction.z;
      const glm::dvec3 p = r.origin + t * r.direction;
      if (std::abs(p.x) > 1 || std::abs(p.y) > 1) continue;
      const int tri = p.y <= p.x ? 0 : 1;  // below the diagonal from (-1,-1) to (1,1): triangle (0,1,2)
      const std::size_t i = std::size_t(y) * kW + x;
      id[i] = tri;
      rgb I(0.0);
      if (s.render.shading == ShadingFrequency::Face) {
        I = contract_at(s, (kQuad[0] + kQuad[1] + kQuad[2] + kQuad[3]) / 4.0);
      } else {
        const glm::dvec3 a = kQuad[tris[tri][0]], b = kQuad[tris[tri][1]], c = kQuad[tris[tri][2]];
        const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        const double wb = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / area;
        const double wc = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / area;
        I = (1 - wb - wc) * contract_at(s, a) + wb * contract_at(s, b) + wc * contract_at(s, c);
      }
      for (int ch = 0; ch < 3; ++ch) rgb8[i * 3 + ch] = to_rgb8(I[ch]);
    }
  }
}

class ShadingFrequencyRender : public ::testing::TestWithParam<OffscreenBackend> {
 protected:
  void expect_matches(ShadingFrequency f, const char* name) {
    const Scene s = quad_scene(f);
    OffscreenSession session(GetParam(), kW, kH);
    const OffscreenImage img = session.render(s);
    std::vector<std::uint8_t> expected;
    std::vector<std::int64_t> id;
    expected_image(s, expected, id);
    const std::vector<std::uint8_t> mask = interior_mask(id, kW, kH);
    const ImageErrorStats st = compare_rgb8(img.rgb8, expected, mask, kW, kH);
    EXPECT_GT(st.pixels, std::size_t(kW * kH / 5)) << "too few face-interior pixels";
    EXPECT_LE(st.max_error, 1) << name << " on " << img.backend << ": worst at (" << st.worst_x << ","
                               << st.worst_y << ")";
    std::printf(
        "[ stats    ] %s on %s against the independent evaluation: max %d, RMSE %.3f over %zu pixels\n", name,
        img.backend.c_str(), st.max_error, st.rmse, st.pixels);
  }
};

TEST_P(ShadingFrequencyRender, GouraudIsTheBlendOfTheCornerEvaluations) {
  expect_matches(ShadingFrequency::Vertex, "per_vertex");
}

TEST_P(ShadingFrequencyRender, PerFaceIsOneEvaluationAtTheCentroid) {
  expect_matches(ShadingFrequency::Face, "per_face");
}

// The check can fail: the per-fragment image is not the Gouraud blend here.
TEST_P(ShadingFrequencyRender, PerFragmentDiffersFromTheGouraudExpectation) {
  Scene s = quad_scene(ShadingFrequency::Fragment);
  OffscreenSession session(GetParam(), kW, kH);
  const OffscreenImage img = session.render(s);
  std::vector<std::uint8_t> expected;
  std::vector<std::int64_t> id;
  s.render.shading = ShadingFrequency::Vertex;
  expected_image(s, expected, id);
  const ImageErrorStats st = compare_rgb8(img.rgb8, expected, interior_mask(id, kW, kH), kW, kH);
  EXPECT_GT(st.max_error, 10);
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(ShadingFrequencyRender);

}  // namespace
}  // namespace shading_frequency_test
}  // namespace pv
