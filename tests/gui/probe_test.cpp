// A synthetic click on a known pixel of the quad scene probes the expected
// point O and the vectors N, L, V, R and the terms, derived here by hand.
#include <cmath>

#include <glm/geometric.hpp>

#include "gui_fixture.hpp"

namespace pv::test {
namespace probe_test {
namespace {

void expect_vec(const glm::dvec3& got, const glm::dvec3& want, double tol, const char* what) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], tol) << what << "[" << c << "]";
}

TEST_F(GuiTest, ClickExplainsPointO) {
  const int px = 700, py = 300;
  const auto before = pixel(px, py);  // the image there before the probe's arrows cover O
  click(px + 0.5f, py + 0.5f);        // a press and release without motion probes
  const auto& probe = core_->probe();
  ASSERT_TRUE(probe);
  EXPECT_EQ(probe->x, px);
  EXPECT_EQ(probe->y, py);
  const PixelProbe& p = probe->result;
  ASSERT_TRUE(p.hit);

  // O: the pixel-centre ray from E = (0, 0, 3) meets z = 0. With a 60 degree
  // vertical field of view, a pixel spans 2 tan(30 deg) / 720 at unit depth;
  // pixel (700, 300)'s centre lies 60.5 px right of and 59.5 px above the
  // image centre (640, 360), so at depth 3, O = 3 * 2 tan(30)/720 * (60.5, 59.5).
  const double per_px = 3.0 * 2.0 * std::tan(M_PI / 6.0) / 720.0;
  const glm::dvec3 o(60.5 * per_px, 59.5 * per_px, 0.0);
  expect_vec(p.hit->point, o, 1e-9, "O");
  const glm::dvec3 n(0, 0, 1), e(0, 0, 3), light(0.5, 1.0, 2.0);
  const glm::dvec3 v = glm::normalize(e - o), l = glm::normalize(light - o);
  const double cos_nl = l.z;            // N = +Z
  const glm::dvec3 r(-l.x, -l.y, l.z);  // 2 cos_nl N - L mirrors L's x and y
  const double cos_vr = std::max(glm::dot(r, v), 0.0);
  expect_vec(p.detail.normal, n, 1e-12, "N");
  expect_vec(p.detail.to_viewer, v, 1e-12, "V");
  ASSERT_EQ(p.detail.lights.size(), 1u);
  const PhongLightTerms& t = p.detail.lights[0];
  expect_vec(t.to_light, l, 1e-12, "L");
  expect_vec(t.reflected, r, 1e-12, "R");
  EXPECT_NEAR(t.cos_nl, cos_nl, 1e-12);
  EXPECT_NEAR(t.cos_vr, cos_vr, 1e-12);
  // I_a = 0.2 * 0.2; I_d = m_d * 1 * cos_nl; I_s = 0.5 * 1 * cos_vr^16.
  expect_vec(t.ambient, glm::dvec3(0.04), 1e-12, "I_a");
  expect_vec(t.diffuse, glm::dvec3(0.8, 0.5, 0.3) * cos_nl, 1e-12, "I_d");
  expect_vec(t.specular, glm::dvec3(0.5 * std::pow(cos_vr, 16.0)), 1e-12, "I_s");
  const glm::dvec3 total = t.ambient + t.diffuse + t.specular;
  expect_vec(p.total, total, 1e-12, "I");
  for (int c = 0; c < 3; ++c) {
    const int want = int(std::lround(255.0 * std::clamp(total[c], 0.0, 1.0)));
    EXPECT_EQ(p.expected_rgb8[c], want) << "channel " << c;
    ASSERT_TRUE(p.rendered_rgb8);
    EXPECT_NEAR((*p.rendered_rgb8)[c], want, 1) << "rendered channel " << c;
  }
  for (int c = 0; c < 3; ++c)
    EXPECT_EQ(before[c], (*p.rendered_rgb8)[c]) << "the probe reads the image's pixel";
}

TEST_F(GuiTest, DragDoesNotProbeButOrbits) {
  const glm::dvec3 eye0 = core_->camera().camera().eye;
  frame(700, 300, false);
  frame(700, 300, true);
  frame(740, 300, true);
  frame(740, 300, false);
  EXPECT_FALSE(core_->probe()) << "a drag is not a click";
  const Camera& c = core_->camera().camera();
  EXPECT_NE(c.eye, eye0);
  EXPECT_NEAR(glm::length(c.eye - c.target), 3.0, 1e-9) << "orbiting keeps the distance";
}

// Render on demand: after one press and one release, and no further event,
// the window draws only while the viewer asks for it. Those frames must
// include one drawn with the probe's result already known, so the panel
// shows it without waiting for the next mouse move.
TEST_F(GuiTest, ClickShowsTheWholeProbeWithoutAnotherEvent) {
  const int px = kW / 2 + 40, py = kH / 2;
  frame(px + 0.5f, py + 0.5f, true);   // the press event
  frame(px + 0.5f, py + 0.5f, false);  // the release event: a click
  int drawn_with_result = 0, frames = 0;
  while (core_->wants_redraw() && frames < 20) {  // what the window loop does without events
    const bool known = core_->probe() && core_->probe()->result.hit;
    frame(px + 0.5f, py + 0.5f, false);
    ++frames;
    if (known) ++drawn_with_result;
  }
  ASSERT_TRUE(core_->probe());
  EXPECT_TRUE(core_->probe()->result.hit);
  EXPECT_GE(drawn_with_result, 1) << "the probe panel was never drawn with the result";
  EXPECT_LT(frames, 20) << "the viewer never settles";
}

}  // namespace
}  // namespace probe_test
}  // namespace pv::test
