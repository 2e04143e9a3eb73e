// A large single frame drawn by two contexts (render/second_half.hpp) is the
// single draw's image, byte for byte. The mesh is two interpenetrating
// spheres, the second one's triangles last, so the helper's half is in front
// of the main context's half at some pixels and behind it at others; closed
// (back faces culled) and open (one triangle fewer: unculled). A frame that
// draws an overlay after its lit pass is not split.
#include <gtest/gtest.h>

#include "backends.hpp"
#include "mesh_builders.hpp"
#include "geometry/uv_sphere.hpp"
#include "render/offscreen_render.hpp"

namespace pv {
namespace second_half_test {
namespace {

class SecondHalfRender : public ::testing::TestWithParam<OffscreenBackend> {};

constexpr int kW = 160, kH = 120;

// Small meshes split, in small chunks (so the split point falls inside the second sphere), restored after.
struct SmallSplits {
  SmallSplits() {
    SecondHalf::set_min_triangles(1000);
    GpuMesh::set_draw_chunk(512);
  }
  ~SmallSplits() {
    SecondHalf::set_min_triangles(8'000'000);
    GpuMesh::set_draw_chunk(0);
  }
};

// Sphere A, then sphere B (smaller, pushed towards the eye and aside), in one
// mesh; first_only keeps sphere A alone.
Scene interpenetrating(bool open, bool first_only = false) {
  Scene s = default_scene();
  s.has_camera = false;
  s.objects.resize(1);
  PolygonMesh& m = s.objects[0].mesh;
  m = uv_sphere(30, 60);
  if (!first_only) test::append_scaled(m, uv_sphere(30, 60), 0.7, {0.5, 0.2, 0.6});
  if (open) test::drop_last_triangle(m);
  s.objects[0].material.diffuse = rgb(0.7, 0.5, 0.3);
  s.objects[0].material.specular = rgb(0.5);
  s.objects[0].material.shininess = 20;
  return s;
}

OffscreenImage render(OffscreenBackend backend, const Scene& s, bool split) {
  OffscreenSession session(backend, kW, kH);
  FrameOptions opt = scene_frame_options(s);
  if (split) opt.second_half = &session.second_half();
  return session.render(s, opt);
}

std::size_t differing_pixels(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < a.size() && i + 2 < b.size(); i += 3)
    n += a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2];
  return n;
}

TEST_P(SecondHalfRender, TwoContextsDrawTheSingleDrawsImage) {
  const SmallSplits small;
  for (const bool open : {false, true}) {
    const Scene s = interpenetrating(open);
    const OffscreenImage one = render(GetParam(), s, false);
    const OffscreenImage two = render(GetParam(), s, true);
    EXPECT_EQ(one.stats.second_half_triangles, 0u);
    EXPECT_GT(two.stats.second_half_triangles, 0u) << "open " << open;
    EXPECT_LT(two.stats.second_half_triangles, s.objects[0].mesh.face_count() / 2);  // the helper takes fewer
    EXPECT_EQ(two.stats.effects.cull_back_faces, !open);
    ASSERT_EQ(two.rgb8.size(), one.rgb8.size());
    EXPECT_EQ(differing_pixels(two.rgb8, one.rgb8), 0u) << "open " << open;
    // The second sphere shows: without the helper's pixels the image would be sphere A's.
    const OffscreenImage a = render(GetParam(), interpenetrating(open, true), false);
    EXPECT_GT(differing_pixels(one.rgb8, a.rgb8), 500u);
  }
}

TEST_P(SecondHalfRender, FramesThatDrawAfterTheLitPassAreNotSplit) {
  const SmallSplits small;
  Scene s = interpenetrating(false);
  s.render.show_normals = true;
  EXPECT_EQ(render(GetParam(), s, true).stats.second_half_triangles, 0u);
  s.render.show_normals = false;
  s.render.show_edges = true;
  EXPECT_EQ(render(GetParam(), s, true).stats.second_half_triangles, 0u);
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(SecondHalfRender);

}  // namespace
}  // namespace second_half_test
}  // namespace pv
