// The shadows switch under synthetic input: a click sets render.shadows, and the
// renderer then decides a shadow pass for every light.
#include "gui_fixture.hpp"
#include "reference/shadow_rays.hpp"
#include "ui/widgets.hpp"

namespace pv::test {
namespace shadows_gui_test {
namespace {

TEST_F(GuiTest, ClickingShadowsTurnsThemOn) {
  ASSERT_FALSE(core_->scene().render.shadows);
  const auto rect = ui::item_rect("shadows");
  ASSERT_TRUE(rect) << "the shadows switch was not drawn";
  click(rect->x0 + (rect->y1 - rect->y0) * 0.5f, (rect->y0 + rect->y1) * 0.5f);
  EXPECT_TRUE(core_->scene().render.shadows)
      << "switch at (" << rect->x0 << "," << rect->y0 << ")-(" << rect->x1 << "," << rect->y1 << ")";
  frame(1, 1, false);  // a frame with the new setting
  EXPECT_EQ(core_->renderer().stats().effects.shadow_passes.size(), core_->scene().lights.size());
}

// assets/scenes/shadows.json: a plate over a floor. A floor pixel whose shadow ray the
// reference finds blocked, clicked in the viewer: its probe names the plate as the blocker.
TEST_F(GuiTest, ProbeShowsTheShadowRaysBlocker) {
  ASSERT_TRUE(core_->open(std::string(PV_ASSETS) + "/scenes/shadows.json"));
  frame(1, 1, false);
  const Scene& s = core_->scene();
  const SceneRaycaster caster(s);
  int px = -1, py = -1;
  for (int y = 360; y < 720 && px < 0; y += 8)
    for (int x = 320; x < 960 && px < 0; x += 8) {
      const auto hit = caster.intersect(pixel_ray(effective_camera(s), kW, kH, x + 0.5, y + 0.5));
      if (hit && hit->object == 0 && !trace_shadow_ray(caster, s.lights[0], *hit).visible) px = x, py = y;
    }
  ASSERT_GE(px, 0) << "no shadowed floor pixel found";
  click(px + 0.5f, py + 0.5f);
  const auto& probe = core_->probe();
  ASSERT_TRUE(probe && probe->result.hit);
  EXPECT_EQ(probe->result.hit->object, 0u);
  ASSERT_EQ(probe->result.shadows.size(), 1u);
  ASSERT_TRUE(probe->result.shadows[0].blocker.has_value());
  EXPECT_EQ(probe->result.shadows[0].blocker->object, 1u);
  EXPECT_NEAR(probe->result.shadows[0].blocker->point.z, 0.8, 1e-9);
  EXPECT_EQ(probe->result.detail.lights[0].diffuse, rgb(0.0));
}

}  // namespace
}  // namespace shadows_gui_test
}  // namespace pv::test
