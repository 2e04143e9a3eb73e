// Terms panel: I_a / I_d / I_s switches, one-term and false-colour views,
// the saturation view, the ungated-specular teaching toggle, shading frequency.
#include <string>

#include <imgui.h>

#include "ui/panels.hpp"
#include "ui/widgets.hpp"

namespace pv::ui {

static bool term_switches(UiState& ui) {
  bool changed = false;
  changed |= ImGui::Checkbox("I_a (ambient) = m_a*l_a", &ui.terms.ambient);
  note_item("I_a");
  changed |= ImGui::Checkbox("I_d (diffuse) = m_d*l_d*cos(N,L)", &ui.terms.diffuse);
  note_item("I_d");
  changed |= ImGui::Checkbox("I_s (specular) = m_s*l_s*cos^a(V,R)", &ui.terms.specular);
  note_item("I_s");
  int solo = int(ui.solo);
  ImGui::TextUnformatted("show one term");
  changed |= ImGui::RadioButton("all", &solo, 0);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("I_a", &solo, 1);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("I_d", &solo, 2);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("I_s", &solo, 3);
  ui.solo = SoloTerm(solo);
  changed |= ImGui::Checkbox("ungated specular (teaching)", &ui.terms.ungated_specular);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Drops the cos(N,L) > 0 gate many shaders forget: a highlight appears on the unlit side.");
  return changed;
}

static bool view_selector(const Scene& scene, UiState& ui) {
  static const char* kViews[] = {"lit image",
                                 "false colour: cos(N,L)",
                                 "false colour: cos(V,R) (Blinn: cos(N,H))",
                                 "false colour: cos^a(V,R) (Blinn: cos^a(N,H))",
                                 "saturation (I > 1 marked)",
                                 "shadow: lit yellow / shadowed blue / facing away grey"};
  int v = int(ui.view);
  bool changed = ImGui::Combo("view", &v, kViews, IM_ARRAYSIZE(kViews));
  ui.view = ViewMode(v);
  if (ui.view != ViewMode::Lit && ui.view != ViewMode::Saturation && scene.lights.size() > 1) {
    changed |= ImGui::SliderInt("of light", &ui.view_light, 0, int(scene.lights.size()) - 1);
  }
  return changed;
}

static bool shading_selector(Scene& scene) {
  int s = int(scene.render.shading);
  ImGui::TextUnformatted("shading frequency");
  bool changed = ImGui::RadioButton("per fragment (Phong)", &s, int(ShadingFrequency::Fragment));
  changed |= ImGui::RadioButton("per vertex (Gouraud)", &s, int(ShadingFrequency::Vertex));
  changed |= ImGui::RadioButton("per face (at the centroid)", &s, int(ShadingFrequency::Face));
  scene.render.shading = ShadingFrequency(s);
  changed |= ImGui::Checkbox("two-sided (flip N towards the viewer)", &scene.render.two_sided);
  return changed;
}

// render.shadow_method and render.shadow_map: the method, the map's size and its filter.
static bool shadow_settings(Scene& scene) {
  RenderSettings& r = scene.render;
  static const char* kMethods[] = {"exact (shadow volumes)", "map (shadow maps)", "auto (by triangle count)"};
  int method = int(r.shadow_method);
  bool changed = ImGui::Combo("shadow method", &method, kMethods, IM_ARRAYSIZE(kMethods));
  note_item("shadow method");
  r.shadow_method = ShadowMethod(method);
  static const char* kSizes[] = {"256", "512", "1024", "2048", "4096", "8192"};
  int size = 0;
  while (size < 5 && (256 << size) < r.shadow_map_size) ++size;
  if (ImGui::Combo("shadow map size", &size, kSizes, IM_ARRAYSIZE(kSizes))) {
    r.shadow_map_size = 256 << size;
    changed = true;
  }
  note_item("shadow map size");
  static const char* kPcf[] = {"off", "3 x 3", "5 x 5"};
  int pcf = (r.shadow_map_pcf - 1) / 2;
  if (ImGui::Combo("shadow map PCF", &pcf, kPcf, IM_ARRAYSIZE(kPcf))) {
    r.shadow_map_pcf = 2 * pcf + 1;
    changed = true;
  }
  note_item("shadow map pcf");
  return changed;
}

// Phong's R.V or Blinn's N.H, and the scene ambient g_a (docs/contract.md, Light casters and shadows).
static bool model_selector(Scene& scene) {
  int model = int(scene.render.specular_model);
  ImGui::TextUnformatted("specular model");
  bool changed = ImGui::RadioButton("Phong: cos^a(V,R)", &model, int(SpecularModel::Phong));
  note_item("phong");
  ImGui::SameLine();
  changed |= ImGui::RadioButton("Blinn: cos^a(N,H)", &model, int(SpecularModel::Blinn));
  note_item("blinn");
  // docs/contract.md, Light casters and shadows: vis, by stencil shadow volumes or shadow maps.
  ImGui::SameLine();
  changed |= ImGui::Checkbox("shadows", &scene.render.shadows);
  note_item("shadows");
  scene.render.specular_model = SpecularModel(model);
  if (scene.render.shadows) changed |= shadow_settings(scene);
  changed |= colour_with_grey("g_a (scene ambient)", scene.ambient);
  return changed;
}

// Background, multisampling and the field of view (saved with the scene).
static bool display_settings(Scene& scene) {
  bool changed = colour_with_grey("background", scene.background);
  static const char* kMsaa[] = {"off", "2x", "4x", "8x"};
  static const int kSamples[] = {0, 2, 4, 8};
  int m = 0;
  for (int i = 0; i < 4; ++i)
    if (scene.render.msaa_samples == kSamples[i]) m = i;
  if (ImGui::Combo("MSAA", &m, kMsaa, IM_ARRAYSIZE(kMsaa))) {
    scene.render.msaa_samples = kSamples[m];
    changed = true;
  }
  float fov = float(scene.camera.fov_y_deg);
  if (ImGui::SliderFloat("field of view (deg)", &fov, 5.0f, 120.0f, "%.1f")) {
    scene.camera.fov_y_deg = double(fov);
    changed = true;
  }
  return changed;
}

void terms_panel(Scene& scene, UiState& ui) {
  bool changed = term_switches(ui);
  changed |= model_selector(scene);
  changed |= view_selector(scene, ui);
  ImGui::Separator();
  changed |= shading_selector(scene);
  ImGui::Separator();
  changed |= display_settings(scene);
  if (changed) ui.scene_changed = true;
}

}  // namespace pv::ui
