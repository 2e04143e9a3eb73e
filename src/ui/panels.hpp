// The viewer's ImGui panels. Each edits the scene or the UI state and sets
// ui.scene_changed / ui.geometry_changed; none makes a GL call.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "render/frame_stats.hpp"
#include "scene/scene.hpp"
#include "ui/ui_state.hpp"

namespace pv::ui {

void material_panel(Scene& scene, UiState& ui);
void light_panel(Scene& scene, UiState& ui, double scene_radius);
void terms_panel(Scene& scene, UiState& ui);  // terms, views, shading frequency
void normals_panel(Scene& scene, UiState& ui);

struct StatsView {
  const RenderStats* stats = nullptr;
  std::string backend, gl_description;
  int width = 0, height = 0;  // framebuffer pixels
};
void stats_panel(const StatsView& view, UiState& ui);
void file_panel(UiState& ui);  // open (path + recent), save scene, screenshot

// The face inspector (face_panel.cpp): the lecture's steps for face {object,
// face}, or a hint when none is probed. The lines it shows, also kept in ui.face_lines:
std::vector<std::string> face_normal_lines(const Scene& scene, std::size_t object, std::size_t face);
void face_normal_panel(const Scene& scene, std::optional<std::array<std::size_t, 2>> face, UiState& ui);

}  // namespace pv::ui
