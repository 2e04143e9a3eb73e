// The normal-construction overlay on the default scene: BA and BC as arrows
// from B, BA x BC at B and the right-hand-rule glyph, drawn only when asked,
// where the projection of the face's points says.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>

#include "backends.hpp"
#include "gl/framebuffer.hpp"
#include "render/normal_construction.hpp"
#include "render/renderer.hpp"

namespace pv {
namespace normal_construction_test {
namespace {

constexpr int kW = 192, kH = 144;

std::array<int, 3> rgb8(const glm::vec3& c) {
  return {int(std::lround(255.0f * c.r)), int(std::lround(255.0f * c.g)), int(std::lround(255.0f * c.b))};
}

bool near(const std::vector<std::uint8_t>& px, std::size_t i, std::array<int, 3> c) {
  return std::abs(px[i] - c[0]) <= 2 && std::abs(px[i + 1] - c[1]) <= 2 && std::abs(px[i + 2] - c[2]) <= 2;
}

int count_near(const std::vector<std::uint8_t>& px, std::array<int, 3> c) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < px.size(); i += 3) n += near(px, i, c);
  return n;
}

// Whether a pixel within 1 of the projection of world point w has colour c.
bool drawn_at(const std::vector<std::uint8_t>& px, const Renderer& r, const glm::dvec3& w,
              std::array<int, 3> c) {
  const glm::vec4 clip = r.view_projection() * glm::vec4(glm::vec3(w - r.origin()), 1.0f);
  const int x = int(std::floor((clip.x / clip.w * 0.5f + 0.5f) * kW));
  const int y = int(std::floor((0.5f - clip.y / clip.w * 0.5f) * kH));
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int xx = x + dx, yy = y + dy;
      if (xx < 0 || yy < 0 || xx >= kW || yy >= kH) continue;
      if (near(px, (std::size_t(yy) * kW + std::size_t(xx)) * 3, c)) return true;
    }
  return false;
}

// The segments themselves (no GL): BA runs from B to A, BC from B to C, and
// the curl turns counter-clockwise about Newell's normal, the way the polygon
// winds (right-hand rule), for a polygon listed clockwise seen from +z too.
TEST(NormalConstructionSegments, ArrowsFromBAndCurlAlongTheWinding) {
  for (const double turn : {1.0, -1.0}) {  // counter-clockwise, then clockwise seen from +z
    const std::vector<glm::dvec3> pts = {{0, 0, 0}, {2, 0, 0}, {2, 2 * turn, 0}, {0, 2 * turn, 0}};
    const NormalExplanation e = explain_normal(pts);
    std::vector<OverlayVertex> v;
    append_normal_construction(v, pts, e, 1.0, glm::dvec3(0.0));
    ASSERT_GE(v.size(), 6u);
    EXPECT_EQ(v[0].position, glm::vec3(2, 0, 0)) << "BA starts at B";
    EXPECT_EQ(v[1].position, glm::vec3(0, 0, 0)) << "and ends at A";
    EXPECT_EQ(v[0].colour, kConstructionBA);
    EXPECT_EQ(v[6].position, glm::vec3(2, 0, 0)) << "BC starts at B";
    EXPECT_EQ(v[7].position, glm::vec3(2, 2 * turn, 0)) << "and ends at C";
    const glm::vec3 c(1, turn, 0), n(e.newell);
    EXPECT_EQ(n, glm::vec3(0, 0, turn));
    int arc = 0, along = 0;
    for (std::size_t i = 0; i + 1 < v.size(); i += 2) {
      // Glyph segments in the curl's plane, at one radius from the centroid: the arc's chords.
      if (v[i].colour != kConstructionGlyph || std::abs(v[i].position.z) > 1e-6f) continue;
      if (std::abs(glm::length(v[i].position - c) - glm::length(v[i + 1].position - c)) > 1e-4f) continue;
      ++arc;
      along += glm::dot(glm::cross(v[i].position - c, v[i + 1].position - c), n) > 0.0f;
    }
    EXPECT_GE(arc, 20);
    EXPECT_EQ(along, arc) << "every chord of the curl turns the way the polygon winds";
  }
}

class NormalConstructionRender : public ::testing::TestWithParam<OffscreenBackend> {};

TEST_P(NormalConstructionRender, DrawnOnlyWhenAskedWhereThePointsProject) {
  auto context = create_offscreen_context(GetParam(), kW, kH);
  Renderer r(context->loader());
  gl::OffscreenFramebuffer fb(kW, kH);
  LinePass lines;
  const Scene scene = default_scene();
  r.upload(scene);
  const auto frame = [&](bool construction) {
    fb.bind_for_drawing();
    r.draw(scene, effective_camera(scene), kW, kH);
    if (construction) {
      std::vector<glm::dvec3> pts;
      scene.objects[0].mesh.face_points(1, pts);  // CDEF, the middle face
      std::vector<OverlayVertex> v;
      append_normal_construction(v, pts, explain_normal(pts), 0.3 * r.scene_radius(), r.origin());
      lines.draw(r.programs(), r.view_projection(), v);
    }
    return fb.read_rgb8();
  };
  const auto off = frame(false), on = frame(true);
  const auto ba = rgb8(kConstructionBA), bc = rgb8(kConstructionBC), glyph = rgb8(kConstructionGlyph),
             against = rgb8(kConstructionAgainst);
  for (const auto& c : {ba, bc, glyph, against}) EXPECT_EQ(count_near(off, c), 0) << "nothing unless asked";
  EXPECT_GE(count_near(on, ba), 20);
  EXPECT_GE(count_near(on, bc), 10);
  EXPECT_GE(count_near(on, glyph), 20);
  EXPECT_GE(count_near(on, against), 3) << "BA x BC at B points away from the viewer: red";
  // Face 1 is A (-1,-0.5,0), B (1,-0.5,0), C (1,0.5,0), D (-1,0.5,0): the
  // arrows pass through the midpoints of BA and BC, the glyph's normal through the centroid (0, 0, 0).
  const glm::dvec3 a(-1, -0.5, 0), b(1, -0.5, 0), c(1, 0.5, 0);
  EXPECT_TRUE(drawn_at(on, r, (a + b) * 0.5, ba)) << "BA runs from B to A";
  EXPECT_TRUE(drawn_at(on, r, (b + c) * 0.5, bc)) << "BC runs from B to C";
  EXPECT_TRUE(drawn_at(on, r, glm::dvec3(0.0), glyph)) << "the normal passes through the centroid";
  int changed = 0;
  for (std::size_t i = 0; i < on.size(); i += 3) changed += !near(on, i, {off[i], off[i + 1], off[i + 2]});
  EXPECT_LT(changed, kW * kH / 10) << "only thin lines are added";
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(NormalConstructionRender);

}  // namespace
}  // namespace normal_construction_test
}  // namespace pv
