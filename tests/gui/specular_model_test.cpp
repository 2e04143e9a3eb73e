// The Phong/Blinn switch under synthetic input: a click sets render.specular_model
// and the rendered face pixel follows the contract's Blinn value.
#include "gui_fixture.hpp"
#include "ui/widgets.hpp"

namespace pv::test {
namespace specular_model_test {
namespace {

TEST_F(GuiTest, ClickingBlinnSwitchesTheSpecularModel) {
  const auto rect = ui::item_rect("blinn");
  ASSERT_TRUE(rect) << "the Blinn switch was not drawn";
  const int hx = 660, hy = 300;  // near the Phong highlight (see panels_test.cpp)
  Scene blinn = core_->scene();
  blinn.render.specular_model = SpecularModel::Blinn;
  const auto phong_px = contract_pixel(core_->scene(), hx, hy), blinn_px = contract_pixel(blinn, hx, hy);
  ASSERT_NE(phong_px, blinn_px) << "the two models give the same pixel there";
  click(rect->x0 + (rect->y1 - rect->y0) * 0.5f, (rect->y0 + rect->y1) * 0.5f);
  EXPECT_EQ(core_->scene().render.specular_model, SpecularModel::Blinn);
  const auto got = pixel(hx, hy);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], blinn_px[c], 1) << "channel " << c;
}

}  // namespace
}  // namespace specular_model_test
}  // namespace pv::test
