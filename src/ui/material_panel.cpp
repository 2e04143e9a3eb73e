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

void material_panel(Scene& scene, UiState& ui) {
  if (scene.objects.empty()) {
    ImGui::TextDisabled("no objects");
    return;
  }
  object_selector(scene, ui);
  PhongMaterial& m = scene.objects[std::size_t(ui.object)].material;
  preset_selector(m, ui);
  bool changed = false;
  changed |= colour_with_grey("m_a (ambient)", m.ambient);
  changed |= colour_with_grey("m_d (diffuse)", m.diffuse);
  changed |= colour_with_grey("m_s (specular)", m.specular);
  changed |= exponent_slider("a (shininess exponent)", m.shininess);
  changed |= colour_with_grey("m_e (emission)", m.emission);
  if (changed) ui.scene_changed = true;
}

}  // namespace pv::ui
