// Material panel: m_a, m_d, m_s, the exponent a and m_e of one object, and presets.
#include <string>

#include <imgui.h>

#include "ui/material_presets.hpp"
#include "ui/panels.hpp"
#include "ui/widgets.hpp"

namespace pv::ui {

static void object_selector(const Scene& scene, UiState& ui) {
  if (ui.object >= int(scene.objects.size())) ui.object = 0;
  const std::string current = scene.objects[std::size_t(ui.object)].name;
  if (!ImGui::BeginCombo("object", current.empty() ? "(unnamed)" : current.c_str())) return;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const std::string label = scene.objects[i].name + "##" + std::to_string(i);
    if (ImGui::Selectable(label.c_str(), int(i) == ui.object)) ui.object = int(i);
  }
  ImGui::EndCombo();
}

static void preset_selector(PhongMaterial& m, UiState& ui) {
  if (!ImGui::BeginCombo("preset", "choose...")) return;
  for (const MaterialPreset& p : material_presets()) {
    if (ImGui::Selectable(p.name)) {
      const rgb emission = m.emission;  // presets set the reflectances only
      m = p.material;
      m.emission = emission;
      ui.scene_changed = true;
    }
  }
  ImGui::EndCombo();
}

// A widget group whose hovering names the sweep that key S exports.
template <class Widget>
static bool sweepable(UiState& ui, const std::string& vary, Widget widget) {
  ImGui::BeginGroup();
  const bool changed = widget();
  ImGui::EndGroup();
  if (ImGui::IsItemHovered()) ui.sweep_hover = vary;
  return changed;
}

void material_panel(Scene& scene, UiState& ui) {
  if (scene.objects.empty()) {
    ImGui::TextDisabled("no objects");
    return;
  }
  object_selector(scene, ui);
  PhongMaterial& m = scene.objects[std::size_t(ui.object)].material;
  preset_selector(m, ui);
  bool changed = false;
  const std::string key = "objects[" + std::to_string(ui.object) + "].material.";
  changed |=
      sweepable(ui, key + "ambient=0:1:5", [&] { return colour_with_grey("m_a (ambient)", m.ambient); });
  changed |=
      sweepable(ui, key + "diffuse=0:1:5", [&] { return colour_with_grey("m_d (diffuse)", m.diffuse); });
  changed |=
      sweepable(ui, key + "specular=0:1:5", [&] { return colour_with_grey("m_s (specular)", m.specular); });
  changed |= sweepable(ui, key + "shininess=1:1000:5:log",
                       [&] { return exponent_slider("a (shininess exponent)", m.shininess); });
  changed |= colour_with_grey("m_e (emission)", m.emission);
  ImGui::TextDisabled("key S over a parameter: save its sweep sheet");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("writes %s: one tile per value", ui.sweep_path.c_str());
  if (changed) ui.scene_changed = true;
}

}  // namespace pv::ui
