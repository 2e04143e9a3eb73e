// The fast shadow method (shadow maps) on OSMesa and EGL against the reference's
// shadow rays (double), within the map method's tolerance (docs/contract.md, Light
// casters and shadows): on face interiors outside 2 pixels of a shadow boundary, at
// most kMaxWrongShare of the pixels shown otherwise than the shadow rays classify
// them, none of them a lit pixel shown shadowed (acne), and the lit image as many
// pixels at most more than 1 level off the reference. The hard cases: a plate and a
// box (a point light's cube map), a spot's perspective map, a directional light at
// grazing incidence, a light 89 degrees from the normal, a light very close to a
// face, a thin occluder edge-on and oblique, coplanar neighbours, shadows on several
// cube faces, PCF, and contact shadows with at most a texel of peter-panning.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <optional>

#include <glm/geometric.hpp>

#include "backends.hpp"
#include "reference/image_compare.hpp"
#include "reference/reference_renderer.hpp"
#include "reference/shadow_rays.hpp"
#include "render/offscreen_render.hpp"
#include "shadow_scenes.hpp"

namespace pv {
namespace shadows_map_test {
namespace {

using test::box;
using test::plate_and_box;
using test::point_light;

constexpr int kW = 161, kH = 121;
// The tolerance: a map resolves the boundary to a texel, not to the pixel, and a
// texel's footprint grows where the light grazes a face.
constexpr double kMaxWrongShare = 0.005;

class MapShadows : public ::testing::TestWithParam<OffscreenBackend> {
 protected:
  // min_shadowed: compared pixels in some light's shadow (so a test without shadows fails).
  void expect_map(Scene s, const std::string& name, std::size_t min_shadowed) {
    s.render.shadow_method = ShadowMethod::Map;
    OffscreenSession session(GetParam(), kW, kH);
    const ReferenceImage ref = render_reference(s, kW, kH);
    std::size_t shadowed = 0;
    const auto mask = test::away_from_shadow_edges(s, ref, kW, kH, shadowed);
    const OffscreenImage img = session.render(s);
    EXPECT_NE(img.stats.variant.find("PV_SHADOWS=1"), std::string::npos) << name;
    for (const auto& d : img.stats.effects.shadow_passes)
      if (d.simulate) {
        EXPECT_EQ(d.method, ShadowMethod::Map) << name;
      }
    const ImageErrorStats e = compare_rgb8(img.rgb8, ref.rgb8, mask, kW, kH);
    EXPECT_GT(e.pixels, std::size_t(kW * kH / 5)) << name;
    EXPECT_GE(shadowed, min_shadowed) << name << ": too few shadowed pixels to test";
    EXPECT_LE(double(e.above_1), kMaxWrongShare * double(e.pixels))
        << name << " on " << img.backend << ": max " << e.max_error << " levels at (" << e.worst_x << ","
        << e.worst_y << ")";
    for (int light = 0; light < int(s.lights.size()); ++light) {
      FrameOptions opt;
      opt.view = ViewMode::Shadow;
      opt.view_light = light;
      const OffscreenImage view = session.render(s, opt);
      const test::ShadowViewCount n = test::check_shadow_view(s, light, view.rgb8, mask, kW, kH);
      const std::size_t compared = n.lit + n.shadowed + n.away;
      EXPECT_LE(double(n.wrong), kMaxWrongShare * double(compared)) << name << ", light " << light;
      EXPECT_EQ(n.wrongly_shadowed, 0u) << name << ", light " << light << ": acne on lit faces";
      std::printf("[ stats    ] %s, light %d on %s: %zu lit, %zu shadowed, %zu away, %zu wrong (%zu acne)\n",
                  name.c_str(), light, img.backend.c_str(), n.lit, n.shadowed, n.away, n.wrong,
                  n.wrongly_shadowed);
    }
    std::printf("[ stats    ] %s on %s: %zu pixels (%zu shadowed), %zu above 1 level, RMSE %.3f\n",
                name.c_str(), img.backend.c_str(), e.pixels, shadowed, e.above_1, e.rmse);
  }
};

// A point light inside the scene's bounds: a cube map.
TEST_P(MapShadows, PlateAndBoxUnderAPointLight) { expect_map(plate_and_box(), "plate and box", 200); }

TEST_P(MapShadows, SpotLightsPerspectiveMap) {
  Scene s = plate_and_box();
  s.lights[0].type = LightType::Spot;
  s.lights[0].direction = {0.1, 0.2, -1};
  s.lights[0].cutoff_deg = 50;
  expect_map(s, "spot", 200);
}

TEST_P(MapShadows, FilteredWithPcf) {
  Scene s = plate_and_box();
  for (int pcf : {3, 5}) {
    s.render.shadow_map_pcf = pcf;
    expect_map(s, "pcf " + std::to_string(pcf), 200);
  }
}

TEST_P(MapShadows, GrazingDirectionalLight) {
  expect_map(test::grazing_directional(), "grazing directional", 500);
}

TEST_P(MapShadows, LightAt89DegreesShowsNoAcne) { expect_map(test::light_at_89_degrees(), "89 degrees", 0); }

TEST_P(MapShadows, LightVeryCloseToAFace) { expect_map(test::light_close_to_a_face(), "close light", 2000); }

TEST_P(MapShadows, ThinOccluderEdgeOnCastsNothingAndObliquelyABand) {
  expect_map(test::thin_wall({0, 0.3, 3}), "edge-on occluder", 0);  // the light in the wall's plane
  expect_map(test::thin_wall({1, 0.3, 3}), "thin occluder", 150);   // off it: a band x in [-0.67, -0.07]
}

TEST_P(MapShadows, CoplanarNeighboursNeverShadowEachOther) {
  expect_map(test::coplanar_neighbours(), "coplanar neighbours", 0);
}

// Coplanar overlapping faces: the light's pass adds it to the winner (the floor) only.
TEST_P(MapShadows, CoincidentFacesGetEachLightOnce) {
  expect_map(test::coincident_patch(), "coincident patch", 200);
}

// A point light low among three boxes: their shadows fall along +x, -x and -y, on
// the cube's +X, -X and -Y faces, and the floor below it on -Z.
TEST_P(MapShadows, CubeMapShadowsOnSeveralFaces) {
  Scene s = plate_and_box();
  s.objects.resize(1);
  s.objects.push_back(box("east", {1.0, -0.4, 0}, {1.4, 0.4, 0.5}));
  s.objects.push_back(box("west", {-1.4, -0.4, 0}, {-1.0, 0.4, 0.5}));
  s.objects.push_back(box("south", {-0.4, -1.4, 0}, {0.4, -1.0, 0.5}));
  s.lights = {point_light({0, 0, 0.6})};
  const Scene checked = s;
  expect_map(s, "cube faces", 1500);
  // Each box's shadow on the floor, beyond the box as seen from the light.
  const SceneRaycaster caster(checked);
  std::array<std::size_t, 3> in_shadow{};
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const auto hit = caster.intersect(pixel_ray(checked.camera, kW, kH, x + 0.5, y + 0.5));
      if (!hit || hit->object != 0 || trace_shadow_ray(caster, checked.lights[0], *hit).visible) continue;
      const glm::dvec3 p = hit->point;
      in_shadow[0] += p.x > 1.4 && std::abs(p.x) > std::abs(p.y);
      in_shadow[1] += p.x < -1.4 && std::abs(p.x) > std::abs(p.y);
      in_shadow[2] += p.y < -1.4 && std::abs(p.y) > std::abs(p.x);
    }
  for (std::size_t f = 0; f < 3; ++f) EXPECT_GT(in_shadow[f], 100u) << "shadow " << f;
}

// Contact: a unit box on a wide floor under a directional light 45 degrees from
// the normal, with the smallest map (256): every misclassified floor pixel lies
// within one texel's footprint on the floor (and a pixel's) of the shadow's
// exact outline, the hull of the box's corners projected along the light. A
// gap at the box's foot (peter-panning) larger than a texel would fail it.
TEST_P(MapShadows, ContactShadowPeterPansAtMostATexel) {
  Scene s;
  s.has_camera = true;
  s.camera.eye = {-2.5, -3.5, 3};
  s.camera.target = {0.5, 0.5, 0};
  s.camera.up = {0, 0, 1};
  s.camera.near_plane = 0.1;
  s.camera.far_plane = 100;
  s.render.shadows = true;
  s.render.shadow_method = ShadowMethod::Map;
  s.render.shadow_map_size = 256;
  s.objects.push_back(test::square("floor", {0, 0, 0}, 10, rgb(0.6, 0.7, 0.8)));
  s.objects.push_back(box("box", {0, 0, 0}, {1, 1, 1}));
  PhongLight sun = point_light({0, 0, 0});
  sun.type = LightType::Directional;
  sun.direction = glm::normalize(glm::dvec3{-1, -1, -std::sqrt(2.0)});  // 45 degrees from the floor's normal
  s.lights = {sun};
  // The outline: the box's corners moved along the light onto z = 0, and their hull.
  std::vector<glm::dvec2> pts;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 c{double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)};
    const glm::dvec3 p = c + sun.direction * (c.z / -sun.direction.z);
    pts.push_back({p.x, p.y});
  }
  std::sort(pts.begin(), pts.end(), [](auto a, auto b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  auto cross = [](glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<glm::dvec2> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {  // Andrew's monotone chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  auto outline_distance = [&](glm::dvec2 p) {
    double best = 1e300;
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const glm::dvec2 a = hull[i], b = hull[(i + 1) % hull.size()];
      const double t = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
      best = std::min(best, glm::length(p - (a + t * (b - a))));
    }
    return best;
  };
  // The map spans at most the bounds' diameter (plus its margin); a texel's footprint
  // on the floor is that over the cosine of the light's angle from the normal.
  const double texel = 2.0 * scene_bounds(s).radius() * 1.01 / 256.0;
  const double footprint = texel / std::abs(sun.direction.z);
  OffscreenSession session(GetParam(), kW, kH);
  FrameOptions opt;
  opt.view = ViewMode::Shadow;
  const OffscreenImage img = session.render(s, opt);
  const SceneRaycaster caster(s);
  std::size_t floor_pixels = 0, shadowed = 0, wrong = 0;
  double worst = 0;
  for (int y = 0; y + 1 < kH; ++y)
    for (int x = 0; x + 1 < kW; ++x) {
      auto floor_hit = [&](double px, double py) {
        auto h = caster.intersect(pixel_ray(s.camera, kW, kH, px, py));
        return h && h->object == 0 ? h : std::nullopt;
      };
      const auto hit = floor_hit(x + 0.5, y + 0.5);
      const auto right = floor_hit(x + 1.5, y + 0.5), below = floor_hit(x + 0.5, y + 1.5);
      if (!hit || !right || !below) continue;
      ++floor_pixels;
      const glm::dvec3 p = hit->point;
      const bool ref_lit = trace_shadow_ray(caster, sun, *hit).visible;
      shadowed += !ref_lit;
      const std::uint8_t* c = &img.rgb8[(std::size_t(y) * kW + x) * 3];
      const bool shown_lit = c[0] > 128;  // lit pale yellow, shadowed blue
      if (shown_lit == ref_lit) continue;
      ++wrong;
      const double pixel = std::max(glm::length(right->point - p), glm::length(below->point - p));
      const double d = outline_distance({p.x, p.y});
      worst = std::max(worst, d / (footprint + pixel));
      EXPECT_LE(d, footprint + pixel) << "at (" << x << "," << y << ") on " << img.backend;
    }
  EXPECT_GT(floor_pixels, std::size_t(kW * kH / 3));
  EXPECT_GT(shadowed, 500u);
  std::printf(
      "[ stats    ] contact on %s: %zu floor pixels, %zu shadowed, %zu wrong, worst at %.2f of "
      "(texel footprint %.3f + pixel)\n",
      img.backend.c_str(), floor_pixels, shadowed, wrong, worst, footprint);
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(MapShadows);

}  // namespace
}  // namespace shadows_map_test
}  // namespace pv
