// The viewer's ImGui panels. Each edits the scene or the UI state and sets
// ui.scene_changed / ui.geometry_changed; none makes a GL call.
#pragma once
#include <string>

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

}  // namespace pv::ui
