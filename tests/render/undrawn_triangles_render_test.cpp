// A single consuming frame leaves out of its upload the triangles it draws
// nothing of whatever the rounding (geometry/undrawn_triangles.hpp): back
// faces where it culls them, triangles holding no pixel centre where it is
// single-sampled. Its image is the image of the upload that sends them all,
// byte for byte, on both backends and both depth mappings. The mesh: a dense
// sphere (sub-pixel triangles near its silhouette) run through by a second
// one, framed whole, and seen from close by (cut by the viewport); closed,
// and open (not culled). A frame with shadow passes sends everything, a
// multisampled one every front face; a second frame from a mesh uploaded so
// is refused.
#include <gtest/gtest.h>

#include <stdexcept>

#include "backends.hpp"
#include "mesh_builders.hpp"
#include "geometry/uv_sphere.hpp"
#include "render/offscreen_render.hpp"

namespace pv {
namespace undrawn_triangles_render_test {
namespace {

class UndrawnTriangles : public ::testing::TestWithParam<OffscreenBackend> {};

constexpr int kW = 320, kH = 240;

Scene two_spheres(bool open, bool close_up) {
  Scene s = default_scene();
  s.has_camera = close_up;
  s.camera.eye = {0.4, 0.3, 1.7};
  s.camera.target = {0.0, 0.0, 0.0};
  s.objects.resize(1);
  PolygonMesh& m = s.objects[0].mesh;
  m = uv_sphere(150, 300);  // 90,000 triangles, then 1,600
  test::append_scaled(m, uv_sphere(20, 40), 0.6, {0.5, 0.3, 0.5});
  if (open) test::drop_last_triangle(m);
  s.objects[0].material.diffuse = rgb(0.7, 0.5, 0.3);
  s.objects[0].material.specular = rgb(0.5);
  s.objects[0].material.shininess = 30;
  return s;
}

// One consuming frame, as `render` draws it.
OffscreenImage render_once(OffscreenBackend backend, const Scene& kept, bool leave_out,
                           bool classic = false) {
  OffscreenSession session(backend, kW, kH);
  DriverProfile driver = session.renderer().driver();
  driver.leave_out_undrawn = leave_out;
  session.renderer().set_driver(driver);
  if (classic) session.renderer().set_depth_mapping(DepthMapping::Classic);
  OffscreenImage img = session.render_once(Scene(kept), scene_frame_options(kept));
  EXPECT_TRUE(img.stats.upload_in_frame);
  return img;
}

TEST_P(UndrawnTriangles, SameImageWithoutThem) {
  for (const bool open : {false, true})
    for (const bool close_up : {false, true})
      for (const bool classic : {false, true}) {
        SCOPED_TRACE(std::string(open ? "open" : "closed") + (close_up ? ", close up" : ", framed") +
                     (classic ? ", classic depth" : ""));
        const Scene s = two_spheres(open, close_up);
        const std::size_t faces = s.objects[0].mesh.face_count();
        const OffscreenImage all = render_once(GetParam(), s, false, classic);
        const OffscreenImage fewer = render_once(GetParam(), s, true, classic);
        EXPECT_EQ(all.stats.effects.cull_back_faces, !open);
        EXPECT_EQ(all.stats.not_sent_back_faces + all.stats.not_sent_no_centre, 0u);
        // A sphere seen from outside turns more than half of itself away; framed whole, nearly all of that
        // goes.
        if (!open) EXPECT_GT(fewer.stats.not_sent_back_faces, (close_up ? 3 : 4) * faces / 10);
        else EXPECT_EQ(fewer.stats.not_sent_back_faces, 0u);
        // Framed whole, the 91,600 triangles fall on some ten thousand pixels: many boxes hold no centre
        // (a fifth at least, counting the back faces of the open mesh; a twentieth of a closed one's, the
        // back faces going first).
        EXPECT_TRUE(close_up || fewer.stats.not_sent_no_centre > faces / (open ? 5 : 20))
            << fewer.stats.not_sent_no_centre;
        EXPECT_EQ(fewer.stats.triangles, faces);
        ASSERT_EQ(fewer.rgb8.size(), all.rgb8.size());
        EXPECT_TRUE(fewer.rgb8 == all.rgb8) << "the images differ";
      }
}

TEST_P(UndrawnTriangles, ShadowedFramesSendEverythingMultisampledOnesEveryFrontFace) {
  Scene shadowed = two_spheres(false, false);
  shadowed.render.shadows = true;
  const OffscreenImage a = render_once(GetParam(), shadowed, true);
  EXPECT_EQ(a.stats.not_sent_back_faces + a.stats.not_sent_no_centre, 0u);
  Scene msaa = two_spheres(false, false);
  msaa.render.msaa_samples = 4;
  const OffscreenImage b = render_once(GetParam(), msaa, true);
  EXPECT_EQ(b.stats.not_sent_no_centre, 0u);
  EXPECT_GT(b.stats.not_sent_back_faces, 0u);
  const OffscreenImage c = render_once(GetParam(), msaa, false);
  EXPECT_TRUE(b.rgb8 == c.rgb8) << "the multisampled images differ";
}

TEST_P(UndrawnTriangles, AMeshUploadedForOneFrameIsNotDrawnAgain) {
  OffscreenSession session(GetParam(), kW, kH);
  Scene consumed = two_spheres(false, false);
  const FrameOptions opt = scene_frame_options(consumed);
  ASSERT_GT(session.render_once(std::move(consumed), opt).stats.not_sent_back_faces, 0u);
  EXPECT_THROW(session.render(consumed, scene_frame_options(consumed), false), std::logic_error);
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(UndrawnTriangles);

}  // namespace
}  // namespace undrawn_triangles_render_test
}  // namespace pv
