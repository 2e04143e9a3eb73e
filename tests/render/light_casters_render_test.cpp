// Attenuation, spot and directional lights, emission, scene ambient and Blinn
// on OSMesa and EGL against the reference renderer (double): 0 face-interior
// pixels more than 1 level off; the specialised shader equals the full one.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include <glm/trigonometric.hpp>

#include "backends.hpp"
#include "full_shader.hpp"
#include "gl/program_cache.hpp"
#include "planar_reference.hpp"
#include "reference/image_compare.hpp"
#include "reference/reference_renderer.hpp"
#include "render/offscreen_render.hpp"
#include "../support/cameras.hpp"

namespace pv {
namespace light_casters_render_test {
namespace {

constexpr int kW = 161, kH = 121;  // odd: the centre pixel's ray is the view axis

// A 2.4 x 2.4 quad in z = 0 facing +z (or -z), and a second one folded up behind it.
Scene base_scene(bool facing = true) {
  Scene s;
  s.has_camera = true;
  s.camera = test::aimed_at_origin({0, 0, 3}, 60, 20);
  s.background = rgb(0.05, 0.1, 0.15);
  SceneObject o;
  o.name = "floor";
  std::array<glm::dvec3, 4> p{glm::dvec3{-1.2, -1.2, 0}, {1.2, -1.2, 0}, {1.2, 1.2, 0}, {-1.2, 1.2, 0}};
  if (!facing) std::swap(p[1], p[3]);
  o.mesh.add_polygon(p);
  o.material.ambient = rgb(0.2, 0.15, 0.1);
  o.material.diffuse = rgb(0.8, 0.6, 0.4);
  o.material.specular = rgb(0.6);
  o.material.shininess = 16;
  s.objects.push_back(o);
  return s;
}

PhongLight light(LightType type, glm::dvec3 position, glm::dvec3 direction = {0, 0, -1}) {
  PhongLight l;
  l.type = type;
  l.position = position;
  l.direction = direction;
  l.ambient = rgb(0.2);
  l.diffuse = rgb(1, 0.95, 0.9);
  l.specular = rgb(1);
  return l;
}

// Pixels whose sample point lies within 1e-4 (in s) of a spot cone's edge: there the
// contract jumps from s^e to 0, and a float evaluation may land on either side.
std::vector<std::uint8_t> off_cone_edge(const Scene& s, std::vector<std::uint8_t> mask, std::size_t& edge) {
  const SceneRaycaster caster(s);
  edge = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const auto hit = caster.intersect(pixel_ray(s.camera, kW, kH, x + 0.5, y + 0.5));
      if (!hit) continue;
      for (const PhongLight& l : s.lights) {
        if (l.type != LightType::Spot) continue;
        const double sc = glm::dot(glm::normalize(hit->point - l.position), glm::normalize(l.direction));
        if (std::abs(sc - std::cos(glm::radians(l.cutoff_deg))) < 1e-4 && mask[y * kW + x]) {
          mask[y * kW + x] = 0;
          ++edge;
        }
      }
    }
  return mask;
}

class LightCasters : public ::testing::TestWithParam<OffscreenBackend> {
 protected:
  // The GPU against the reference, and the specialised variant against the full shader.
  OffscreenImage expect_matches_reference(const Scene& s, const std::string& name) {
    OffscreenSession session(GetParam(), kW, kH);
    const OffscreenImage img = session.render(s);
    const ReferenceImage ref = render_reference(s, kW, kH);
    std::size_t edge = 0;
    const auto mask = off_cone_edge(s, interior_mask(ref.face_id, kW, kH), edge);
    const ImageErrorStats e = compare_rgb8(img.rgb8, ref.rgb8, mask, kW, kH);
    EXPECT_GT(e.pixels, std::size_t(kW * kH / 4)) << name;
    EXPECT_LT(edge, e.pixels / 50) << name << ": the cone's edge takes too much of the face";
    EXPECT_EQ(e.above_1, 0u) << name << " on " << img.backend << ": max " << e.max_error << " levels at ("
                             << e.worst_x << "," << e.worst_y << ")";
    const OffscreenImage f = test::render_full_shader(session, s);
    const ImageErrorStats ef = compare_rgb8(img.rgb8, f.rgb8, mask, kW, kH);
    EXPECT_LE(ef.max_error, 1) << name << ": specialised against full shader at (" << ef.worst_x << ","
                               << ef.worst_y << ")";
    std::printf(
        "[ stats    ] %s on %s: vs reference max %d RMSE %.3f over %zu pixels (%zu on a cone edge); "
        "vs full shader max %d; variant %s\n",
        name.c_str(), img.backend.c_str(), e.max_error, e.rmse, e.pixels, edge, ef.max_error,
        img.stats.variant.c_str());
    return img;
  }
  static bool has(const OffscreenImage& img, const std::string& define) {
    return img.stats.variant.find(define) != std::string::npos;
  }
  static std::array<int, 3> at(const OffscreenImage& img, int x, int y) {
    const std::size_t i = (std::size_t(y) * kW + x) * 3;
    return {img.rgb8[i], img.rgb8[i + 1], img.rgb8[i + 2]};
  }
};

TEST_P(LightCasters, Attenuation) {
  Scene s = base_scene();
  s.lights.push_back(light(LightType::Point, {0.4, 0.3, 0.9}));
  s.lights[0].attenuation = {0.3, 0.5, 0.8};
  const OffscreenImage img = expect_matches_reference(s, "attenuation");
  EXPECT_TRUE(has(img, "PV_ATTENUATION=1"));
  EXPECT_TRUE(has(img, "PV_SPOT=0") && has(img, "PV_DIRECTIONAL=0"));
}

TEST_P(LightCasters, ZeroConstantTermWithTheLightOnTheFace) {
  // The light lies in the face's plane: cos_nl = 0, only att * m_a * l_a, with att = 1/(2 d^2).
  Scene s = base_scene();
  s.lights.push_back(light(LightType::Point, {0.25, 0.15, 0}));
  s.lights[0].attenuation = {0, 0, 2};
  expect_matches_reference(s, "kc0_light_on_face");
}

TEST_P(LightCasters, SpotConeEdgeCrossesTheFace) {
  Scene s = base_scene();
  s.lights.push_back(light(LightType::Spot, {0.2, 0.1, 1.5}, {-0.2, 0.1, -1}));
  s.lights[0].cutoff_deg = 25;
  s.lights[0].spot_exponent = 6;
  const OffscreenImage img = expect_matches_reference(s, "spot_edge");
  EXPECT_TRUE(has(img, "PV_SPOT=1"));
  // Inside the cone (the axis meets z = 0 at (-0.1, 0.25)) lit; at (-1, -1, 0), 44 deg off
  // the axis, dark: no ambient either.
  const auto centre = at(img, kW / 2 - 4, kH / 2 - 10), corner = at(img, 45, 96);
  EXPECT_GT(centre[0], 150);
  EXPECT_EQ(corner[0], 0);
}

TEST_P(LightCasters, SpotAndPointTogether) {
  Scene s = base_scene();
  s.lights.push_back(light(LightType::Spot, {-0.5, -0.4, 1.2}, {0.3, 0.2, -1}));
  s.lights[0].cutoff_deg = 35;
  s.lights[0].attenuation = {1, 0.2, 0.1};
  s.lights.push_back(light(LightType::Point, {0.8, 0.7, 1.0}));
  expect_matches_reference(s, "spot_and_point");
}

TEST_P(LightCasters, Directional) {
  Scene s = base_scene();
  s.lights.push_back(light(LightType::Directional, {}, {-0.3, -0.5, -1}));
  s.objects[0].material.shininess = 4;
  const OffscreenImage img = expect_matches_reference(s, "directional");
  EXPECT_TRUE(has(img, "PV_DIRECTIONAL=1") && has(img, "PV_ATTENUATION=0"));
}

TEST_P(LightCasters, DirectionalParallelToTheFace) {
  // cos_nl = 0 everywhere: m_a * l_a only, round(255 * 0.2 * (0.2, 0.15, 0.1)) = (10, 8, 5).
  Scene s = base_scene();
  s.lights.push_back(light(LightType::Directional, {}, {1, 0.5, 0}));
  s.objects[0].material.shininess = 0;  // the gate, not the power, removes the highlight
  const OffscreenImage img = expect_matches_reference(s, "directional_parallel");
  EXPECT_EQ(at(img, kW / 2, kH / 2), (std::array<int, 3>{10, 8, 5}));
}

TEST_P(LightCasters, EmissionAndSceneAmbient) {
  // Emission and g_a without any light: (0.1, 0.3, 0.05) + (0.2, 0.15, 0.1) * 0.5.
  Scene s = base_scene();
  s.objects[0].material.emission = rgb(0.1, 0.3, 0.05);
  s.ambient = rgb(0.5);
  const OffscreenImage dark = expect_matches_reference(s, "emission_no_light");
  EXPECT_EQ(at(dark, kW / 2, kH / 2), (std::array<int, 3>{51, 96, 26}));
  s.lights.push_back(light(LightType::Point, {0.5, 0.6, 1.4}));
  const OffscreenImage img = expect_matches_reference(s, "emission_ambient_lit");
  EXPECT_TRUE(has(img, "PV_EMISSION=1") && has(img, "PV_SCENE_AMBIENT=1"));
}

TEST_P(LightCasters, Blinn) {
  Scene s = base_scene();
  s.render.specular_model = SpecularModel::Blinn;
  s.objects[0].material.shininess = 40;
  s.lights.push_back(light(LightType::Point, {-0.6, 0.4, 1.2}));
  const OffscreenImage img = expect_matches_reference(s, "blinn");
  EXPECT_TRUE(has(img, "PV_SPECULAR_MODEL=1"));
}

TEST_P(LightCasters, BlinnWithLPlusVZeroAtTheCentre) {
  // The face turns its normal away from the eye, towards a light straight behind
  // it on the view axis: at the centre pixel L = -V, H is undefined and spec = 0.
  Scene s = base_scene(false);
  s.render.specular_model = SpecularModel::Blinn;
  s.objects[0].material.specular = rgb(1);
  s.objects[0].material.shininess = 8;
  s.lights.push_back(light(LightType::Point, {0, 0, -2}));
  const OffscreenImage img = expect_matches_reference(s, "blinn_l_plus_v_zero");
  // I = 0.2*(0.2,0.15,0.1) + (0.8,0.6,0.4)*(1,0.95,0.9)*1 + 0: (214, 153, 97).
  EXPECT_EQ(at(img, kW / 2, kH / 2), (std::array<int, 3>{214, 153, 97}));
}

TEST_P(LightCasters, PerVertexSpecialisedEqualsFullShader) {
  // Gouraud evaluates the same function in the vertex shader; the reference is per
  // fragment, so here only the specialised and the full variant are compared.
  Scene s = base_scene();
  s.render.shading = ShadingFrequency::Vertex;
  s.render.specular_model = SpecularModel::Blinn;
  s.objects[0].material.emission = rgb(0.05);
  s.lights.push_back(light(LightType::Spot, {0.2, 0.1, 1.5}, {-0.2, 0.1, -1}));
  s.lights[0].cutoff_deg = 40;
  s.lights[0].attenuation = {1, 0.3, 0.1};
  s.lights.push_back(light(LightType::Directional, {}, {0.5, -0.2, -1}));
  OffscreenSession session(GetParam(), kW, kH);
  const OffscreenImage img = session.render(s);
  const OffscreenImage f = test::render_full_shader(session, s);
  const ReferenceImage ref = render_reference(s, kW, kH);
  const ImageErrorStats e = compare_rgb8(img.rgb8, f.rgb8, interior_mask(ref.face_id, kW, kH), kW, kH);
  EXPECT_GT(e.pixels, std::size_t(kW * kH / 4));
  EXPECT_LE(e.max_error, 1) << "at (" << e.worst_x << "," << e.worst_y << ")";
  EXPECT_TRUE(has(img, "PV_SHADING=1") && has(img, "PV_SPOT=1") && has(img, "PV_DIRECTIONAL=1"));
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(LightCasters);

}  // namespace
}  // namespace light_casters_render_test
}  // namespace pv
