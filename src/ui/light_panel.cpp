// Light panel: l_a, l_d, l_s, the type, position or direction, cone and
// attenuation of each light; add and remove.
#include <algorithm>
#include <string>

#include <glm/geometric.hpp>

#include <imgui.h>

#include "ui/panels.hpp"
#include "ui/widgets.hpp"

namespace pv::ui {

// Type, direction, cone and attenuation (docs/contract.md, Light casters and shadows).
static bool caster_controls(PhongLight& l) {
  int type = int(l.type);
  bool changed = false;
  for (LightType t : {LightType::Point, LightType::Directional, LightType::Spot}) {
    if (t != LightType::Point) ImGui::SameLine();
    changed |= ImGui::RadioButton(light_type_name(t), &type, int(t));
    note_item(std::string("light type/") + light_type_name(t));
  }
  l.type = LightType(type);
  if (l.type != LightType::Point) {
    glm::dvec3 d = l.direction;
    if (position_drag("direction (the way it travels)", d, 0.01f) && glm::length(d) > 1e-9) {
      l.direction = d;  // never zero: the contract needs a direction
      changed = true;
    }
  }
  if (l.type == LightType::Spot) {
    float cutoff = float(l.cutoff_deg), e = float(l.spot_exponent);
    if (ImGui::SliderFloat("cutoff (cone half-angle, deg)", &cutoff, 0.1f, 90.0f, "%.1f")) {
      l.cutoff_deg = std::clamp(double(cutoff), 0.1, 90.0);
      changed = true;
    }
    if (ImGui::SliderFloat("e (spot exponent)", &e, 0.0f, 128.0f, "%.2f", ImGuiSliderFlags_Logarithmic)) {
      l.spot_exponent = std::max(0.0, double(e));
      changed = true;
    }
  }
  if (l.type != LightType::Directional) {
    float k[3] = {float(l.attenuation.x), float(l.attenuation.y), float(l.attenuation.z)};
    if (ImGui::DragFloat3("k_c, k_l, k_q (attenuation)", k, 0.005f, 0.0f, 100.0f, "%.3f")) {
      const glm::dvec3 v(std::max(0.0f, k[0]), std::max(0.0f, k[1]), std::max(0.0f, k[2]));
      if (v != glm::dvec3(0.0)) l.attenuation = v;  // not all 0: att = 1/(k_c + k_l d + k_q d^2)
      changed = true;
    }
    note_item("attenuation");
  }
  return changed;
}

static bool one_light(PhongLight& l, double scene_radius) {
  bool changed = caster_controls(l);
  if (l.type != LightType::Directional)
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
