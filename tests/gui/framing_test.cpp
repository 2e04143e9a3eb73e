// Framing beside the left panel (F, and opening a scene without a camera): the
// framed object's projected bounding box lies clear of the panel's rectangle,
// its centre in the middle of the free area, and orbiting keeps it there.
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "gui_fixture.hpp"

namespace pv::test {
namespace framing_test {
namespace {

// Window pixel of a world point, by glm's own look-at and perspective
// (y from the top), independent of the renderer's projection.
glm::dvec2 project(const Camera& c, const glm::dvec3& p) {
  const glm::dmat4 view = glm::lookAt(c.eye, c.target, c.up);
  const glm::dmat4 proj =
      glm::perspective(glm::radians(c.fov_y_deg), double(kW) / kH, c.near_plane, c.far_plane);
  const glm::dvec4 clip = proj * view * glm::dvec4(p, 1.0);
  return {(clip.x / clip.w + 1.0) * 0.5 * kW, (1.0 - clip.y / clip.w) * 0.5 * kH};
}

struct Box2 {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
};

Box2 projected_box(const Camera& c, const Bounds& b) {
  Box2 out;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 p{i & 1 ? b.hi.x : b.lo.x, i & 2 ? b.hi.y : b.lo.y, i & 4 ? b.hi.z : b.lo.z};
    const glm::dvec2 q = project(c, p);
    out.x0 = std::min(out.x0, q.x), out.x1 = std::max(out.x1, q.x);
    out.y0 = std::min(out.y0, q.y), out.y1 = std::max(out.y1, q.y);
  }
  return out;
}

ImRect panel() {
  ImGuiWindow* w = ImGui::FindWindowByName("phongview");
  EXPECT_NE(w, nullptr);
  return w ? w->Rect() : ImRect();
}

class FramingTest : public GuiTest {
 protected:
  void press(int key) {
    ImGui::GetIO().KeysDown[key] = true;
    frame(-1, -1, false);
    ImGui::GetIO().KeysDown[key] = false;
    frame(-1, -1, false);
  }
};

TEST_F(FramingTest, KeyFFramesTheSceneBesideThePanel) {
  press('F');
  const Camera& c = core_->camera().camera();
  const Bounds b = scene_bounds(core_->scene());
  const ImRect p = panel();
  ASSERT_GT(p.Max.x, 100.0f) << "the panel is the left column";
  const Box2 box = projected_box(c, b);
  EXPECT_GT(box.x0, p.Max.x) << "the framed box overlaps the panel";
  EXPECT_LT(box.x1, kW);
  EXPECT_GT(box.y0, 0.0);
  EXPECT_LT(box.y1, kH);
  // The bounds' centre sits in the middle of the free columns (panel's right edge + margin .. kW).
  const glm::dvec2 centre = project(c, b.centre());
  EXPECT_NEAR(centre.x, 0.5 * (p.Max.x + 8.0 + kW), 1.0);
  EXPECT_NEAR(centre.y, 0.5 * kH, 1.0);
  // It is drawn there: the pixel at the free area's centre shows the quad, not the background.
  const auto px = pixel(int(centre.x), int(centre.y));
  EXPECT_NE(px, (std::array<int, 3>{26, 26, 26})) << "background where the quad should be";
}

TEST_F(FramingTest, OrbitKeepsTheFramedCentreOnItsPixel) {
  press('F');
  const Bounds b = scene_bounds(core_->scene());
  const glm::dvec2 before = project(core_->camera().camera(), b.centre());
  frame(900, 400, false);
  frame(900, 400, true);
  frame(960, 430, true);
  frame(960, 430, false);
  const Camera& c = core_->camera().camera();
  EXPECT_NE(c.eye, glm::dvec3(0, 0, 3)) << "the drag did not orbit";
  const glm::dvec2 after = project(c, b.centre());
  EXPECT_NEAR(after.x, before.x, 1e-6);
  EXPECT_NEAR(after.y, before.y, 1e-6);
}

TEST_F(FramingTest, WithTheUiHiddenFramingUsesTheWholeWidth) {
  press('H');
  ASSERT_FALSE(core_->ui().show_ui);
  press('F');
  const glm::dvec2 centre = project(core_->camera().camera(), scene_bounds(core_->scene()).centre());
  EXPECT_NEAR(centre.x, 0.5 * kW, 1e-6);
  EXPECT_NEAR(centre.y, 0.5 * kH, 1e-6);
}

TEST_F(FramingTest, AMeshWithoutACameraOpensFramedBesideThePanel) {
  ASSERT_TRUE(core_->open(std::string(PV_TEST_DATA) + "/meshes/cube.obj"));
  frame(-1, -1, false);
  frame(-1, -1, false);
  const Bounds b = scene_bounds(core_->scene());
  const ImRect p = panel();
  const Box2 box = projected_box(core_->camera().camera(), b);
  EXPECT_GT(box.x0, p.Max.x);
  EXPECT_LT(box.x1, kW);
  EXPECT_GT(box.y0, 0.0);
  EXPECT_LT(box.y1, kH);
  // R returns to that framing, not to the one that ignores the panel.
  const Camera framed = core_->camera().camera();
  frame(900, 400, false);
  frame(900, 400, true);
  frame(960, 430, true);
  frame(960, 430, false);
  press('R');
  EXPECT_EQ(core_->camera().camera().eye, framed.eye);
  EXPECT_EQ(core_->camera().camera().target, framed.target);
}

}  // namespace
}  // namespace framing_test
}  // namespace pv::test
