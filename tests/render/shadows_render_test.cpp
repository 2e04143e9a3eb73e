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
#include "geometry/uv_sphere.hpp"
#include "reference/image_compare.hpp"
#include "reference/reference_renderer.hpp"
#include "reference/shadow_rays.hpp"
#include "render/offscreen_render.hpp"

namespace pv {
namespace {

constexpr int kW = 161, kH = 121;

SceneObject square(const char* name, glm::dvec3 c, double h, rgb diffuse) {
  SceneObject o;
  o.name = name;
  const std::array<glm::dvec3, 4> q{c + glm::dvec3{-h, -h, 0}, c + glm::dvec3{h, -h, 0},
                                    c + glm::dvec3{h, h, 0}, c + glm::dvec3{-h, h, 0}};
  o.mesh.add_polygon(q);
  o.material.ambient = rgb(0.15);
  o.material.diffuse = diffuse;
  o.material.specular = rgb(0.3);
  o.material.shininess = 12;
  return o;
}

// The box [lo, hi], quads wound counter-clockwise seen from outside.
SceneObject box(const char* name, glm::dvec3 lo, glm::dvec3 hi) {
  SceneObject o;
  o.name = name;
  for (int i = 0; i < 8; ++i)
    o.mesh.positions.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) o.mesh.add_face(f);
  o.material.ambient = rgb(0.2, 0.1, 0.1);
  o.material.diffuse = rgb(0.7, 0.3, 0.2);
  o.material.specular = rgb(0.4);
  o.material.shininess = 20;
  return o;
}

PhongLight point_light(glm::dvec3 p) {
  PhongLight l;
  l.position = p;
  l.ambient = rgb(0.2);
  l.diffuse = rgb(1, 0.95, 0.9);
  l.specular = rgb(1);
  return l;
}

// Floor 6 x 6 at z = 0, a plate 1.2 x 1.2 at z = 0.8, a box standing on the floor.
Scene plate_and_box() {
  Scene s;
  s.has_camera = true;
  s.camera.eye = {0.5, -5, 4};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.camera.fov_y_deg = 50;
  s.camera.near_plane = 0.1;
  s.camera.far_plane = 50;
  s.background = rgb(0.05, 0.1, 0.15);
  s.render.shadows = true;
  s.objects.push_back(square("floor", {0, 0, 0}, 3, rgb(0.6, 0.7, 0.8)));
  s.objects.push_back(square("plate", {-0.6, 0.2, 0.8}, 0.6, rgb(0.3, 0.8, 0.3)));
  s.objects.push_back(box("box", {1.0, 0.3, 0.0}, {1.8, 1.1, 0.9}));
  s.lights.push_back(point_light({0.3, -0.4, 3}));
  return s;
}

// Face-interior pixels whose 5 x 5 neighbourhood shows one face and one shadow
// state for every light (2 pixels from any shadow boundary); counts shadowed ones.
std::vector<std::uint8_t> away_from_shadow_edges(const Scene& s, const ReferenceImage& ref,
                                                 std::size_t& shadowed) {
  const SceneRaycaster caster(s);
  const Camera cam = effective_camera(s);
  std::vector<std::int64_t> key(std::size_t(kW) * kH, -1);  // face id * 2^8 + vis bits
  shadowed = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const Ray ray = pixel_ray(cam, kW, kH, x + 0.5, y + 0.5);
      const auto [t0, t1] = view_depth_range(cam, ray, true);
      const auto hit = caster.intersect(ray, t0, t1);
      if (!hit) continue;
      std::int64_t bits = 0;
      const auto vis = light_visibility(s, caster, *hit);
      for (std::size_t i = 0; i < vis.size(); ++i) bits |= std::int64_t(vis[i] > 0.0) << i;
      key[std::size_t(y) * kW + x] = caster.global_face_id(hit->object, hit->face) * 256 + bits;
    }
  std::vector<std::uint8_t> mask = interior_mask(ref.face_id, kW, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      std::uint8_t& m = mask[std::size_t(y) * kW + x];
      const std::int64_t k = key[std::size_t(y) * kW + x];
      for (int dy = -2; dy <= 2 && m; ++dy)
        for (int dx = -2; dx <= 2 && m; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= kW || yy >= kH || key[std::size_t(yy) * kW + xx] != k) m = 0;
        }
      if (m && k >= 0 && (k & 255) != (std::int64_t(1) << s.lights.size()) - 1) ++shadowed;
    }
  return mask;
}

class ExactShadows : public ::testing::TestWithParam<OffscreenBackend> {
 protected:
  // min_shadowed: compared pixels in some light's shadow (so a test without shadows fails).
  void expect_exact(const Scene& s, const std::string& name, std::size_t min_shadowed) {
    OffscreenSession session(GetParam(), kW, kH);
    const OffscreenImage img = session.render(s);
    const ReferenceImage ref = render_reference(s, kW, kH);
    std::size_t shadowed = 0;
    const auto mask = away_from_shadow_edges(s, ref, shadowed);
    const ImageErrorStats e = compare_rgb8(img.rgb8, ref.rgb8, mask, kW, kH);
    EXPECT_GT(e.pixels, std::size_t(kW * kH / 5)) << name;
    EXPECT_GE(shadowed, min_shadowed) << name << ": too few shadowed pixels to test";
    EXPECT_EQ(e.above_1, 0u) << name << " on " << img.backend << ": max " << e.max_error << " levels at ("
                             << e.worst_x << "," << e.worst_y << ")";
    FrameOptions full;
    full.full_shader = true;
    const OffscreenImage f = session.render(s, full);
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
  Scene s = plate_and_box();
  PhongLight sun = point_light({0, 0, 0});
  sun.type = LightType::Directional;
  sun.direction = {-1, -0.3, -0.0524};  // about 87 degrees from the floor's normal
  s.lights = {sun};
  expect_exact(s, "grazing directional", 500);
}

TEST_P(ExactShadows, LightAt89DegreesShowsNoAcne) {
  Scene s = plate_and_box();
  s.objects.erase(s.objects.begin() + 1);      // floor and box: the box's shadow runs far along +x
  s.lights = {point_light({-3000, 0, 52.4})};  // 89 degrees from the normal at the origin
  s.lights[0].diffuse = rgb(40);               // bright enough that a wrongly shadowed pixel shows
  expect_exact(s, "89 degrees", 0);
}

TEST_P(ExactShadows, LightVeryCloseToAFace) {
  Scene s = plate_and_box();
  s.lights = {point_light({-0.6, 0.2, 0.81})};  // 0.01 above the plate: its shadow covers most of the floor
  expect_exact(s, "close light", 2000);
}

TEST_P(ExactShadows, ThinOccluderEdgeOnCastsNothingAndObliquelyABand) {
  Scene s = plate_and_box();
  s.objects.resize(1);
  SceneObject wall;
  wall.name = "wall";
  const std::array<glm::dvec3, 4> q{glm::dvec3{0, -1, 0.2}, {0, 1, 0.2}, {0, 1, 1.2}, {0, -1, 1.2}};
  wall.mesh.add_polygon(q);  // a single polygon in the plane x = 0
  wall.material = s.objects[0].material;
  s.objects.push_back(wall);
  s.lights = {point_light({0, 0.3, 3})};  // in the wall's plane: it is seen edge-on
  expect_exact(s, "edge-on occluder", 0);
  s.lights = {point_light({1, 0.3, 3})};  // off the plane: a band x in [-0.67, -0.07] behind it
  expect_exact(s, "thin occluder", 150);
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
  Scene s = plate_and_box();
  s.objects.erase(s.objects.begin() + 2);  // floor and plate
  const std::array<glm::dvec3, 4> left{glm::dvec3{-3, -3, 0}, {0.1, -3, 0}, {0.1, 3, 0}, {-3, 3, 0}};
  const std::array<glm::dvec3, 4> right{glm::dvec3{0.1, -3, 0}, {3, -3, 0}, {3, 3, 0}, {0.1, 3, 0}};
  s.objects[0].mesh = PolygonMesh{};
  s.objects[0].mesh.add_polygon(left);
  SceneObject other = s.objects[0];
  other.name = "floor, right";
  other.mesh = PolygonMesh{};
  other.mesh.add_polygon(right);
  s.objects.push_back(other);
  s.lights = {point_light({-3000, 0, 52.4})};
  s.lights[0].diffuse = rgb(40);
  expect_exact(s, "coplanar neighbours", 0);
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
  s.lights.push_back(point_light({2.5, -1, 2}));
  OffscreenSession session(GetParam(), kW, kH);
  const ReferenceImage ref = render_reference(s, kW, kH);
  std::size_t shadowed = 0;
  const auto mask = away_from_shadow_edges(s, ref, shadowed);
  const SceneRaycaster caster(s);
  for (int light = 0; light < 2; ++light) {
    FrameOptions opt;
    opt.view = ViewMode::Shadow;
    opt.view_light = light;
    const OffscreenImage img = session.render(s, opt);
    std::size_t counts[3] = {0, 0, 0}, wrong = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        if (!mask[std::size_t(y) * kW + x]) continue;
        const auto hit = caster.intersect(pixel_ray(s.camera, kW, kH, x + 0.5, y + 0.5));
        const glm::dvec3 L = glm::normalize(s.lights[light].position - hit->point);
        const bool facing = glm::dot(caster.face_normal(hit->object, hit->face), L) > 0.0;
        const bool vis = trace_shadow_ray(caster, s.lights[light], *hit).visible;
        const int kind = !facing ? 2 : vis ? 0 : 1;  // lit, shadowed, away
        static const int kColour[3][3] = {{255, 217, 153}, {0, 51, 153}, {77, 77, 77}};
        ++counts[kind];
        const std::uint8_t* px = &img.rgb8[(std::size_t(y) * kW + x) * 3];
        for (int c = 0; c < 3; ++c)
          if (std::abs(int(px[c]) - kColour[kind][c]) > 1) {
            ++wrong;
            break;
          }
      }
    EXPECT_EQ(wrong, 0u) << "light " << light << " on " << img.backend;
    EXPECT_GT(counts[0], 1000u) << "light " << light;
    EXPECT_GT(counts[1], 100u) << "light " << light;
    std::printf(
        "[ stats    ] shadow view, light %d on %s: %zu lit, %zu shadowed, %zu facing away, %zu wrong\n",
        light, img.backend.c_str(), counts[0], counts[1], counts[2], wrong);
  }
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(ExactShadows);

}  // namespace
}  // namespace pv
