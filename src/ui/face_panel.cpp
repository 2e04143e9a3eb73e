// The face inspector: the lecture's construction of the probed face's normal,
// step by step with its numbers, beside Newell's normal (what phongview uses).
#include <algorithm>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "geometry/normal_explain.hpp"
#include "ui/panels.hpp"

namespace pv::ui {
namespace {

std::string v3(const glm::dvec3& v) {
  char b[128];
  std::snprintf(b, sizeof b, "(%.6g, %.6g, %.6g)", v.x + 0.0, v.y + 0.0, v.z + 0.0);
  return b;
}

}  // namespace

std::vector<std::string> face_normal_lines(const Scene& scene, std::size_t object, std::size_t face) {
  std::vector<std::string> out;
  if (object >= scene.objects.size() || face >= scene.objects[object].mesh.face_count()) return out;
  const PolygonMesh& mesh = scene.objects[object].mesh;
  std::vector<glm::dvec3> pts;
  mesh.face_points(face, pts);
  const NormalExplanation e = explain_normal(pts);
  const auto idx = mesh.face(face);
  out.push_back("object " + std::to_string(object) + " \"" + scene.objects[object].name + "\", face " +
                std::to_string(face) + ", " + std::to_string(e.points) + " vertices");
  if (e.points >= 3) {
    out.push_back("1. triangle ABC: the first three vertices " + std::to_string(idx[0]) + ", " +
                  std::to_string(idx[1]) + ", " + std::to_string(idx[2]));
    out.push_back("A = " + v3(e.a) + "  B = " + v3(e.b) + "  C = " + v3(e.c));
    out.push_back("2. a = BA = A - B = " + v3(e.ba));
    out.push_back("   b = BC = C - B = " + v3(e.bc));
    for (int k = 0; k < 3; ++k) out.push_back(determinant_row(e, k));
    const bool both = e.triangle_defined && e.newell_defined;
    const char* mark = "   <- agrees with the winding";
    out.push_back("BA x BC = " + v3(e.ba_x_bc) + (both && e.agrees_with_winding ? mark : ""));
    out.push_back("BC x BA = " + v3(e.bc_x_ba) + (both && !e.agrees_with_winding ? mark : ""));
    char len[64];
    std::snprintf(len, sizeof len, "length |BA x BC| = %.6g", e.length);
    out.push_back(len);
    if (e.triangle_defined) out.push_back("unit = BA x BC / length = " + v3(e.unit));
  }
  if (e.newell_defined) out.push_back("Newell's normal (phongview uses it) = " + v3(e.newell));
  if (e.triangle_defined && e.newell_defined) {
    char ang[96];
    std::snprintf(ang, sizeof ang, "angle(BC x BA, Newell's) = %.6g rad (%.2f deg)", e.angle_rad,
                  e.angle_rad * 57.29577951308232);
    out.push_back(ang);
  }
  out.push_back("3. the normal applies to every vertex of the polygon (one flat normal)");
  out.push_back(std::string("verdict: ") + explain_verdict_name(e.verdict) + ". " + e.reason);
  return out;
}

void face_normal_panel(const Scene& scene, std::optional<std::array<std::size_t, 2>> face, UiState& ui) {
  const ImGuiIO& io = ImGui::GetIO();
  // Kept at the bottom-right corner as it grows (the probe's panel is above it); collapsible.
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 8, io.DisplaySize.y - 8), ImGuiCond_Always, ImVec2(1, 1));
  ImGui::SetNextWindowSize(ImVec2(std::min(520.0f, io.DisplaySize.x * 0.45f), 0.0f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  ui.face_lines = face ? face_normal_lines(scene, (*face)[0], (*face)[1]) : std::vector<std::string>{};
  if (!ImGui::Begin("Face normal: the lecture's steps")) {
    ImGui::End();
    return;
  }
  ImGui::PushTextWrapPos(0.0f);
  if (ImGui::Checkbox("draw BA, BC and the right-hand rule", &ui.show_construction)) ui.scene_changed = true;
  if (ui.face_lines.empty()) ImGui::TextWrapped("Click a face (the probe's face is inspected).");
  for (const auto& line : ui.face_lines) ImGui::TextUnformatted(line.c_str());
  ImGui::PopTextWrapPos();
  ImGui::End();
}

}  // namespace pv::ui
