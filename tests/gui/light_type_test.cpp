// The Lights panel's type switch under synthetic input: a click on "spot" turns
// the light into a spot light (default axis -Z, cutoff 45 deg), and the face's
// pixels follow the contract: lit inside the cone, black outside it.
#include "gui_fixture.hpp"
#include "ui/widgets.hpp"

namespace pv::test {
namespace light_type_test {
namespace {

TEST_F(GuiTest, ClickingSpotMakesTheLightASpot) {
  const auto header = ui::item_rect("Lights header");
  ASSERT_TRUE(header) << "the Lights header was not drawn";
  click(header->x0 + 30, (header->y0 + header->y1) * 0.5f);  // open it
  const auto rect = ui::item_rect("light type/spot");
  ASSERT_TRUE(rect) << "the spot switch was not drawn";
  click(rect->x0 + (rect->y1 - rect->y0) * 0.5f, (rect->y0 + rect->y1) * 0.5f);
  const PhongLight& l = core_->scene().lights[0];
  ASSERT_EQ(l.type, LightType::Spot);
  // The light at (0.5, 1, 2) aims down -Z with a 45 deg cone: it covers the quad's
  // points within 2 of (0.5, 1, 0). (660, 300) and (700, 200) are inside; (445, 560), near
  // the corner (-1, -1), is not.
  for (const auto& [x, y] : {std::pair{660, 300}, std::pair{700, 200}, std::pair{445, 560}}) {
    const auto want = contract_pixel(core_->scene(), x, y), got = pixel(x, y);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1) << "(" << x << "," << y << ") channel " << c;
  }
  EXPECT_EQ(contract_pixel(core_->scene(), 445, 560)[0], 0) << "the chosen corner should be outside the cone";
  EXPECT_GT(contract_pixel(core_->scene(), 660, 300)[0], 100);
}

}  // namespace
}  // namespace light_type_test
}  // namespace pv::test
