// The false-colour legend: a bar sampled from the shader's ramp, with ticks.
#include "ui/legend.hpp"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "ui/widgets.hpp"

namespace pv::ui {

glm::vec3 false_colour(float v) {
  return v < 0.0f ? glm::vec3(0.1f, 0.3f, 1.0f) * std::min(-v, 1.0f)
                  : glm::vec3(1.0f, 0.95f, 0.6f) * std::min(v, 1.0f);  // mix(0, c, t) = c t
}

LegendRange legend_range(ViewMode view) {
  switch (view) {
    case ViewMode::CosNL:
      return {-1.0f, 1.0f};
    case ViewMode::CosVR:
    case ViewMode::SpecularFactor:
      return {0.0f, 1.0f};
    default:
      return {};
  }
}

namespace {

constexpr float kBarW = 260.0f, kBarH = 16.0f;
constexpr int kSegments = 64;

ImU32 im(const glm::vec3& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f)); }

const char* title(ViewMode view, bool blinn) {
  switch (view) {
    case ViewMode::CosNL:
      return "cos(N,L)";
    case ViewMode::CosVR:
      return blinn ? "cos(N,H), clamped at 0" : "cos(V,R), clamped at 0";
    case ViewMode::SpecularFactor:
      return blinn ? "cos^a(N,H) where lit" : "cos^a(V,R) where lit";
    default:
      return "";
  }
}

void bar(LegendRange r) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  for (int i = 0; i < kSegments; ++i) {  // each segment flat, at its centre's value
    const float v = r.lo + (r.hi - r.lo) * (i + 0.5f) / kSegments;
    const float x0 = p.x + kBarW * i / kSegments, x1 = p.x + kBarW * (i + 1) / kSegments;
    dl->AddRectFilled(ImVec2(x0, p.y), ImVec2(x1, p.y + kBarH), im(false_colour(v)));
  }
  ImGui::Dummy(ImVec2(kBarW, kBarH));
  note_item("legend bar");
  // Ticks and values under the bar.
  const int ticks = r.lo < 0 ? 5 : 3;
  const float y = p.y + kBarH;
  for (int t = 0; t < ticks; ++t) {
    const float f = float(t) / float(ticks - 1), v = r.lo + (r.hi - r.lo) * f, x = p.x + kBarW * f;
    dl->AddLine(ImVec2(x, y), ImVec2(x, y + 4), IM_COL32(230, 230, 230, 255));
    char text[16];
    std::snprintf(text, sizeof text, "%g", double(v));
    const float w = ImGui::CalcTextSize(text).x;
    dl->AddText(ImVec2(std::clamp(x - 0.5f * w, p.x, p.x + kBarW - w), y + 5), IM_COL32(230, 230, 230, 255),
                text);
  }
  ImGui::Dummy(ImVec2(kBarW, ImGui::GetTextLineHeight() + 6));
}

void swatch(const glm::vec3& c, const char* text) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float s = ImGui::GetTextLineHeight();
  dl->AddRectFilled(p, ImVec2(p.x + s, p.y + s), im(c));
  ImGui::Dummy(ImVec2(s, s));
  ImGui::SameLine();
  ImGui::TextUnformatted(text);
}

}  // namespace

void legend(const UiState& ui, bool blinn, int light, float x) {
  if (ui.view == ViewMode::Lit) return;
  const ImGuiIO& io = ImGui::GetIO();
  // Bottom left, beside the left panel: the face inspector takes the bottom right.
  ImGui::SetNextWindowPos(ImVec2(x, io.DisplaySize.y - 8.0f), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                 ImGuiWindowFlags_NoMove;
  if (ImGui::Begin("Legend", nullptr, flags)) {
    if (ui.view == ViewMode::Saturation) {
      ImGui::TextUnformatted("saturation view");
      swatch(glm::vec3(1.0f, 0.0f, 1.0f), "I > 1 in some channel (clamped)");
      ImGui::TextDisabled("other pixels: the lit image");
    } else if (ui.view == ViewMode::Shadow) {  // the colours of shaders/lit.frag, PV_VIEW 5
      ImGui::Text("shadow view, light %d", light);
      swatch(glm::vec3(1.0f, 0.85f, 0.6f), "lit: the light reaches O");
      swatch(glm::vec3(0.0f, 0.2f, 0.6f), "shadowed: a face blocks it");
      swatch(glm::vec3(0.3f), "facing away: cos(N,L) <= 0");
    } else {
      ImGui::Text("%s, light %d", title(ui.view, blinn), light);
      bar(legend_range(ui.view));
      if (ui.view == ViewMode::CosNL) ImGui::TextDisabled("< 0: the light is behind the face");
    }
  }
  ImGui::End();
}

}  // namespace pv::ui
