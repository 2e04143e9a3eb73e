// The vertex-normal arrows and the edges overlay on one quad: each drawn only
// when asked for; the arrows start at the four vertices and run along the face
// normal +Z; the polygon's outline is drawn, its triangulation diagonal only
// with edges.diagonals. Pixel positions come from glm's look-at and
// perspective.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>

#include "backends.hpp"
#include "render/offscreen_render.hpp"
#include "../support/cameras.hpp"

namespace pv {
namespace overlay_edges_test {
namespace {

constexpr int kW = 160, kH = 120;

Scene quad(const glm::dvec3& eye) {
  Scene s;
  s.has_camera = true;
  s.camera = test::aimed_at_origin(eye, 50, 20);
  s.background = rgb(0.0);
  SceneObject o;
  o.name = "quad";
  const std::array<glm::dvec3, 4> pts{glm::dvec3{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};  // N = +Z
  o.mesh.add_polygon(pts);
  o.material.ambient = rgb(0.1);
  o.material.diffuse = rgb(0.5, 0.1, 0.1);  // dark red: far from the overlays' colours
  o.material.specular = rgb(0.0);
  s.objects.push_back(o);
  PhongLight l;
  l.position = {0, 0, 3};
  s.lights.push_back(l);
  return s;
}

std::array<int, 3> rgb8(const glm::vec3& c) {
  return {int(std::lround(c.r * 255)), int(std::lround(c.g * 255)), int(std::lround(c.b * 255))};
}

// Whether a pixel within 1 of (x, y) has colour c (within 3 levels).
bool near_colour(const OffscreenImage& img, glm::dvec2 at, std::array<int, 3> c) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = int(at.x) + dx, y = int(at.y) + dy;
      if (x < 0 || y < 0 || x >= kW || y >= kH) continue;
      const std::size_t i = (std::size_t(y) * kW + x) * 3;
      if (std::abs(img.rgb8[i] - c[0]) <= 3 && std::abs(img.rgb8[i + 1] - c[1]) <= 3 &&
          std::abs(img.rgb8[i + 2] - c[2]) <= 3)
        return true;
    }
  return false;
}

int count_colour(const OffscreenImage& img, std::array<int, 3> c) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < img.rgb8.size(); i += 3)
    n += std::abs(img.rgb8[i] - c[0]) <= 3 && std::abs(img.rgb8[i + 1] - c[1]) <= 3 &&
         std::abs(img.rgb8[i + 2] - c[2]) <= 3;
  return n;
}

class OverlayEdgesRender : public ::testing::TestWithParam<OffscreenBackend> {};

TEST_P(OverlayEdgesRender, VertexArrowsOnlyWhenAskedAtTheVerticesAlongTheNormal) {
  OffscreenSession session(GetParam(), kW, kH);
  Scene s = quad({2.5, 0.8, 2.5});
  s.render.show_normals = true;
  s.render.normals_length = 0.5;  // of the bounding radius sqrt(2): arrows 0.7071 long
  const OffscreenImage faces_only = session.render(s);
  s.render.normals_at_vertices = true;
  const OffscreenImage with_vertices = session.render(s);
  const std::array<int, 3> cyan = rgb8(kVertexNormalFront);
  EXPECT_EQ(count_colour(faces_only, cyan), 0) << "vertex arrows drawn without being asked for";
  const double len = 0.5 * std::sqrt(2.0);
  for (const glm::dvec3 v : {glm::dvec3{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}) {
    for (const double t : {0.3, 0.6, 0.9}) {  // along the arrow from the vertex, N = +Z
      const glm::dvec2 at = test::glm_pixel(s.camera, kW, kH, v + glm::dvec3(0, 0, t * len));
      EXPECT_TRUE(near_colour(with_vertices, at, cyan))
          << "no cyan at " << t << " of the arrow from (" << v.x << ", " << v.y << ")";
      EXPECT_FALSE(near_colour(faces_only, at, cyan));
    }
  }
}

TEST_P(OverlayEdgesRender, OutlineDrawnDiagonalOnlyWhenAsked) {
  OffscreenSession session(GetParam(), kW, kH);
  Scene s = quad({0, 0, 3});  // head-on: the quad fills the middle of the image
  const OffscreenImage plain = session.render(s);
  s.render.show_edges = true;
  const OffscreenImage outline = session.render(s);
  s.render.edges_diagonals = true;
  const OffscreenImage both = session.render(s);
  const std::array<int, 3> edge = rgb8(kEdgeColour), diagonal = rgb8(kDiagonalColour);
  // Midpoints of the four polygon edges.
  for (const glm::dvec3 m : {glm::dvec3{0, -1, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}}) {
    const glm::dvec2 at = test::glm_pixel(s.camera, kW, kH, m);
    EXPECT_FALSE(near_colour(plain, at, edge));
    EXPECT_TRUE(near_colour(outline, at, edge)) << "edge midpoint (" << m.x << ", " << m.y << ") not drawn";
    EXPECT_TRUE(near_colour(both, at, edge));
  }
  // The convex quad is fanned from vertex 0: its one diagonal runs from (-1,
  // -1) to (1, 1).
  for (const double t : {-0.5, 0.5}) {
    const glm::dvec2 at = test::glm_pixel(s.camera, kW, kH, {t, t, 0});
    EXPECT_FALSE(near_colour(outline, at, diagonal)) << "the diagonal is drawn without being asked for";
    EXPECT_TRUE(near_colour(both, at, diagonal)) << "the diagonal is missing at " << t;
  }
  EXPECT_EQ(count_colour(outline, diagonal), 0);
  // The other diagonal is no edge of the triangulation.
  EXPECT_FALSE(near_colour(both, test::glm_pixel(s.camera, kW, kH, {0.5, -0.5, 0}), diagonal));
  EXPECT_EQ(count_colour(plain, edge), 0);
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(OverlayEdgesRender);

}  // namespace
}  // namespace overlay_edges_test
}  // namespace pv
