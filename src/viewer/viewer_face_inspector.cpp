// The viewer's face inspector: the probed face's normal construction (panel in
// ui/face_panel.cpp), drawn on the face when asked, with A, B, C labelled.
#include <imgui.h>

#include "render/normal_construction.hpp"
#include "ui/panels.hpp"
#include "viewer/viewer_core.hpp"

namespace pv {

std::optional<std::array<std::size_t, 2>> ViewerCore::inspected_face() const {
  if (!probe_ || !probe_->result.hit) return std::nullopt;
  const SurfaceHit& h = *probe_->result.hit;
  if (h.object >= scene_.objects.size() || h.face >= scene_.objects[h.object].mesh.face_count())
    return std::nullopt;
  return std::array<std::size_t, 2>{h.object, h.face};
}

void ViewerCore::face_panel() { ui::face_normal_panel(scene_, inspected_face(), ui_); }

void ViewerCore::append_face_construction(std::vector<OverlayVertex>& lines) {
  const auto f = inspected_face();
  if (!f || !ui_.show_construction) return;
  std::vector<glm::dvec3> pts;
  scene_.objects[(*f)[0]].mesh.face_points((*f)[1], pts);
  const double size = 0.3 * renderer_->scene_radius();
  append_normal_construction(lines, pts, explain_normal(pts), size, renderer_->origin());
}

void ViewerCore::face_labels(float win_w, float win_h) {
  const auto f = inspected_face();
  if (!f || !ui_.show_construction) return;
  std::vector<glm::dvec3> pts;
  scene_.objects[(*f)[0]].mesh.face_points((*f)[1], pts);
  if (pts.size() < 3) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();  // under the panels
  const char* names[3] = {"A", "B", "C"};
  for (int i = 0; i < 3; ++i) {
    const glm::vec3 p(pts[i] - renderer_->origin());
    const glm::vec4 clip = renderer_->view_projection() * glm::vec4(p, 1.0f);
    if (clip.w <= 0.0f) continue;
    const ImVec2 s((clip.x / clip.w * 0.5f + 0.5f) * win_w, (0.5f - clip.y / clip.w * 0.5f) * win_h);
    dl->AddText(ImVec2(s.x + 3, s.y - 16), IM_COL32(255, 255, 255, 255), names[i]);
  }
}

}  // namespace pv
