// The shadow-method combo under synthetic input: choosing "map" in the terms panel
// sets render.shadow_method, the renderer then draws that light with a shadow map
// ("map (asked for)"), and pixels well inside the plate's shadow and well in the
// light keep the colour the exact method gave them (within 1 level).
#include <imgui_internal.h>

#include "gui_fixture.hpp"
#include "reference/shadow_rays.hpp"
#include "analysis/shadow_analysis.hpp"
#include "ui/widgets.hpp"

namespace pv::test {
namespace shadow_method_gui_test {
namespace {

// Floor pixels whose shadow ray is blocked (shadowed) or not (lit), with every
// neighbour 8 pixels away of the same kind, so both methods' edges stay clear of them.
std::vector<std::pair<int, int>> floor_pixels(const Scene& s, bool shadowed) {
  const SceneRaycaster caster(s);
  auto kind = [&](int x, int y) {
    const auto hit = caster.intersect(pixel_ray(effective_camera(s), kW, kH, x + 0.5, y + 0.5));
    if (!hit || hit->object != 0) return -1;
    return trace_shadow_ray(caster, s.lights[0], *hit).visible ? 0 : 1;
  };
  std::vector<std::pair<int, int>> out;
  for (int y = 8; y < kH - 8 && out.size() < 4; y += 10)
    for (int x = 8; x < kW - 8 && out.size() < 4; x += 10) {
      const int want = shadowed ? 1 : 0;
      if (kind(x, y) == want && kind(x - 8, y) == want && kind(x + 8, y) == want && kind(x, y - 8) == want &&
          kind(x, y + 8) == want)
        out.push_back({x, y});
    }
  return out;
}

TEST_F(GuiTest, ChoosingMapDrawsTheShadowWithAMap) {
  ASSERT_TRUE(core_->open(std::string(PV_ASSETS) + "/scenes/shadows.json"));
  core_->scene().render.shadow_method = ShadowMethod::Exact;
  for (int i = 0; i < 3; ++i) frame(1, 1, false);
  const auto& passes = core_->renderer().stats().effects.shadow_passes;
  ASSERT_EQ(passes.size(), 1u);
  ASSERT_TRUE(passes[0].simulate);
  ASSERT_EQ(passes[0].method, ShadowMethod::Exact);
  const auto dark = floor_pixels(core_->scene(), true), bright = floor_pixels(core_->scene(), false);
  ASSERT_EQ(dark.size(), 4u);
  ASSERT_EQ(bright.size(), 4u);
  std::vector<std::array<int, 3>> before;
  for (const auto& [x, y] : dark) before.push_back(pixel(x, y));
  for (const auto& [x, y] : bright) before.push_back(pixel(x, y));
  // The floor is lit where the shadow rays reach the light, darker where they do not.
  EXPECT_GT(before[4][1], before[0][1] + 20);

  const auto combo = ui::item_rect("shadow method");
  ASSERT_TRUE(combo) << "the shadow method combo was not drawn";
  click(combo->x0 + 20, (combo->y0 + combo->y1) * 0.5f);  // opens its list
  ImGuiWindow* list = ImGui::FindWindowByName("##Combo_00");
  ASSERT_TRUE(list && list->Active) << "the combo's list did not open";
  // The second entry, "map (shadow maps)": one selectable row below the first.
  const ImGuiStyle& st = ImGui::GetStyle();
  const float row = ImGui::GetFontSize() + st.ItemSpacing.y;
  const float y = list->Pos.y + st.WindowPadding.y + row * 1.5f;
  click(list->Pos.x + list->Size.x * 0.5f, y);
  ASSERT_EQ(core_->scene().render.shadow_method, ShadowMethod::Map);
  frame(1, 1, false);
  frame(1, 1, false);
  const auto& now = core_->renderer().stats().effects.shadow_passes;
  ASSERT_EQ(now.size(), 1u);
  EXPECT_EQ(now[0].method, ShadowMethod::Map);
  EXPECT_EQ(describe_shadow_method(now[0]), "map (asked for)");
  std::size_t k = 0;
  for (const auto& list_of : {dark, bright})
    for (const auto& [x, y2] : list_of) {
      const auto got = pixel(x, y2);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], before[k][c], 1) << "(" << x << "," << y2 << ") channel " << c;
      ++k;
    }
}

}  // namespace
}  // namespace shadow_method_gui_test
}  // namespace pv::test
