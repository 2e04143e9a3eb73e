// The real panels under synthetic input: dragging the m_d grey slider and
// clicking the I_s switch change the parameter by the expected amount and the
// rendered face pixel to the contract's value for the new parameters.
#include <cmath>

#include "gui_fixture.hpp"
#include "ui/widgets.hpp"

namespace pv::test {
namespace panels_test {
namespace {

void expect_near_rgb(const std::array<int, 3>& got, const std::array<int, 3>& want, const char* what) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(got[c], want[c], 1) << what << " channel " << c << ": rendered " << got[c] << ", contract "
                                    << want[c];
}

constexpr int kFaceX = 600, kFaceY = 420;  // inside the quad, clear of the panels

TEST_F(GuiTest, DraggingTheDiffuseGreySliderSetsMdAndThePixel) {
  const auto rect = ui::item_rect("m_d (diffuse)/grey");
  ASSERT_TRUE(rect) << "the m_d grey slider was not drawn";
  // ImGui 1.86's slider maps x to [0, 1] over the frame minus a 2 px padding
  // and a GrabMinSize grab: t = (x - (x0 + 2 + g/2)) / (w - 4 - g).
  const float g = ImGui::GetStyle().GrabMinSize;
  const float x_min = rect->x0 + 2.0f + g * 0.5f, usable = (rect->x1 - rect->x0) - 4.0f - g;
  const float y = (rect->y0 + rect->y1) * 0.5f;
  const double start = (0.8 + 0.5 + 0.3) / 3.0;  // the slider shows the mean of m_d
  const float x0 = x_min + float(start) * usable, x1 = x0 + 60.0f;
  frame(x0, y, false);
  frame(x0, y, true);
  frame(x1, y, true);
  frame(x1, y, false);
  frame(x1, y, false);
  const double want = std::round(double((x1 - x_min) / usable) * 1000.0) / 1000.0;  // "%.3f" rounds the value
  const rgb md = core_->scene().objects[0].material.diffuse;
  // Within one pixel of travel (the frame's width is rounded to whole pixels) plus the rounding.
  EXPECT_NEAR(md.r, want, 1.0 / usable + 5e-4) << "60 px of a " << usable << " px slider from " << start;
  EXPECT_EQ(md.r, md.g);
  EXPECT_EQ(md.g, md.b);
  EXPECT_GT(md.r, start + 0.05);
  expect_near_rgb(pixel(kFaceX, kFaceY), contract_pixel(core_->scene(), kFaceX, kFaceY, {}),
                  "after the drag");
}

TEST_F(GuiTest, ClickingTheSpecularSwitchDropsIsFromThePixel) {
  const auto rect = ui::item_rect("I_s");
  ASSERT_TRUE(rect) << "the I_s switch was not drawn";
  // The highlight: the reflection of the light at (0.5, 1, 2) towards the eye
  // at (0, 0, 3) is where O = (x, y, 0) satisfies the mirror condition; any
  // pixel with a visible I_s will do, so take one near it and check I_s > 0.
  const int hx = 660, hy = 300;
  const Scene& s = core_->scene();
  PhongTerms no_spec;
  no_spec.specular = false;
  const auto with = contract_pixel(s, hx, hy, {}), without = contract_pixel(s, hx, hy, no_spec);
  ASSERT_GT(with[0] + with[1] + with[2], without[0] + without[1] + without[2] + 10) << "no highlight there";
  expect_near_rgb(pixel(hx, hy), with, "before the click");
  click(rect->x0 + (rect->y1 - rect->y0) * 0.5f, (rect->y0 + rect->y1) * 0.5f);  // the box, left of its label
  EXPECT_FALSE(core_->ui().terms.specular);
  EXPECT_TRUE(core_->ui().terms.diffuse);
  expect_near_rgb(pixel(hx, hy), without, "after switching I_s off");
}

}  // namespace
}  // namespace panels_test
}  // namespace pv::test
