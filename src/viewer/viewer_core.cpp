// The viewer's frame: input, panels, requests, scene pass, probe, overlays, UI.
#include "viewer/viewer_core.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "io/scene_input.hpp"
#include "gl/framebuffer.hpp"
#include "render/png_write.hpp"
#include "ui/widgets.hpp"
#include "render/view_compare.hpp"
#include "base/input_error.hpp"
#include "io/output_file.hpp"
#include "io/scene_json.hpp"
#include "ui/help_overlay.hpp"
#include "ui/legend.hpp"
#include "ui/panels.hpp"

namespace pv {

ViewerCore::ViewerCore(GlLoader loader, Scene scene, std::string backend_name)
    : backend_(std::move(backend_name)) {
  renderer_ = std::make_unique<Renderer>(loader);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini left in the working directory
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.0f;
  if (!ImGui_ImplOpenGL3_Init("#version 330 core"))
    throw GlContextError("Dear ImGui's OpenGL 3 renderer could not start (it loads GL from libGL.so.1)");
  set_scene(std::move(scene));
}

ViewerCore::~ViewerCore() {
  scene_fb_.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
}

void ViewerCore::set_scene(Scene scene) {
  renderer_->collect_analysis();  // the last upload's analysis may still read scene_
  scene_ = std::move(scene);
  // A scene without a camera is framed into the area beside the panel once the
  // panel's place is known (the next frame), and R returns to that framing.
  frame_scene_camera_ = !scene_.has_camera;
  ui_.camera_frame_request = ui_.camera_frame_request || frame_scene_camera_;
  scene_camera_ = effective_camera(scene_);
  camera_.set(scene_camera_);
  scene_.camera = camera_.camera();
  scene_.has_camera = true;
  renderer_->upload(scene_);
  raycaster_.reset();
  probe_.reset();
  ui_.reference_report.clear();  // it described the previous scene
  ui_.object = 0;
  // The scene file's view and term switches (render.view, .view_light, .terms).
  ui_.view = scene_.render.view;
  ui_.view_light = scene_.render.view_light;
  ui_.terms.ambient = scene_.render.term_ambient;
  ui_.terms.diffuse = scene_.render.term_diffuse;
  ui_.terms.specular = scene_.render.term_specular;
  title_ = "phongview - " +
           (scene_.file.empty() ? std::string("default scene (chain ABCD, CDEF, EFHG)") : scene_.file);
  redraw_ = true;
}

bool ViewerCore::open(const std::string& path) {
  try {
    set_scene(load_input_scene(path, {}));
    remember_recent(ui_, path);
    ui_.error.clear();
    return true;
  } catch (const InputError& e) {
    ui_.error = std::string("could not open: ") + e.what();  // the current scene stays
  } catch (const std::exception& e) {
    ui_.error = std::string("could not open ") + path + ": " + e.what();
  }
  redraw_ = true;
  return false;
}

void ViewerCore::probe_at(int x, int y) { probe_request_ = std::array<int, 2>{x, y}; }

void ViewerCore::request_capture(bool with_ui, const std::string& path) {
  capture_mode_ = with_ui ? 2 : 1;
  capture_path_ = path;
}

const SceneRaycaster& ViewerCore::raycaster() {
  if (!raycaster_) raycaster_ = std::make_unique<SceneRaycaster>(scene_);
  return *raycaster_;
}

void ViewerCore::draw_panels(int fb_w, int fb_h) {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(370, std::max(200.0f, io.DisplaySize.y - 16)), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.92f);
  const bool panel_open = ImGui::Begin("phongview");
  panel_rect_ = {ImGui::GetWindowPos().x, ImGui::GetWindowPos().y, ImGui::GetWindowSize().x,
                 ImGui::GetWindowSize().y};
  if (panel_open) {
    ImGui::PushItemWidth(-150);
    if (ImGui::CollapsingHeader("Material", ImGuiTreeNodeFlags_DefaultOpen)) ui::material_panel(scene_, ui_);
    const bool lights_open = ImGui::CollapsingHeader("Lights");
    ui::note_item("Lights header");
    if (lights_open) ui::light_panel(scene_, ui_, renderer_->scene_radius());
    if (ImGui::CollapsingHeader("Terms, views, shading", ImGuiTreeNodeFlags_DefaultOpen))
      ui::terms_panel(scene_, ui_);
    if (ImGui::CollapsingHeader("Normals")) ui::normals_panel(scene_, ui_);
    if (ImGui::CollapsingHeader("Stats")) {
      const ui::StatsView sv{&renderer_->stats(), backend_, renderer_->gl_description(), fb_w, fb_h};
      ui::stats_panel(sv, ui_);
    }
    if (ui_.open_focus_request) ImGui::SetNextItemOpen(true);
    if (ImGui::CollapsingHeader("File")) ui::file_panel(ui_);
    ImGui::PopItemWidth();
    ImGui::TextDisabled(
        "LMB orbit, MMB/Shift+LMB pan, wheel zoom, click probes, F frame, R reset, H hide UI, ? help");
  }
  ImGui::End();
  probe_panel();
  face_panel();
  ui::legend(ui_, scene_.render.specular_model == SpecularModel::Blinn, shown_light(),
             ui_.show_ui && panel_rect_ ? (*panel_rect_)[0] + (*panel_rect_)[2] + 8.0f : 8.0f);
  ui::help_overlay(ui_.show_help);
}

FrameArea ViewerCore::frame_area() const {
  const ImGuiIO& io = ImGui::GetIO();
  const double w = io.DisplaySize.x, h = io.DisplaySize.y;
  FrameArea area;
  area.aspect = h > 0 ? w / h : 1.0;
  if (!ui_.show_ui || !panel_rect_ || w <= 0) return area;
  // The left column: framing uses the wider side beside it, with a margin, when
  // the panel covers most of the height and leaves a useful part of the width.
  const auto [px, py, pw, ph] = *panel_rect_;
  (void)py;
  if (ph < 0.5 * h) return area;
  constexpr double kMarginPx = 8.0;
  const double left_free = px - kMarginPx, right_free = w - (px + pw + kMarginPx);
  if (std::max(left_free, right_free) < 0.25 * w) return area;
  if (right_free >= left_free) area.x0 = (px + pw + kMarginPx) / w;
  else area.x1 = left_free / w;
  return area;
}

void ViewerCore::handle_requests() {
  // The panel's field of view (on scene_.camera, which follows the orbit camera).
  if (scene_.camera.fov_y_deg != camera_.camera().fov_y_deg) camera_.set_fov(scene_.camera.fov_y_deg);
  if (!ui_.sweep_request.empty()) export_sweep(std::exchange(ui_.sweep_request, std::string()));
  if (!ui_.open_request.empty()) {
    const std::string path = std::exchange(ui_.open_request, std::string());
    open(path);
  }
  if (ui_.geometry_changed) {
    renderer_->upload(scene_);
    renderer_->normals_overlay().invalidate();
    raycaster_.reset();
    ui_.geometry_changed = false;
  }
  if (std::exchange(ui_.camera_reset_request, false)) camera_.set(scene_camera_);
  if (std::exchange(ui_.camera_frame_request, false)) {
    camera_.frame(scene_bounds(scene_), frame_area());
    if (std::exchange(frame_scene_camera_, false)) scene_camera_ = camera_.camera();
  }
  if (std::exchange(ui_.save_scene_request, false)) {
    // What the view shows is saved with the scene; solo and ungated are teaching states, not kept.
    scene_.render.view = ui_.view;
    scene_.render.view_light = shown_light();
    scene_.render.term_ambient = ui_.terms.ambient;
    scene_.render.term_diffuse = ui_.terms.diffuse;
    scene_.render.term_specular = ui_.terms.specular;
    const std::filesystem::path p(ui_.scene_path);
    try {
      write_file_atomically(
          ui_.scene_path,
          scene_to_json(scene_, p.parent_path().empty() ? std::string(".") : p.parent_path().string()));
      ui_.save_message = "saved " + ui_.scene_path;
    } catch (const std::exception& e) {  // names the path and the system's reason
      ui_.save_message = std::string("could not save: ") + e.what();
    }
  }
  if (std::exchange(ui_.screenshot_request, false))
    request_capture(ui_.screenshot_with_ui, ui_.screenshot_path);
}

void ViewerCore::compare_with_reference(int fb_w, int fb_h) {
  FrameOptions opt;
  opt.terms = effective_terms(ui_);
  const ViewComparison c = compare_view_with_reference(*renderer_, scene_, scene_.camera, opt, fb_w, fb_h);
  static const char* kShading[] = {"per fragment", "per vertex", "per face"};
  if (c.stats.pixels == 0) {  // a score over nothing would read as perfect
    ui_.reference_report =
        "nothing to compare: no pixel's 3x3 neighbourhood lies on a single face (faces smaller than a pixel, "
        "or nothing in view); zoom in";
    return;
  }
  char text[256];
  std::snprintf(text, sizeof text,
                "%s vs reference: max %d levels, RMSE %.3f, %.2f%% of %zu interior pixels above 1 level "
                "(reference took %.0f ms)",
                kShading[static_cast<int>(scene_.render.shading)], c.stats.max_error, c.stats.rmse,
                100.0 * c.stats.share_above_1, c.stats.pixels, c.reference_ms);
  ui_.reference_report = text;
}

void ViewerCore::capture(int fb_w, int fb_h, bool with_ui) {
  capture_ = gl::read_bound_rgb8(fb_w, fb_h);
  const std::string path = std::exchange(capture_path_, std::string());
  capture_mode_ = 0;
  if (path.empty()) return;
  try {
    write_png(path, fb_w, fb_h, 3, capture_.data());
    ui_.save_message = "wrote " + path + (with_ui ? " (with UI)" : " (scene only)");
  } catch (const std::exception& e) {
    ui_.save_message = std::string("could not write the screenshot: ") + e.what();
  }
}

void ViewerCore::draw_scene(int fb_w, int fb_h, const FrameOptions& opt) {
  const gl::Id target = gl::bound_draw_framebuffer();
  const int samples = scene_.render.msaa_samples > 1 ? scene_.render.msaa_samples : 0;
  if (!scene_fb_ || scene_fb_->width() != fb_w || scene_fb_->height() != fb_h ||
      scene_fb_samples_ != samples) {
    scene_fb_ = std::make_unique<gl::OffscreenFramebuffer>(fb_w, fb_h, samples);
    scene_fb_samples_ = samples;
  }
  scene_fb_->bind_for_drawing();
  renderer_->draw(scene_, scene_.camera, fb_w, fb_h, opt);
  scene_fb_->blit_color_to(target);  // leaves target bound; overlays and UI draw there without depth
}

void ViewerCore::frame(int fb_w, int fb_h) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  ui_.scene_changed = false;
  handle_input(fb_w, fb_h);  // key S uses the last frame's sweep_hover
  ui_.sweep_hover.clear();   // the panels name it again while it is hovered
  if (ui_.show_ui) draw_panels(fb_w, fb_h);
  handle_requests();
  scene_.camera = camera_.camera();
  scene_.has_camera = true;
  if (std::exchange(ui_.reference_request, false)) compare_with_reference(fb_w, fb_h);

  FrameOptions opt;
  opt.terms = effective_terms(ui_);
  opt.view = ui_.view;
  opt.view_light = shown_light();
  draw_scene(fb_w, fb_h, opt);
  update_probe(fb_w, fb_h);
  draw_overlays();
  if (capture_mode_ == 1) capture(fb_w, fb_h, false);
  ImGui::Render();
  if (ui_.show_ui) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (capture_mode_ == 2) capture(fb_w, fb_h, true);

  const Camera& c = scene_.camera;
  const bool camera_moved =
      c.eye != last_camera_.eye || c.target != last_camera_.target || c.up != last_camera_.up;
  last_camera_ = c;
  redraw_ =
      ui_.scene_changed || camera_moved || dragging_ || probe_request_.has_value() || settle_frames_ > 0;
}

}  // namespace pv
