// The false-colour legend: a bar with values in the cos(N,L), cos(V,R) and
// cos^a views, swatches in the saturation view, nothing in the lit view. The
// bar's pixels follow the shader's ramp (shaders/lit.frag): v < 0 gives
// (0.1, 0.3, 1) * -v, v >= 0 gives (1, 0.95, 0.6) * v.
#include <imgui_internal.h>

#include <cstdlib>

#include "gui_fixture.hpp"
#include "ui/widgets.hpp"

namespace pv::test {
namespace legend_test {
namespace {

bool legend_shown() {
  ImGuiWindow* w = ImGui::FindWindowByName("Legend");
  return w && w->Active;
}

class LegendTest : public GuiTest {
 protected:
  void show(ViewMode v) {
    core_->ui().view = v;
    core_->ui().scene_changed = true;
    for (int i = 0; i < 3; ++i) frame(-1, -1, false);  // an auto-sized window appears on its second frame
  }
  // The bar's pixel at segment i of 64 (its centre), halfway down.
  std::array<int, 3> segment(int i) {
    const auto r = ui::item_rect("legend bar");
    EXPECT_TRUE(r.has_value());
    if (!r) return {-1, -1, -1};
    EXPECT_NEAR(r->x1 - r->x0, 260.0f, 0.5f);
    const float x = r->x0 + (r->x1 - r->x0) * (i + 0.5f) / 64.0f, y = 0.5f * (r->y0 + r->y1);
    return pixel(int(x), int(y));
  }
};

void expect_near(std::array<int, 3> got, std::array<int, 3> want, const char* what) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 2) << what << ", channel " << c;
}

TEST_F(LegendTest, NoLegendInTheLitView) {
  show(ViewMode::Lit);
  EXPECT_FALSE(legend_shown());
}

TEST_F(LegendTest, CosNLBarRunsFromBlueThroughBlackToYellow) {
  show(ViewMode::CosNL);
  ASSERT_TRUE(legend_shown());
  // Segment centres: v = -1 + 2 (i + 0.5) / 64.
  expect_near(segment(0), {25, 75, 251}, "v = -0.984: 255 * 0.984 * (0.1, 0.3, 1)");
  expect_near(segment(31), {0, 1, 4}, "v = -0.016");
  expect_near(segment(32), {4, 4, 2}, "v = +0.016: 255 * 0.016 * (1, 0.95, 0.6)");
  expect_near(segment(63), {251, 238, 151}, "v = 0.984: 255 * 0.984 * (1, 0.95, 0.6)");
  show(ViewMode::Lit);
  EXPECT_FALSE(legend_shown()) << "the legend must go with the view";
}

TEST_F(LegendTest, CosVRAndSpecularFactorBarsSpanZeroToOne) {
  for (ViewMode v : {ViewMode::CosVR, ViewMode::SpecularFactor}) {
    show(v);
    ASSERT_TRUE(legend_shown());
    expect_near(segment(0), {2, 2, 1}, "v = 0.0078");
    expect_near(segment(32), {129, 123, 78}, "v = 0.5078: 255 * 0.508 * (1, 0.95, 0.6)");
    expect_near(segment(63), {253, 240, 152}, "v = 0.992");
  }
}

TEST_F(LegendTest, SaturationViewShowsItsSwatch) {
  show(ViewMode::Saturation);
  EXPECT_TRUE(legend_shown());
}

}  // namespace
}  // namespace legend_test
}  // namespace pv::test
