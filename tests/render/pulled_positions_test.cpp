// The pulled corners read each position either as one RGB32F texel (GL 4.0)
// or as three R32F texels (a context without RGB32F buffer textures): both
// draw the same pixels, and --stats names the layout in the variant.
#include <gtest/gtest.h>

#include "backends.hpp"
#include "geometry/uv_sphere.hpp"
#include "render/gpu_mesh.hpp"
#include "render/offscreen_render.hpp"

namespace pv {
namespace pulled_positions_test {
namespace {

class PulledPositions : public ::testing::TestWithParam<OffscreenBackend> {};

constexpr int kW = 96, kH = 72;

// An open sphere off the origin (nothing culled, positions relative to the
// bounds' centre), lit by the default lights with a specular term.
Scene open_sphere() {
  Scene s = default_scene();
  s.has_camera = false;
  s.objects.clear();
  SceneObject o;
  o.name = "sphere";
  o.mesh = uv_sphere(9, 13);
  o.mesh.face_indices.resize(o.mesh.face_indices.size() - 3);
  o.mesh.face_offsets.pop_back();
  for (auto& p : o.mesh.positions) p = p * 0.8 + glm::dvec3(0.4, -0.2, 0.1);
  o.material.specular = rgb(0.6);
  o.material.shininess = 30;
  s.objects.push_back(std::move(o));
  return s;
}

OffscreenImage render_with(OffscreenBackend backend, const Scene& s, bool rgb32) {
  OffscreenSession session(backend, kW, kH);
  DriverProfile driver = session.renderer().driver();
  driver.rgb32_positions = rgb32;
  session.renderer().set_driver(driver);
  return session.render(s, {});
}

TEST_P(PulledPositions, OneTexelAndThreeTexelsDrawTheSamePixels) {
  const Scene s = open_sphere();
  const OffscreenImage three = render_with(GetParam(), s, false);
  const OffscreenImage one = render_with(GetParam(), s, true);
  EXPECT_NE(three.stats.variant.find("PV_NORMAL_BUFFER=1"), std::string::npos) << three.stats.variant;
  EXPECT_NE(three.stats.variant.find("PV_PULL_RGB32=0"), std::string::npos) << three.stats.variant;
  // Mesa's llvmpipe gives 4.5 core contexts on both paths, so the one-texel layout is used.
  EXPECT_NE(one.stats.variant.find("PV_PULL_RGB32=1"), std::string::npos) << one.stats.variant;
  EXPECT_FALSE(one.stats.effects.cull_back_faces);
  EXPECT_TRUE(one.rgb8 == three.rgb8) << "the two layouts drew different images";
  // Not a blank frame: the sphere covers the centre.
  const std::size_t centre = (std::size_t(kH / 2) * kW + kW / 2) * 3;
  EXPECT_NE(one.rgb8[centre] + one.rgb8[centre + 1] + one.rgb8[centre + 2],
            one.rgb8[0] + one.rgb8[1] + one.rgb8[2]);
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(PulledPositions);

}  // namespace
}  // namespace pulled_positions_test
}  // namespace pv
