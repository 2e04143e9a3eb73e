// Banded rendering is seamless (the bands put together are the single render,
// byte for byte, with a forced small band), and scenes at the drawing ranges'
// bounds give the CPU contract's pixels on the GPU, never NaN or Inf.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "backends.hpp"
#include "reference/probe.hpp"
#include "render/offscreen_render.hpp"
#include "scene/render_limits.hpp"
#include "io/scene_json.hpp"

namespace pv {
namespace tiled_render_test {
namespace {

class TiledRender : public ::testing::TestWithParam<OffscreenBackend> {};

// The bands of a render, put together.
std::vector<std::uint8_t> banded(OffscreenBackend backend, const Scene& s, int w, int h, int band) {
  OffscreenSession session(backend, w, h);
  std::vector<std::uint8_t> out(std::size_t(w) * h * 3, 0);
  int next_row = 0;
  session.render_bands(s, band, [&](const std::uint8_t* rgb, int first, int rows) {
    EXPECT_EQ(first, next_row);
    std::memcpy(out.data() + std::size_t(first) * w * 3, rgb, std::size_t(rows) * w * 3);
    next_row = first + rows;
  });
  EXPECT_EQ(next_row, h);
  return out;
}

// Pixels differing by more than tolerance levels in some channel, each reported.
int differing(const std::vector<std::uint8_t>& got, const std::vector<std::uint8_t>& ref, int w,
              int tolerance) {
  int n = 0;
  for (std::size_t i = 0; i < got.size(); i += 3) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(got[i + c]) - int(ref[i + c])));
    if (worst <= tolerance) continue;
    ++n;
    ADD_FAILURE() << "pixel " << (i / 3) % w << "," << (i / 3) / w << ": " << int(got[i]) << " "
                  << int(got[i + 1]) << " " << int(got[i + 2]) << " against " << int(ref[i]) << " "
                  << int(ref[i + 1]) << " " << int(ref[i + 2]);
  }
  return n;
}

TEST_P(TiledRender, BandsAreTheWholeImage) {
  constexpr int kW = 96, kH = 64;
  for (const bool overlay : {false, true}) {
    Scene s = default_scene();
    s.render.show_normals = overlay;  // the overlay's lines follow the band too
    OffscreenSession whole(GetParam(), kW, kH);
    const OffscreenImage ref = whole.render(s);
    // Bands that do not divide the height, one band, more than the image. The
    // lit pass is bit for bit; llvmpipe's line colours may round 1 level apart.
    for (const int band : {7, 64, 200})
      EXPECT_EQ(differing(banded(GetParam(), s, kW, kH, band), ref.rgb8, kW, overlay ? 1 : 0), 0)
          << "band of " << band << " rows, overlay " << overlay;
  }
}

// A triangle spanning +-1e15 lit by lights of colour up to 1e6: the GPU's
// pixels equal the CPU contract's on the face's interior (within 1 level).
TEST_P(TiledRender, BoundsOfTheRangesMatchTheCpu) {
  for (const double colour : {0.3, kMaxColour}) {
    Scene s;
    s.has_camera = true;
    s.camera.eye = {0, 0, 5e14};
    s.camera.fov_y_deg = 60;
    s.camera.near_plane = 1e12;
    s.camera.far_plane = kMaxFarPlane;
    SceneObject o;
    const glm::dvec3 tri[] = {
        {-kMaxCoordinate, -kMaxCoordinate, 0}, {kMaxCoordinate, -kMaxCoordinate, 0}, {0, kMaxCoordinate, 0}};
    o.mesh.add_polygon(tri);
    o.material = {rgb(colour), rgb(colour), rgb(colour), 8};
    s.objects.push_back(o);
    PhongLight l;
    l.position = {2e14, 1e14, 4e14};
    l.ambient = rgb(colour * 0.1);
    l.diffuse = l.specular = rgb(colour);
    s.lights.push_back(l);
    ASSERT_NO_THROW(check_render_ranges(s));
    constexpr int kW = 48, kH = 48;
    OffscreenSession session(GetParam(), kW, kH);
    const OffscreenImage img = session.render(s);
    const SceneRaycaster rc(s);
    int compared = 0;
    for (int y = 8; y < kH - 8; y += 4)
      for (int x = 8; x < kW - 8; x += 4) {
        const PixelProbe p = probe_pixel(s, rc, kW, kH, x, y);
        ASSERT_TRUE(p.hit) << "pixel " << x << "," << y << " should show the face";
        for (int c = 0; c < 3; ++c) {
          const int gpu = img.rgb8[(std::size_t(y) * kW + x) * 3 + c];
          EXPECT_LE(std::abs(gpu - int(p.expected_rgb8[c])), 1)
              << "colour " << colour << " pixel " << x << "," << y << ": GPU " << gpu << ", CPU "
              << int(p.expected_rgb8[c]);
        }
        ++compared;
      }
    EXPECT_GT(compared, 50);
  }
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(TiledRender);

}  // namespace
}  // namespace tiled_render_test
}  // namespace pv
