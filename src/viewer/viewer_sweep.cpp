// The viewer's sweep export: the sheet `phongview sweep` makes, for the
// material parameter under the mouse, from the current view, drawn with the
// viewer's renderer and its uploaded geometry into an offscreen framebuffer.
#include <algorithm>
#include <cmath>
#include <exception>

#include <imgui.h>

#include "gl/framebuffer.hpp"
#include "render/png_write.hpp"
#include "viewer/viewer_core.hpp"

namespace pv {

void ViewerCore::export_sweep(const std::string& vary) {
  try {
    const SweepAxis axis = parse_sweep_axis(vary);
    const ImVec2 view = ImGui::GetIO().DisplaySize;  // the tiles keep the view's aspect ratio
    const int w = 256;
    const int h = std::clamp(int(std::lround(w * double(view.y) / std::max(1.0, double(view.x)))), 16, 1024);
    FrameOptions opt;
    opt.terms = effective_terms(ui_);
    const gl::FramebufferBindingScope keep;  // the frame goes on into the caller's framebuffer
    gl::OffscreenFramebuffer fb(w, h);
    sheet_ = ui::render_contact_sheet(
        scene_, {axis}, w, h,
        [&](const Scene& s, bool upload) {
          if (upload) renderer_->upload(s);
          fb.bind_for_drawing();
          renderer_->draw(s, s.camera, w, h, opt);
          return fb.read_rgb8();
        },
        true);
    if (sheet_.uploads > 0) ui_.geometry_changed = true;  // put the scene's own geometry back
    write_png(ui_.sweep_path, sheet_.width(), sheet_.height(), 3, sheet_.rgb.data());
    ui_.save_message =
        "wrote " + ui_.sweep_path + " (" + std::to_string(sheet_.cols) + " tiles of " + axis.path + ")";
  } catch (const std::exception& e) {
    ui_.save_message = std::string("sweep: ") + e.what();
  }
  ui_.scene_changed = true;
}

}  // namespace pv
