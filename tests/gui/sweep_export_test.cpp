// The viewer's sweep export: key S over the exponent slider writes the sheet
// of a = 1 ... 1000 (log) from the current view. Where cos(V,R) < 1, cos^a falls
// as a grows, so no pixel of a tile may be brighter than the same pixel of the
// tile before it (beyond rounding), and the highlight must shrink overall
// (m_d is set to 0 first, so what is above ambient is I_s = m_s*l_s*cos^a).
#include <filesystem>

#include "gui_fixture.hpp"

namespace pv::test {
namespace sweep_export_test {
namespace {

TEST_F(GuiTest, KeySOverTheExponentExportsItsSweep) {
  const std::string path = std::string(PV_TEST_OUT) + "/sweep_export.png";
  std::filesystem::create_directories(PV_TEST_OUT);
  std::filesystem::remove(path);
  core_->ui().sweep_path = path;
  ImGuiIO& io = ImGui::GetIO();
  // The exponent slider of the material panel (left column, open by default).
  const float x = 110, y = 320;
  frame(x, y, false);
  ASSERT_EQ(core_->ui().sweep_hover, "objects[0].material.shininess=1:1000:5:log")
      << "hovering names the sweep";
  // The frame that exports still draws into the window's framebuffer: a change
  // of m_d made just before it shows there.
  const auto before = pixel(640, 360);
  core_->scene().objects[0].material.diffuse = rgb(0.0);
  io.KeysDown[int('S')] = true;
  frame(x, y, false);
  io.KeysDown[int('S')] = false;
  EXPECT_NE(pixel(640, 360), before) << "the exporting frame drew elsewhere";
  const ui::ContactSheet& s = core_->last_sheet();
  ASSERT_EQ(s.cols, 5);
  EXPECT_EQ(s.rows, 1);
  EXPECT_EQ(s.tile_w, 256);
  EXPECT_EQ(s.tile_h, 144) << "the view's 16:9";
  EXPECT_EQ(s.uploads, 0) << "a material sweep reuses the viewer's geometry";
  EXPECT_EQ(s.labels, (std::vector<std::string>{"shininess=1", "shininess=5.623", "shininess=31.62",
                                                "shininess=177.8", "shininess=1000"}));
  EXPECT_TRUE(std::filesystem::exists(path));
  int worse = 0, bright_first = 0, bright_last = 0;
  for (int t = 0; t + 1 < s.cols; ++t)
    for (int py = 0; py < s.tile_h; ++py)
      for (int px = 0; px < s.tile_w; ++px)
        for (int k = 0; k < 3; ++k) {
          const std::size_t a = (std::size_t(py) * s.width() + std::size_t(t * s.tile_w + px)) * 3 + k;
          const int now = s.rgb[a], next = s.rgb[a + std::size_t(s.tile_w) * 3];
          worse += next > now + 1;
          if (t == 0) bright_first += now > 60;
          if (t + 2 == s.cols) bright_last += next > 60;
        }
  EXPECT_EQ(worse, 0) << "a larger exponent never brightens a pixel";
  EXPECT_GT(bright_first, 2 * bright_last) << "the highlight shrinks";
}

}  // namespace
}  // namespace sweep_export_test
}  // namespace pv::test
