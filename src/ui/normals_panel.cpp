// Normals panel: the overlay switch and length, orientation report, re-orient.
#include <string>

#include <imgui.h>

#include "geometry/orientation.hpp"
#include "ui/panels.hpp"

namespace pv::ui {

static void reorient_all(Scene& scene, UiState& ui) {
  std::size_t flipped = 0, non_orientable = 0;
  for (auto& o : scene.objects) {
    const ReorientResult r = reorient_components(o.mesh, OrientPolicy::Outward);
    flipped += r.flipped_faces;
    non_orientable += r.non_orientable_components;
  }
  ui.normals_message = "flipped " + std::to_string(flipped) + " faces";
  if (non_orientable > 0)
    ui.normals_message += ", " + std::to_string(non_orientable) + " non-orientable components left";
  ui.geometry_changed = ui.scene_changed = true;
}

void normals_panel(Scene& scene, UiState& ui) {
  bool changed = ImGui::Checkbox("show normals", &scene.render.show_normals);
  float len = float(scene.render.normals_length);
  if (ImGui::SliderFloat("length (x scene radius)", &len, 0.001f, 1.0f, "%.3f",
                         ImGuiSliderFlags_Logarithmic)) {
    scene.render.normals_length = double(len);
    changed = true;
  }
  changed |=
      ImGui::Checkbox("also at every vertex (the lecture's step 3)", &scene.render.normals_at_vertices);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Each polygon's one normal drawn at each of its vertices: cyan front, orange back.");
  changed |= ImGui::Checkbox("show polygon edges", &scene.render.show_edges);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("and diagonals", &scene.render.edges_diagonals);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The triangulation's diagonals (light blue), drawn for the GPU only.");
  ImGui::TextDisabled("green: front to the camera, red: back;");
  ImGui::TextDisabled("yellow tick: degenerate; magenta: inconsistent winding");
  if (ImGui::Button("re-orient consistently")) reorient_all(scene, ui);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Flips faces so neighbours traverse shared edges in opposite directions (closed parts outward).");
  if (!ui.normals_message.empty()) ImGui::TextWrapped("%s", ui.normals_message.c_str());
  if (changed) ui.scene_changed = true;
}

}  // namespace pv::ui
