// Stats panel: frame-time plot, faces and triangles, shader variant, depth precision, skipped effects, GL.
#include <algorithm>

#include <imgui.h>

#include "ui/panels.hpp"

namespace pv::ui {

void stats_panel(const StatsView& view, UiState& ui) {
  const auto& h = ui.frame_ms;
  const float last = h[std::size_t((ui.frame_ms_next + int(h.size()) - 1) % int(h.size()))];
  const float top = std::max(1.0f, *std::max_element(h.begin(), h.end()));
  // An explicit width: -1 resolves against a content width that a newly
  // opened header may not have yet, which drew the plot 1 pixel wide.
  const float plot_w = std::max(ImGui::GetContentRegionAvail().x, 240.0f);
  ImGui::PlotLines("##frame_ms", h.data(), int(h.size()), ui.frame_ms_next, "frame ms (drawn frames only)",
                   0.0f, top * 1.2f, ImVec2(plot_w, 50));
  ImGui::Text("last frame %.2f ms, %dx%d px", double(last), view.width, view.height);
  if (!view.stats) return;
  const RenderStats& s = *view.stats;
  ImGui::Text("faces %zu, triangles %zu, lights %d", s.faces, s.triangles, s.effects.light_count);
  ImGui::TextWrapped("variant: %s", s.variant.c_str());
  ImGui::Text("programs compiled: %d", s.programs_compiled);
  ImGui::TextWrapped("back-face culling: %s (%s)", s.effects.cull_back_faces ? "on" : "off",
                     s.effects.cull_reason.c_str());
  ImGui::TextWrapped("depth: %s", depth_summary(s.depth).c_str());
  for (std::size_t i = 0; i < s.effects.shadow_passes.size(); ++i) {
    const ShadowPassDecision& d = s.effects.shadow_passes[i];
    ImGui::TextWrapped("light %zu: %s", i, describe_shadow_pass(d).c_str());
    if (d.simulate) ImGui::TextWrapped("  method: %s", describe_shadow_method(d).c_str());
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.7f, 0.2f, 1.0f));
  for (const auto& w : s.depth.warnings) ImGui::TextWrapped("warning: %s", w.c_str());
  ImGui::PopStyleColor();
  if (s.effects.skipped.empty()) ImGui::TextDisabled("nothing skipped");
  for (const auto& k : s.effects.skipped)
    ImGui::TextWrapped("skipped %s: %s", k.effect.c_str(), k.reason.c_str());
  ImGui::TextWrapped("backend %s; %s", view.backend.c_str(), view.gl_description.c_str());
  // The error of the current shading frequency against the CPU reference (double), on request.
  if (ImGui::Button("compare with the reference renderer")) ui.reference_request = true;
  if (!ui.reference_report.empty()) ImGui::TextWrapped("%s", ui.reference_report.c_str());
}

}  // namespace pv::ui
