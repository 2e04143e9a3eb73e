// The shadows switch under synthetic input: a click sets render.shadows, and the
// renderer then decides a shadow pass for every light.
#include "gui_fixture.hpp"
#include "ui/widgets.hpp"

namespace pv::test {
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

}  // namespace
}  // namespace pv::test
