// Light panel: l_a, l_d, l_s and the position of each light; add and remove.
#include <string>

#include <imgui.h>

#include "ui/panels.hpp"
#include "ui/widgets.hpp"

namespace pv::ui {

static bool one_light(PhongLight& l, double scene_radius) {
  bool changed = false;
  changed |= position_drag("P (position)", l.position, float(scene_radius * 0.01));
  changed |= colour_with_grey("l_a (ambient)", l.ambient);
  changed |= colour_with_grey("l_d (diffuse)", l.diffuse, 2.0f);
  changed |= colour_with_grey("l_s (specular)", l.specular, 2.0f);
  return changed;
}

void light_panel(Scene& scene, UiState& ui, double scene_radius) {
  int remove = -1;
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    ImGui::PushID(int(i));
    const std::string title = "light " + std::to_string(i);
    if (ImGui::TreeNodeEx(title.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
      if (one_light(scene.lights[i], scene_radius)) ui.scene_changed = true;
      if (ImGui::SmallButton("remove")) remove = int(i);
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (remove >= 0) {
    scene.lights.erase(scene.lights.begin() + remove);
    if (ui.view_light >= int(scene.lights.size())) ui.view_light = 0;
    ui.scene_changed = true;
  }
  ImGui::BeginDisabled(scene.lights.size() >= kMaxLights);
  if (ImGui::Button("add light")) {
    PhongLight l;  // the documented default light, placed above and in front of the scene
    const Bounds b = scene_bounds(scene);
    l.position = b.centre() + glm::dvec3(-1.5, 2.0, 3.0) * scene_radius;
    scene.lights.push_back(l);
    ui.scene_changed = true;
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::TextDisabled("%zu of at most %zu", scene.lights.size(), kMaxLights);
}

}  // namespace pv::ui
