// The viewer without its window: scene, orbit camera, renderer, ImGui panels,
// probe and overlays, drawn into whatever framebuffer is bound. The window
// (cmd_viewer.cpp) and the GUI tests (EGL + offscreen framebuffer) drive it.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gl/framebuffer.hpp"
#include "reference/probe.hpp"
#include "reference/probe_point.hpp"
#include "render/probe_pass.hpp"
#include "render/renderer.hpp"
#include "scene/orbit_camera.hpp"
#include "ui/contact_sheet.hpp"
#include "ui/ui_state.hpp"

namespace pv {

struct ViewerProbe {
  int x = -1, y = -1;  // framebuffer pixel (from the top), -1: none
  PixelProbe result;   // the CPU explanation (same numbers as `phongview probe`)
  // The clicked surface point O: after the camera moves, the probe follows O
  // (projected again) rather than the pixel; none for a click on the background.
  std::optional<SurfaceHit> anchor;
  ProbeVisibility visibility = ProbeVisibility::Visible;
};

class ViewerCore {
 public:
  // Needs a current GL 3.3 context whose loader this is. Creates the ImGui
  // context and its OpenGL 3 renderer; the platform side (GLFW, or a test
  // setting io.MousePos / io.MouseDown) is the caller's.
  ViewerCore(GlLoader loader, Scene scene, std::string backend_name);
  ~ViewerCore();
  ViewerCore(const ViewerCore&) = delete;
  ViewerCore& operator=(const ViewerCore&) = delete;

  // One frame into the bound framebuffer of fb_w x fb_h pixels; ImGui's
  // io.DisplaySize / DisplayFramebufferScale must describe it.
  void frame(int fb_w, int fb_h);
  // Whether the last frame changed something that needs another frame.
  bool wants_redraw() const { return redraw_; }
  // Loads a scene or mesh; on bad input keeps the current scene and shows the error.
  bool open(const std::string& path);
  // Probes framebuffer pixel (x, y) at the next frame (as a click there does).
  void probe_at(int x, int y);

  Scene& scene() { return scene_; }
  UiState& ui() { return ui_; }
  OrbitCamera& camera() { return camera_; }
  Renderer& renderer() { return *renderer_; }
  const std::optional<ViewerProbe>& probe() const { return probe_; }
  // The last sweep sheet exported (key S over a material parameter).
  const ui::ContactSheet& last_sheet() const { return sheet_; }
  // The face the inspector explains ({object, face}): the probe's face.
  std::optional<std::array<std::size_t, 2>> inspected_face() const;
  const std::string& title() const { return title_; }  // for the window
  // The left panel's rectangle (x, y, w, h in window coordinates) at the last frame that showed it.
  const std::optional<std::array<float, 4>>& panel_rect() const { return panel_rect_; }
  // The last frame read back (rgb, rows from the top), when a screenshot was taken.
  const std::vector<std::uint8_t>& last_capture() const { return capture_; }
  // Asks the frame to read itself back (with or without UI) and write a PNG to path ("" : keep in memory).
  void request_capture(bool with_ui, const std::string& path);

 private:
  // The light the false-colour views show: the UI's choice within the scene's lights.
  int shown_light() const {
    return std::clamp(ui_.view_light, 0, std::max(0, int(scene_.lights.size()) - 1));
  }
  void set_scene(Scene scene);
  void handle_input(int fb_w, int fb_h);
  void handle_mouse_buttons(float scale_x, float scale_y);
  void handle_wheel(int fb_w, int fb_h, float scale_x, float scale_y);
  void handle_keys();
  int light_under(double px, double py, int fb_w, int fb_h) const;  // viewer_input.cpp
  void drag_light(double px, double py, int fb_w, int fb_h);
  void draw_panels(int fb_w, int fb_h);
  void handle_requests();
  void update_probe(int fb_w, int fb_h);
  void draw_scene(int fb_w, int fb_h, const FrameOptions& opt);
  void draw_overlays();
  void probe_labels(float scale_x, float scale_y);
  void probe_panel();
  void face_panel();  // viewer_face_inspector.cpp
  void append_face_construction(std::vector<OverlayVertex>& lines);
  void face_labels(float win_w, float win_h);
  void export_sweep(const std::string& vary);  // viewer_sweep.cpp
  void capture(int fb_w, int fb_h, bool with_ui);
  void compare_with_reference(int fb_w, int fb_h);
  const SceneRaycaster& raycaster();
  FrameArea frame_area() const;  // the viewport beside the left panel
  std::optional<glm::dvec3> surface_point(double px, double py, int fb_w, int fb_h);

  Scene scene_;
  Camera scene_camera_;  // what R resets to
  OrbitCamera camera_;
  UiState ui_;
  std::string backend_, title_;
  std::unique_ptr<Renderer> renderer_;
  // The scene pass draws here (32-bit float depth for reverse-Z, the scene's samples),
  // then its colour goes to the bound framebuffer, whose own depth buffer may be 24-bit.
  std::unique_ptr<gl::OffscreenFramebuffer> scene_fb_;
  int scene_fb_samples_ = -1;  // asked for (the framebuffer may clamp it)
  std::unique_ptr<SceneRaycaster> raycaster_;
  LinePass lines_;
  std::optional<ViewerProbe> probe_;
  std::optional<std::array<int, 2>> probe_request_;
  bool redraw_ = true;
  static constexpr int kSettleFrames = 3;  // frames drawn after any input (see handle_input)
  int settle_frames_ = 0;
  bool dragging_ = false, drag_moved_ = false, drag_pan_ = false;
  int light_drag_ = -1;          // the point or spot light whose marker is being dragged, -1: none
  glm::dvec3 light_plane_{0.0};  // a point of the plane facing the camera that the light moves in
  float press_x_ = 0, press_y_ = 0;
  int capture_mode_ = 0;  // 0 none, 1 scene only, 2 with UI
  std::string capture_path_;
  std::vector<std::uint8_t> capture_;
  Camera last_camera_;
  std::optional<std::array<float, 4>> panel_rect_;  // the left panel: x, y, w, h (window coordinates)
  bool frame_scene_camera_ = false;                 // the next framing becomes what R resets to
  ui::ContactSheet sheet_;
};

}  // namespace pv
