// Light handles: a left drag that starts on a point light's marker moves the
// light in the plane facing the camera, to where the ray under the cursor
// meets it (computed here with glm::unProject), without orbiting the camera;
// the highlight on the quad follows.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "gui_fixture.hpp"
#include "../support/cameras.hpp"

namespace pv::test {
namespace light_drag_test {
namespace {

// The brightest pixel's x over the quad's middle rows (the highlight).
int highlight_x(const std::vector<std::uint8_t>& px) {
  int best = 0, best_x = -1;
  for (int y = kH / 2 - 60; y < kH / 2 + 60; ++y)
    for (int x = 420; x < 860; ++x) {
      const std::size_t i = (std::size_t(y) * kW + x) * 3;
      const int v = px[i] + px[i + 1] + px[i + 2];
      if (v > best) best = v, best_x = x;
    }
  return best_x;
}

TEST_F(GuiTest, DraggingALightMarkerMovesTheLightInThePlaneFacingTheCamera) {
  core_->scene().lights[0].position = {0.2, 0.3, 2.0};  // in view, right of the panel
  core_->scene().objects[0].material.shininess = 64;
  core_->ui().scene_changed = true;
  frame(-1, -1, false);
  const int before = highlight_x(fb_->read_rgb8());
  const Camera cam = core_->camera().camera();
  const glm::dvec2 marker = glm_pixel(cam, kW, kH, core_->scene().lights[0].position);
  // Whole pixels: ImGui rounds the mouse position down to them (1.86, NewFrame).
  const float x0 = std::floor(float(marker.x)), y0 = std::floor(float(marker.y)), x1 = x0 + 120.0f,
              y1 = y0 + 40.0f;
  frame(x0, y0, false);
  frame(x0, y0, true);
  frame(x0 + 60.0f, y0 + 20.0f, true);
  frame(x1, y1, true);
  frame(x1, y1, false);
  frame(-1, -1, false);
  EXPECT_EQ(core_->camera().camera().eye, cam.eye) << "the drag orbited instead of moving the light";
  // The cursor's ray meets the plane z = 2 (through the light, facing the camera, which looks down -Z).
  const glm::dvec4 viewport(0, 0, kW, kH);
  const glm::dmat4 view = glm::lookAt(cam.eye, cam.target, cam.up);
  const glm::dmat4 proj =
      glm::perspective(glm::radians(cam.fov_y_deg), double(kW) / kH, cam.near_plane, cam.far_plane);
  const glm::dvec3 a = glm::unProject(glm::dvec3(x1, kH - y1, 0.0), view, proj, viewport);
  const glm::dvec3 b = glm::unProject(glm::dvec3(x1, kH - y1, 1.0), view, proj, viewport);
  const glm::dvec3 want = a + (b - a) * ((2.0 - a.z) / (b.z - a.z));
  const glm::dvec3 got = core_->scene().lights[0].position;
  EXPECT_NEAR(got.x, want.x, 1e-6);
  EXPECT_NEAR(got.y, want.y, 1e-6);
  EXPECT_NEAR(got.z, 2.0, 1e-9);
  const int after = highlight_x(fb_->read_rgb8());
  EXPECT_GT(after, before + 10) << "the highlight should move right with the light (" << before << " -> "
                                << after << ")";
}

TEST_F(GuiTest, ADragAwayFromTheMarkerStillOrbits) {
  core_->scene().lights[0].position = {0.2, 0.3, 2.0};
  frame(-1, -1, false);
  const glm::dvec3 eye = core_->camera().camera().eye;
  frame(700, 600, false);
  frame(700, 600, true);
  frame(760, 620, true);
  frame(760, 620, false);
  EXPECT_NE(core_->camera().camera().eye, eye);
  EXPECT_EQ(core_->scene().lights[0].position, glm::dvec3(0.2, 0.3, 2.0));
}

}  // namespace
}  // namespace light_drag_test
}  // namespace pv::test
