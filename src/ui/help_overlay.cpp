// The help overlay: one table of inputs, the same list docs/guide/viewer.md gives.
#include "ui/help_overlay.hpp"

#include <imgui.h>

namespace pv::ui {

namespace {

constexpr InputHelp kHelp[] = {
    {"Left drag", "orbit around the target (about the framed centre after F)"},
    {"Middle drag, or Shift + left drag", "pan"},
    {"Wheel", "zoom towards the point under the cursor"},
    {"Left click (no drag)", "probe point O under the cursor; the probe then follows O"},
    {"Left drag on a light's marker", "move that point or spot light in the plane facing the camera"},
    {"F", "frame the scene beside the left panel"},
    {"R", "reset to the scene's camera"},
    {"H", "hide / show the UI"},
    {"? or F1", "show / hide this help"},
    {"S, over m_a, m_d, m_s or a", "export that parameter's sweep sheet"},
    {"Ctrl+O", "open the File panel, the keyboard in its path field"},
    {"Ctrl+S", "save the scene to the File panel's path"},
    {"Enter, in a path field", "open or save that path"},
    {"Drop a file on the window", "open it"},
};

}  // namespace

std::span<const InputHelp> input_help() { return kHelp; }

void help_overlay(bool& open) {
  if (!open) return;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.95f);
  if (ImGui::Begin(
          "Help: keys and mouse", &open,
          ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove)) {
    ImGui::TextDisabled("Keys work while no text field has the keyboard; Ctrl chords too.");
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
      ImGui::TableSetupColumn("input");
      ImGui::TableSetupColumn("action");
      ImGui::TableHeadersRow();
      for (const InputHelp& h : kHelp) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(h.input);
        ImGui::TableSetColumnIndex(1);
        ImGui::TextUnformatted(h.action);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace pv::ui
