// The GUI tests' fixture: the real viewer (panels, renderer, ImGui's OpenGL 3
// renderer) on an EGL context, drawing into an offscreen framebuffer, driven
// by synthetic mouse input through io.MousePos / io.MouseDown (ImGui 1.86).
#pragma once
#include <gtest/gtest.h>
#include <imgui.h>

#include <array>
#include <memory>

#include "viewer/viewer_core.hpp"
#include "context/gl_context.hpp"
#include "gl/framebuffer.hpp"
#include "lighting/phong.hpp"
#include "../support/cameras.hpp"
#include "../support/files.hpp"

namespace pv::test {

constexpr int kW = 1280, kH = 720;

// One quad in the plane z = 0, normal +Z, seen from (0, 0, 3); one light.
inline Scene quad_scene() {
  Scene s;
  SceneObject o;
  o.name = "quad";
  const glm::dvec3 pts[] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};  // counter-clockwise: N = +Z
  o.mesh.add_polygon(pts);
  o.material.ambient = rgb(0.2);
  o.material.diffuse = rgb(0.8, 0.5, 0.3);
  o.material.specular = rgb(0.5);
  o.material.shininess = 16;
  s.objects.push_back(o);
  PhongLight l;
  l.position = {0.5, 1.0, 2.0};
  l.ambient = rgb(0.2);
  l.diffuse = rgb(1.0);
  l.specular = rgb(1.0);
  s.lights.push_back(l);
  s.camera = aimed_at_origin({0, 0, 3}, 60, 100);
  s.has_camera = true;
  s.background = rgb(0.1);
  return s;
}

// The contract's 8-bit value at pixel (x, y) of a scene like quad_scene's: O where
// the pixel-centre ray meets the plane z = 0, N = +Z, the scene's own lighting.
inline std::array<int, 3> contract_pixel(const Scene& s, int x, int y, const PhongTerms& terms = {}) {
  const Ray ray = pixel_ray(s.camera, kW, kH, x + 0.5, y + 0.5);
  const glm::dvec3 o = ray.origin + ray.direction * (-ray.origin.z / ray.direction.z);
  const rgb i =
      phong_shade(s.objects[0].material, s.lights, scene_lighting(s), o, {0, 0, 1}, s.camera.eye, terms);
  return {to_rgb8(i.r), to_rgb8(i.g), to_rgb8(i.b)};
}

// Writes text to name in the GUI tests' output folder and returns the path.
inline std::string write_out_file(const std::string& name, const std::string& text) {
  return write_file(std::filesystem::path(PV_TEST_OUT) / name, text);
}

class GuiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // EGL: ImGui's OpenGL 3 backend reaches it through glvnd's libGL (OSMesa it cannot).
    context_ = create_offscreen_context(OffscreenBackend::EGL, 16, 16);
    core_ = std::make_unique<ViewerCore>(context_->loader(), quad_scene(), context_->backend_name());
    fb_ = std::make_unique<gl::OffscreenFramebuffer>(kW, kH);
    for (int i = 0; i < 3; ++i) frame(-1, -1, false);  // let ImGui lay out its windows
  }
  void TearDown() override {
    fb_.reset();
    core_.reset();
    context_.reset();
  }
  // One frame with the mouse at (x, y) window pixels, left button down or not.
  void frame(float x, float y, bool down) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(kW), float(kH));
    io.DisplayFramebufferScale = ImVec2(1, 1);
    io.DeltaTime = 1.0f / 60.0f;
    io.MousePos = ImVec2(x, y);
    io.MouseDown[0] = down;
    fb_->bind_for_drawing();
    core_->frame(kW, kH);
  }
  // Hover, press, release: a click as ImGui's buttons expect it.
  void click(float x, float y) {
    frame(x, y, false);
    frame(x, y, true);
    frame(x, y, false);
    frame(x, y, false);
  }
  std::array<int, 3> pixel(int x, int y) {
    const auto px = fb_->read_rgb8();
    const std::size_t i = (std::size_t(y) * kW + std::size_t(x)) * 3;
    return {px[i], px[i + 1], px[i + 2]};
  }

  std::unique_ptr<GlContext> context_;
  std::unique_ptr<ViewerCore> core_;
  std::unique_ptr<gl::OffscreenFramebuffer> fb_;
};

}  // namespace pv::test
