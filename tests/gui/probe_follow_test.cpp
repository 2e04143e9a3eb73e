// The probe follows the clicked 3D point O, not its pixel: after an orbit, a
// pan or an occluder, O stays the same point, the pixel is where O projects
// now, and the panel says when O is hidden or off screen.
#include <cmath>

#include <glm/geometric.hpp>

#include "gui_fixture.hpp"
#include "../support/cameras.hpp"

namespace pv::test {
namespace probe_follow_test {
namespace {

class ProbeFollowTest : public GuiTest {
 protected:
  glm::dvec3 click_on_quad() {
    const float px = kW / 2 + 40.5f, py = kH / 2 + 0.5f;
    frame(px, py, true);
    frame(px, py, false);
    frame(-1, -1, false);
    EXPECT_TRUE(core_->probe() && core_->probe()->result.hit);
    return core_->probe() && core_->probe()->result.hit ? core_->probe()->result.hit->point : glm::dvec3(0);
  }
  void drag(float x0, float y0, float x1, float y1) {
    frame(x0, y0, false);
    frame(x0, y0, true);
    frame(x1, y1, true);
    frame(x1, y1, false);
    frame(-1, -1, false);
  }
};

TEST_F(ProbeFollowTest, OrbitKeepsPointOAndMovesItsPixel) {
  const glm::dvec3 o = click_on_quad();
  const int x0 = core_->probe()->x, y0 = core_->probe()->y;
  drag(700, 300, 760, 330);  // orbit
  const Camera& c = core_->camera().camera();
  ASSERT_NE(c.eye, glm::dvec3(0, 0, 3)) << "the drag did not orbit";
  const ViewerProbe& p = *core_->probe();
  ASSERT_TRUE(p.result.hit);
  EXPECT_EQ(p.result.hit->point, o) << "O must stay the clicked point";
  EXPECT_EQ(p.result.hit->face, 0u);
  EXPECT_EQ(p.visibility, ProbeVisibility::Visible);
  const glm::dvec2 q = glm_pixel(c, kW, kH, o);
  EXPECT_EQ(p.x, int(std::floor(q.x)));
  EXPECT_EQ(p.y, int(std::floor(q.y)));
  EXPECT_TRUE(p.x != x0 || p.y != y0) << "O's pixel should have moved with the orbit";
  // V is from the new eye to O; N is the quad's +Z.
  const glm::dvec3 v = glm::normalize(c.eye - o);
  EXPECT_NEAR(glm::length(p.result.detail.to_viewer - v), 0.0, 1e-12);
  EXPECT_EQ(p.result.detail.normal, glm::dvec3(0, 0, 1));
  // The GPU pixel read at O's new place agrees with the contract evaluated at O.
  ASSERT_TRUE(p.result.rendered_rgb8);
  for (int ch = 0; ch < 3; ++ch)
    EXPECT_NEAR((*p.result.rendered_rgb8)[ch], p.result.expected_rgb8[ch], 1) << "channel " << ch;
}

TEST_F(ProbeFollowTest, PanningOAwaySaysOffScreen) {
  const glm::dvec3 o = click_on_quad();
  core_->camera().pan(-4.0 * kW, 0, kH);  // the scene follows the mouse: far off to the left
  frame(-1, -1, false);
  const ViewerProbe& p = *core_->probe();
  EXPECT_EQ(p.visibility, ProbeVisibility::OffScreen);
  EXPECT_EQ(p.result.hit->point, o);
  EXPECT_FALSE(p.result.rendered_rgb8) << "no pixel shows O";
}

TEST_F(ProbeFollowTest, AFaceInFrontSaysHidden) {
  const glm::dvec3 o = click_on_quad();
  // A small square at z = 1 around where the eye's ray to O crosses that plane:
  // eye (0, 0, 3) + (O - eye) * 2/3.
  const glm::dvec3 e(0, 0, 3), m = e + (o - e) * (2.0 / 3.0);
  SceneObject occluder;
  occluder.name = "occluder";
  const glm::dvec3 pts[] = {m + glm::dvec3(-0.1, -0.1, 0), m + glm::dvec3(0.1, -0.1, 0),
                            m + glm::dvec3(0.1, 0.1, 0), m + glm::dvec3(-0.1, 0.1, 0)};
  occluder.mesh.add_polygon(pts);
  core_->scene().objects.push_back(occluder);
  core_->ui().geometry_changed = true;
  frame(-1, -1, false);
  frame(-1, -1, false);
  const ViewerProbe& p = *core_->probe();
  EXPECT_EQ(p.visibility, ProbeVisibility::Hidden);
  EXPECT_EQ(p.result.hit->object, 0u);
  EXPECT_EQ(p.result.hit->point, o);
}

}  // namespace
}  // namespace probe_follow_test
}  // namespace pv::test
