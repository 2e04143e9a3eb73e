// The help overlay (? or F1) lists every key and mouse action of the viewer guide's
// table; Ctrl+S saves and Ctrl+O goes to the open field, but not while a text
// field has the keyboard; single-letter shortcuts ignore Ctrl.
#include <imgui_internal.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "gui_fixture.hpp"
#include "ui/help_overlay.hpp"

namespace pv::test {
namespace help_keys_test {
namespace {

bool window_shown(const char* name) {
  ImGuiWindow* w = ImGui::FindWindowByName(name);
  return w && w->Active;
}

class HelpKeysTest : public GuiTest {
 protected:
  void press(int key, bool ctrl = false) {
    ImGuiIO& io = ImGui::GetIO();
    io.KeyCtrl = ctrl;
    io.KeysDown[key] = true;
    frame(-1, -1, false);
    io.KeysDown[key] = false;
    io.KeyCtrl = false;
    frame(-1, -1, false);
  }
  void type(char c) {
    ImGui::GetIO().AddInputCharacter(c);
    frame(-1, -1, false);
    frame(-1, -1, false);
  }
};

TEST_F(HelpKeysTest, QuestionMarkAndF1ToggleTheHelp) {
  EXPECT_FALSE(window_shown("Help: keys and mouse"));
  type('?');
  EXPECT_TRUE(core_->ui().show_help);
  frame(-1, -1, false);
  EXPECT_TRUE(window_shown("Help: keys and mouse"));
  type('?');
  EXPECT_FALSE(core_->ui().show_help);
  press(290);  // GLFW_KEY_F1
  EXPECT_TRUE(core_->ui().show_help);
  press(290);
  EXPECT_FALSE(core_->ui().show_help);
}

// Every input in the viewer guide's "Mouse and keys" table is in the overlay's list.
TEST_F(HelpKeysTest, HelpListsEveryInputOfTheViewerGuide) {
  std::ifstream in(std::filesystem::path(PV_ASSETS).parent_path() / "docs" / "guide" / "viewer.md");
  ASSERT_TRUE(in) << "docs/guide/viewer.md not found";
  std::string line;
  bool in_table = false;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.rfind("| Input | Action |", 0) == 0) {
      in_table = true;
      continue;
    }
    if (!in_table) continue;
    if (line.rfind("|---", 0) == 0) continue;
    if (line.rfind("| ", 0) != 0) break;
    const std::string input = line.substr(2, line.find(" |", 2) - 2);
    bool found = false;
    for (const ui::InputHelp& h : ui::input_help()) found = found || input == h.input;
    EXPECT_TRUE(found) << "the help overlay does not list '" << input << "'";
    ++rows;
  }
  EXPECT_GE(rows, 10) << "the viewer guide's key table was not found or is short";
  EXPECT_EQ(std::size_t(rows), ui::input_help().size())
      << "the overlay lists inputs the viewer guide does not";
}

TEST_F(HelpKeysTest, CtrlSSavesTheScene) {
  std::filesystem::create_directories(PV_TEST_OUT);
  const std::string path = (std::filesystem::path(PV_TEST_OUT) / "ctrl_s_scene.json").string();
  std::filesystem::remove(path);
  core_->ui().scene_path = path;
  press('S', true);
  EXPECT_TRUE(std::filesystem::exists(path)) << core_->ui().save_message;
  EXPECT_EQ(core_->ui().save_message, "saved " + path);
}

TEST_F(HelpKeysTest, CtrlFIsNotF) {
  const Camera before = core_->camera().camera();
  core_->camera().orbit(0.5, 0.2);
  const glm::dvec3 orbited = core_->camera().camera().eye;
  press('F', true);
  EXPECT_EQ(core_->camera().camera().eye, orbited) << "Ctrl+F framed as F does";
  press('F');
  EXPECT_NE(core_->camera().camera().eye, orbited) << "F alone frames";
  (void)before;
}

TEST_F(HelpKeysTest, CtrlOFocusesTheOpenFieldAndThenCtrlSDoesNothing) {
  press('O', true);
  frame(-1, -1, false);
  EXPECT_TRUE(ImGui::GetIO().WantTextInput) << "the path field should have the keyboard";
  std::filesystem::create_directories(PV_TEST_OUT);
  const std::string path = (std::filesystem::path(PV_TEST_OUT) / "ctrl_s_typing.json").string();
  std::filesystem::remove(path);
  core_->ui().scene_path = path;
  press('S', true);
  EXPECT_FALSE(std::filesystem::exists(path)) << "Ctrl+S saved while a text field had the keyboard";
}

}  // namespace
}  // namespace help_keys_test
}  // namespace pv::test
