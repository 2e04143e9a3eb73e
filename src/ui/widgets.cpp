// Widgets for the Phong parameters (Dear ImGui 1.86 API).
#include "ui/widgets.hpp"

#include <algorithm>
#include <map>

#include <imgui.h>

namespace pv::ui {
namespace {
std::map<std::string, ItemRect>& item_rects() {
  static std::map<std::string, ItemRect> rects;
  return rects;
}
}  // namespace

void note_item(const std::string& key, float frame_width) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  item_rects()[key] = ItemRect{a.x, a.y, frame_width > 0 ? a.x + frame_width : b.x, b.y};
}

std::optional<ItemRect> item_rect(const std::string& key) {
  const auto it = item_rects().find(key);
  if (it == item_rects().end()) return std::nullopt;
  return it->second;
}

bool colour_with_grey(const char* label, rgb& value, float max) {
  ImGui::PushID(label);
  bool changed = false;
  float c[3] = {float(value.r), float(value.g), float(value.b)};
  ImGui::TextUnformatted(label);
  if (ImGui::ColorEdit3("##colour", c, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR)) {
    value = rgb(std::max(c[0], 0.0f), std::max(c[1], 0.0f), std::max(c[2], 0.0f));  // colours are >= 0
    changed = true;
  }
  float grey = float((value.r + value.g + value.b) / 3.0);
  const float frame_w = ImGui::CalcItemWidth();
  if (ImGui::SliderFloat("grey##grey", &grey, 0.0f, max, "%.3f")) {
    value = rgb(std::max(grey, 0.0f));
    changed = true;
  }
  note_item(std::string(label) + "/grey", frame_w);
  ImGui::PopID();
  return changed;
}

bool exponent_slider(const char* label, double& a) {
  ImGui::PushID(label);
  float v = float(a);
  bool changed = false;
  ImGui::TextUnformatted(label);
  // Logarithmic, so 1..10 gets as much travel as 1000..10000; 0 stays reachable.
  if (ImGui::SliderFloat("##log", &v, 0.0f, 10000.0f, "%.2f", ImGuiSliderFlags_Logarithmic)) changed = true;
  if (ImGui::InputFloat("typed##typed", &v, 0.0f, 0.0f, "%.3f")) changed = true;
  if (changed) a = std::clamp(double(v), 0.0, 10000.0);  // a >= 0
  ImGui::PopID();
  return changed;
}

bool position_drag(const char* label, glm::dvec3& p, float speed) {
  float v[3] = {float(p.x), float(p.y), float(p.z)};
  if (!ImGui::DragFloat3(label, v, speed)) return false;
  p = glm::dvec3(v[0], v[1], v[2]);
  return true;
}

}  // namespace pv::ui
