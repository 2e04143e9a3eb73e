// File panel: open a scene or mesh (path field, recent files), save the scene, screenshots.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/file_browser.hpp"
#include "ui/panels.hpp"

namespace pv::ui {

static void open_section(UiState& ui) {
  if (ui.open_focus_request) {  // Ctrl+O: the keyboard goes to the path field
    ImGui::SetKeyboardFocusHere();
    ui.open_focus_request = false;
  }
  const bool enter = ImGui::InputText("path##open", &ui.open_path, ImGuiInputTextFlags_EnterReturnsTrue);
  if (enter && !ui.open_path.empty()) ui.open_request = ui.open_path;  // Enter opens, like the button
  ImGui::SameLine();
  if (ImGui::Button("open") && !ui.open_path.empty()) ui.open_request = ui.open_path;
  if (!ui.recent.empty() && ImGui::BeginCombo("recent", "recent files...")) {
    for (const auto& r : ui.recent)
      if (ImGui::Selectable(r.c_str())) ui.open_request = ui.open_path = r;
    ImGui::EndCombo();
  }
  ImGui::TextDisabled("or drop a .json / .obj / .ply / .stl / .off onto the window");
  if (ImGui::TreeNodeEx("browse", ImGuiTreeNodeFlags_DefaultOpen)) {
    file_browser(ui);
    ImGui::TreePop();
  }
  if (!ui.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", ui.error.c_str());
    ImGui::PopStyleColor();
    if (ImGui::SmallButton("dismiss")) ui.error.clear();
  }
}

static void save_section(UiState& ui) {
  const bool save_enter =
      ImGui::InputText("scene file", &ui.scene_path, ImGuiInputTextFlags_EnterReturnsTrue);
  if (ImGui::Button("save scene") || save_enter) ui.save_scene_request = true;
  ImGui::InputText("PNG file", &ui.screenshot_path);
  if (ImGui::Button("screenshot with UI")) {
    ui.screenshot_request = true;
    ui.screenshot_with_ui = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("without UI")) {
    ui.screenshot_request = true;
    ui.screenshot_with_ui = false;
  }
  if (!ui.save_message.empty()) ImGui::TextWrapped("%s", ui.save_message.c_str());
}

void file_panel(UiState& ui) {
  open_section(ui);
  ImGui::Separator();
  save_section(ui);
}

}  // namespace pv::ui
