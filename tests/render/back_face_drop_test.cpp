// A single consuming frame that culls back faces leaves the triangles it
// certainly culls out of the upload (geometry/back_faces.hpp): its image is
// the image of the upload that sends them all, byte for byte, on both
// backends and both depth mappings. The meshes: a dense sphere (sub-pixel
// triangles along its silhouette) run through by a second one, framed whole,
// and seen from close by (cut by the viewport). A frame that does not cull
// (an open mesh) or draws shadow passes sends everything; a second frame from
// a mesh uploaded so is refused.
#include <gtest/gtest.h>

#include <stdexcept>

#include "backends.hpp"
#include "geometry/uv_sphere.hpp"
#include "render/offscreen_render.hpp"

namespace pv {
namespace {

class BackFaceDrop : public ::testing::TestWithParam<OffscreenBackend> {};

constexpr int kW = 320, kH = 240;

Scene two_spheres(bool open, bool close_up) {
  Scene s = default_scene();
  s.has_camera = close_up;
  s.camera.eye = {0.4, 0.3, 1.7};
  s.camera.target = {0.0, 0.0, 0.0};
  s.objects.resize(1);
  PolygonMesh& m = s.objects[0].mesh;
  m = uv_sphere(150, 300);  // 90,000 triangles
  const PolygonMesh b = uv_sphere(20, 40);
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (const glm::dvec3& p : b.positions) m.positions.push_back(p * 0.6 + glm::dvec3(0.5, 0.3, 0.5));
  for (std::size_t f = 0; f < b.face_count(); ++f) {
    std::vector<std::uint32_t> idx;
    for (const std::uint32_t i : b.face(f)) idx.push_back(base + i);
    m.add_face(idx);
  }
  if (open) {
    m.face_indices.resize(m.face_indices.size() - 3);
    m.face_offsets.pop_back();
  }
  s.objects[0].material.diffuse = rgb(0.7, 0.5, 0.3);
  s.objects[0].material.specular = rgb(0.5);
  s.objects[0].material.shininess = 30;
  return s;
}

// One consuming frame, as `render` draws it.
OffscreenImage render_once(OffscreenBackend backend, const Scene& kept, bool drop, bool classic = false) {
  OffscreenSession session(backend, kW, kH);
  session.renderer().set_drop_back_faces(drop);
  if (classic) session.renderer().set_depth_mapping(DepthMapping::Classic);
  Scene consumed = kept;
  FrameOptions opt = scene_frame_options(kept);
  opt.release_geometry = &consumed;
  OffscreenImage img = session.render(consumed, opt);
  EXPECT_TRUE(img.stats.upload_in_frame);
  return img;
}

TEST_P(BackFaceDrop, SameImageWithoutTheCertainBackFaces) {
  for (const bool close_up : {false, true})
    for (const bool classic : {false, true}) {
      SCOPED_TRACE(std::string(close_up ? "close up" : "framed") + (classic ? ", classic depth" : ""));
      const Scene s = two_spheres(false, close_up);
      const std::size_t faces = s.objects[0].mesh.face_count();
      const OffscreenImage all = render_once(GetParam(), s, false, classic);
      const OffscreenImage fewer = render_once(GetParam(), s, true, classic);
      EXPECT_TRUE(all.stats.effects.cull_back_faces);
      EXPECT_EQ(all.stats.dropped_back_faces, 0u);
      // A sphere seen from outside turns more than half of itself away; framed whole, nearly all of that
      // goes.
      EXPECT_GT(fewer.stats.dropped_back_faces, (close_up ? 3 : 4) * faces / 10);
      EXPECT_EQ(fewer.stats.triangles, faces);
      ASSERT_EQ(fewer.rgb8.size(), all.rgb8.size());
      EXPECT_TRUE(fewer.rgb8 == all.rgb8) << "the images differ";
    }
}

TEST_P(BackFaceDrop, FramesThatDoNotCullOrDrawShadowsSendEverything) {
  const Scene open = two_spheres(true, false);
  const OffscreenImage img = render_once(GetParam(), open, true);
  EXPECT_FALSE(img.stats.effects.cull_back_faces);
  EXPECT_EQ(img.stats.dropped_back_faces, 0u);
  Scene shadowed = two_spheres(false, false);
  shadowed.render.shadows = true;
  EXPECT_EQ(render_once(GetParam(), shadowed, true).stats.dropped_back_faces, 0u);
}

TEST_P(BackFaceDrop, AMeshUploadedForOneFrameIsNotDrawnAgain) {
  OffscreenSession session(GetParam(), kW, kH);
  Scene consumed = two_spheres(false, false);
  FrameOptions opt = scene_frame_options(consumed);
  opt.release_geometry = &consumed;
  ASSERT_GT(session.render(consumed, opt).stats.dropped_back_faces, 0u);
  EXPECT_THROW(session.render(consumed, scene_frame_options(consumed), false), std::logic_error);
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(BackFaceDrop);

}  // namespace
}  // namespace pv
