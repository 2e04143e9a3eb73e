// The viewer takes the view and term switches from the scene file and saves
// them back; the display settings (background, MSAA, field of view) are the
// scene's and the camera's.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gui_fixture.hpp"

namespace pv::test {
namespace scene_view_gui_test {
namespace {

TEST_F(GuiTest, OpenTakesTheViewAndSaveKeepsIt) {
  const std::string scene = write_out_file(
      "view_scene.json",
      R"({"objects": [{"polygons": [[[-1,-1,0],[1,-1,0],[1,1,0],[-1,1,0]]]}], "lights": [{}, {}],
          "render": {"view": "cos_vr", "view_light": 1, "terms": {"specular": false}}})");
  ASSERT_TRUE(core_->open(scene)) << core_->ui().error;
  frame(-1, -1, false);
  EXPECT_EQ(core_->ui().view, ViewMode::CosVR);
  EXPECT_EQ(core_->ui().view_light, 1);
  EXPECT_FALSE(core_->ui().terms.specular);
  EXPECT_TRUE(core_->ui().terms.diffuse);
  core_->ui().view = ViewMode::Saturation;
  core_->ui().terms.ambient = false;
  const std::string saved = (std::filesystem::path(PV_TEST_OUT) / "view_saved.json").string();
  core_->ui().scene_path = saved;
  core_->ui().save_scene_request = true;
  frame(-1, -1, false);
  std::stringstream text;
  text << std::ifstream(saved).rdbuf();
  EXPECT_NE(text.str().find("\"view\": \"saturation\""), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("\"view_light\": 1"), std::string::npos) << text.str();
  ASSERT_TRUE(core_->open(saved)) << core_->ui().error;
  frame(-1, -1, false);
  EXPECT_EQ(core_->ui().view, ViewMode::Saturation);
  EXPECT_FALSE(core_->ui().terms.ambient);
  EXPECT_FALSE(core_->ui().terms.specular);
}

TEST_F(GuiTest, FieldOfViewFromThePanelReachesTheCamera) {
  core_->scene().camera.fov_y_deg = 30.0;  // as the panel's slider writes it
  frame(-1, -1, false);
  EXPECT_EQ(core_->camera().camera().fov_y_deg, 30.0);
  EXPECT_EQ(core_->scene().camera.fov_y_deg, 30.0);
}

TEST_F(GuiTest, BackgroundFromTheSceneIsDrawn) {
  core_->scene().background = rgb(0.2, 0.4, 0.6);
  core_->ui().scene_changed = true;
  frame(-1, -1, false);
  // A corner pixel beside the panel and outside the quad: round(255 c) = (51, 102, 153).
  EXPECT_EQ(pixel(kW - 2, kH - 2), (std::array<int, 3>{51, 102, 153}));
}

}  // namespace
}  // namespace scene_view_gui_test
}  // namespace pv::test
