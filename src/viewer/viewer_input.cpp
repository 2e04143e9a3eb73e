// Mouse and keys for the viewer's camera, read from ImGui's io so the UI never
// fights the camera: LMB orbits, MMB or Shift+LMB pans, the wheel zooms towards
// the cursor, a click without motion probes, F frames, R resets, H hides the UI,
// ? or F1 shows the help; Ctrl+S saves, Ctrl+O goes to the open field.
#include <algorithm>
#include <cmath>

#include <imgui.h>

#include <glm/geometric.hpp>

#include "viewer/viewer_core.hpp"

namespace pv {
namespace {

constexpr float kClickSlopPx = 3.0f;        // a press that moves less than this is a click
constexpr double kOrbitRadPerPx = 0.008;    // orbit speed
constexpr double kZoomPerWheelStep = 0.85;  // distance factor per wheel notch
constexpr double kLightPickPx = 12.0;       // a press this close to a light's marker drags the light

// Letter keys: GLFW's key codes for letters are their upper-case ASCII codes,
// which is what ImGui 1.86's io.KeysDown[] is indexed by with the GLFW backend.
bool key_pressed(char upper) { return ImGui::IsKeyPressed(static_cast<int>(upper), false); }
constexpr int kKeyF1 = 290;  // GLFW_KEY_F1, the index of io.KeysDown[] with the GLFW backend

}  // namespace

std::optional<glm::dvec3> ViewerCore::surface_point(double px, double py, int fb_w, int fb_h) {
  const Ray ray = pixel_ray(camera_.camera(), fb_w, fb_h, px, py);
  if (const auto hit = raycaster().intersect(ray)) return hit->point;
  return std::nullopt;
}

// The point or spot light whose marker is nearest to framebuffer position (px, py),
// within kLightPickPx; -1 when none. Directional lights have no position to drag.
int ViewerCore::light_under(double px, double py, int fb_w, int fb_h) const {
  const Camera& c = camera_.camera();
  const glm::dmat4 m = projection_matrix(c, double(fb_w) / fb_h) * view_matrix(c, glm::dvec3(0.0));
  int best = -1;
  double best_d = kLightPickPx;
  for (std::size_t i = 0; i < scene_.lights.size(); ++i) {
    if (scene_.lights[i].type == LightType::Directional) continue;
    const glm::dvec4 clip = m * glm::dvec4(scene_.lights[i].position, 1.0);
    if (clip.w <= 0.0) continue;
    const double x = (clip.x / clip.w + 1.0) * 0.5 * fb_w, y = (1.0 - clip.y / clip.w) * 0.5 * fb_h;
    const double d = std::hypot(x - px, y - py);
    if (d <= best_d) best = int(i), best_d = d;
  }
  return best;
}

// Moves the dragged light to where the pixel ray meets the plane through its
// position at the press, facing the camera: the marker stays under the cursor.
void ViewerCore::drag_light(double px, double py, int fb_w, int fb_h) {
  const Camera& c = camera_.camera();
  const glm::dvec3 n = glm::normalize(c.target - c.eye);
  const Ray ray = pixel_ray(c, fb_w, fb_h, px, py);
  const double denom = glm::dot(ray.direction, n);
  if (std::abs(denom) < 1e-12) return;
  const double t = glm::dot(light_plane_ - ray.origin, n) / denom;
  if (!(t > 0.0) || !std::isfinite(t)) return;
  scene_.lights[std::size_t(light_drag_)].position = ray.origin + ray.direction * t;
  ui_.scene_changed = true;
}

void ViewerCore::handle_mouse_buttons(float scale_x, float scale_y) {
  const ImGuiIO& io = ImGui::GetIO();
  const int fb_w = int(std::lround(io.DisplaySize.x * scale_x)),
            fb_h = int(std::lround(io.DisplaySize.y * scale_y));
  if (!io.WantCaptureMouse && (io.MouseClicked[0] || io.MouseClicked[2])) {
    dragging_ = true;
    drag_moved_ = false;
    drag_pan_ = io.MouseClicked[2] || io.KeyShift;
    press_x_ = io.MousePos.x;
    press_y_ = io.MousePos.y;
    light_drag_ = io.MouseClicked[0] && !drag_pan_ && fb_w > 0 && fb_h > 0
                      ? light_under(press_x_ * scale_x, press_y_ * scale_y, fb_w, fb_h)
                      : -1;
    if (light_drag_ >= 0) light_plane_ = scene_.lights[std::size_t(light_drag_)].position;
  }
  if (!dragging_) return;
  const bool down = io.MouseDown[0] || io.MouseDown[2];
  const float dx = io.MouseDelta.x, dy = io.MouseDelta.y;
  if (std::hypot(io.MousePos.x - press_x_, io.MousePos.y - press_y_) > kClickSlopPx) drag_moved_ = true;
  if (down && drag_moved_ && (dx != 0.0f || dy != 0.0f)) {
    if (light_drag_ >= 0 && std::size_t(light_drag_) < scene_.lights.size())
      drag_light(io.MousePos.x * scale_x, io.MousePos.y * scale_y, fb_w, fb_h);
    else if (drag_pan_) camera_.pan(dx, dy, io.DisplaySize.y);  // window coordinates on both sides
    else camera_.orbit(-dx * kOrbitRadPerPx, dy * kOrbitRadPerPx);
  }
  if (!down) {
    light_drag_ = -1;
    if (!drag_moved_ && io.MouseReleased[0]) {
      // A click: probe the framebuffer pixel under the press (high-DPI: scaled).
      probe_at(int(std::floor(press_x_ * scale_x)), int(std::floor(press_y_ * scale_y)));
    }
    dragging_ = false;
  }
}

void ViewerCore::handle_wheel(int fb_w, int fb_h, float scale_x, float scale_y) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse || io.MouseWheel == 0.0f) return;
  const double px = io.MousePos.x * scale_x, py = io.MousePos.y * scale_y;
  // Towards the surface point under the cursor, else the target plane's point there.
  glm::dvec3 point = camera_.target_plane_point(pixel_ray(camera_.camera(), fb_w, fb_h, px, py));
  if (const auto hit = surface_point(px, py, fb_w, fb_h)) point = *hit;
  camera_.zoom_towards(std::pow(kZoomPerWheelStep, double(io.MouseWheel)), point);
}

void ViewerCore::handle_keys() {
  // No shortcut while a text field (or any widget) has the keyboard, also in
  // the frame where the field takes focus (WantCaptureKeyboard lags a frame).
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard || io.WantTextInput || ImGui::IsAnyItemActive()) return;
  bool help = ImGui::IsKeyPressed(kKeyF1, false);
  for (const ImWchar c : io.InputQueueCharacters) help = help || c == '?';
  if (help) {
    ui_.show_help = !ui_.show_help;
    ui_.scene_changed = true;
  }
  if (io.KeyCtrl) {  // chords; the single letters below mean nothing with Ctrl held
    if (key_pressed('S')) ui_.save_scene_request = true;
    if (key_pressed('O')) ui_.open_focus_request = ui_.show_ui = true;
    if (ui_.save_scene_request || ui_.open_focus_request) ui_.scene_changed = true;
    return;
  }
  if (key_pressed('F')) ui_.camera_frame_request = true;
  if (key_pressed('R')) ui_.camera_reset_request = true;
  if (key_pressed('S') && !ui_.sweep_hover.empty()) ui_.sweep_request = ui_.sweep_hover;
  if (key_pressed('H')) {
    ui_.show_ui = !ui_.show_ui;
    ui_.scene_changed = true;
  }
  if (ui_.camera_frame_request || ui_.camera_reset_request) ui_.scene_changed = true;
}

// Any input this frame: a button pressed or released, the wheel, a key, text.
static bool input_this_frame() {
  const ImGuiIO& io = ImGui::GetIO();
  for (int b = 0; b < 5; ++b)
    if (io.MouseClicked[b] || io.MouseReleased[b]) return true;
  if (io.MouseWheel != 0.0f || io.MouseWheelH != 0.0f || !io.InputQueueCharacters.empty()) return true;
  for (float d : io.KeysDownDuration)
    if (d == 0.0f) return true;  // went down this frame
  return false;
}

void ViewerCore::handle_input(int fb_w, int fb_h) {
  const ImGuiIO& io = ImGui::GetIO();
  // ImGui lays out a popup or a new window over the frames after the input
  // that opened it: keep drawing a few frames so it shows without another event.
  settle_frames_ = input_this_frame() ? kSettleFrames : std::max(0, settle_frames_ - 1);
  const float sx = io.DisplaySize.x > 0 ? float(fb_w) / io.DisplaySize.x : 1.0f;
  const float sy = io.DisplaySize.y > 0 ? float(fb_h) / io.DisplaySize.y : 1.0f;
  handle_mouse_buttons(sx, sy);
  handle_wheel(fb_w, fb_h, sx, sy);
  handle_keys();
  if (dragging_) redraw_ = true;
}

}  // namespace pv
