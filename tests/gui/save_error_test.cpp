// File > Save and screenshots that cannot be written say why, with the
// system's reason (docs/contract.md, Command line: outputs).
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "gui_fixture.hpp"

namespace pv::test {
namespace save_error_test {
namespace {

TEST_F(GuiTest, SaveIntoAMissingFolderGivesTheReason) {
  const std::string path = (std::filesystem::path(PV_TEST_OUT) / "no_such_folder" / "scene.json").string();
  core_->ui().scene_path = path;
  core_->ui().save_scene_request = true;
  frame(-1, -1, false);
  const std::string& msg = core_->ui().save_message;
  EXPECT_NE(msg.find("could not save"), std::string::npos) << msg;
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find(std::strerror(ENOENT)), std::string::npos) << msg;
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST_F(GuiTest, ScreenshotIntoAMissingFolderGivesTheReason) {
  const std::string path = (std::filesystem::path(PV_TEST_OUT) / "no_such_folder" / "shot.png").string();
  core_->ui().screenshot_path = path;
  core_->ui().screenshot_request = true;
  frame(-1, -1, false);
  const std::string& msg = core_->ui().save_message;
  EXPECT_NE(msg.find("could not write the screenshot"), std::string::npos) << msg;
  EXPECT_NE(msg.find(std::strerror(ENOENT)), std::string::npos) << msg;
}

TEST_F(GuiTest, SaveThatWorksSaysSo) {
  std::filesystem::create_directories(PV_TEST_OUT);
  const std::string path = (std::filesystem::path(PV_TEST_OUT) / "saved_scene.json").string();
  std::filesystem::remove(path);
  core_->ui().scene_path = path;
  core_->ui().save_scene_request = true;
  frame(-1, -1, false);
  EXPECT_EQ(core_->ui().save_message, "saved " + path);
  EXPECT_TRUE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace save_error_test
}  // namespace pv::test
