// Polygon meshes go up indexed, cut into triangles that carry their
// polygon's normal (geometry/face_cut.hpp), as triangle meshes do: in
// `render`'s single frame (the consuming upload) and in the upload that keeps
// the mesh (the viewer's), the same image byte for byte. Against the flat
// vertex buffer (the upload that keeps the mesh, told to send them flat): the
// same triangles, so the same pixels covered, and the same colours but where
// the two encodings of one normal round a channel differently (at most one level). With the triangles the
// frame draws nothing of left out (geometry/undrawn_triangles.hpp), each keeping its polygon's normal: the
// image of the upload that sends them all, byte for byte. The scene: a bumpy quad sphere (most quads not
// planar, triangles at the poles) and a prism with concave hexagonal caps.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>
#include <cstdlib>

#include "backends.hpp"
#include "mesh_builders.hpp"
#include "geometry/flat_vertex_buffer.hpp"
#include "render/offscreen_render.hpp"

namespace pv {
namespace polygon_upload_test {
namespace {

class PolygonUpload : public ::testing::TestWithParam<OffscreenBackend> {};

constexpr int kW = 200, kH = 150;

Scene polygons() {
  Scene s = default_scene();
  s.has_camera = false;  // framed automatically
  s.objects.resize(2);
  s.objects[0].mesh = test::quad_sphere(40, 80, 0.03);
  s.objects[1].mesh = test::l_prism(0.6);
  for (auto& p : s.objects[1].mesh.positions)
    p = glm::dvec3(1.3 + 0.4 * p.x - 0.2 * p.z, 0.4 * p.y, 0.3 * p.z + 0.2 * p.x);
  for (auto& o : s.objects) {
    o.material.diffuse = rgb(0.7, 0.5, 0.3);
    o.material.specular = rgb(0.5);
    o.material.shininess = 30;
  }
  return s;
}

// polygon triangles: a face of k corners gives k - 2.
std::size_t triangles_of(const Scene& s) {
  std::size_t n = 0;
  for (const auto& o : s.objects) n += o.mesh.face_indices.size() - 2 * o.mesh.face_count();
  return n;
}

// consume false, flat true: the upload that keeps the mesh sends polygons flat.
OffscreenImage render_once(OffscreenBackend backend, const Scene& kept, bool consume, bool leave_out = true,
                           bool flat = false) {
  OffscreenSession session(backend, kW, kH);
  DriverProfile driver = session.renderer().driver();
  driver.index_polygons_when_kept = !flat;
  driver.leave_out_undrawn = leave_out;
  session.renderer().set_driver(driver);
  const FrameOptions opt = scene_frame_options(kept);
  return consume ? session.render_once(Scene(kept), opt) : session.render(kept, opt);
}

TEST_P(PolygonUpload, IndexedAsTheFlatBufferDrawsThem) {
  const Scene s = polygons();
  const OffscreenImage flat = render_once(GetParam(), s, false, true, true);
  const OffscreenImage indexed = render_once(GetParam(), s, true, false);
  const OffscreenImage kept = render_once(GetParam(), s, false);
  EXPECT_FALSE(flat.stats.upload_in_frame);
  EXPECT_TRUE(indexed.stats.upload_in_frame);
  EXPECT_FALSE(kept.stats.upload_in_frame);
  EXPECT_EQ(flat.stats.variant.find("PV_NORMAL_BUFFER=1"), std::string::npos) << flat.stats.variant;
  EXPECT_NE(indexed.stats.variant.find("PV_NORMAL_BUFFER=1"), std::string::npos) << indexed.stats.variant;
  EXPECT_NE(kept.stats.variant.find("PV_NORMAL_BUFFER=1"), std::string::npos) << kept.stats.variant;
  EXPECT_EQ(indexed.stats.triangles, triangles_of(s));
  EXPECT_EQ(flat.stats.triangles, triangles_of(s));
  EXPECT_EQ(kept.stats.triangles, triangles_of(s));
  EXPECT_TRUE(kept.rgb8 == indexed.rgb8) << "the two indexed uploads drew different images";
  EXPECT_EQ(indexed.stats.effects.cull_back_faces, flat.stats.effects.cull_back_faces);
  ASSERT_EQ(indexed.rgb8.size(), flat.rgb8.size());
  const std::array<unsigned char, 3> bg = {indexed.rgb8[0], indexed.rgb8[1], indexed.rgb8[2]};
  std::size_t covered = 0, differ = 0;
  int worst = 0;
  for (std::size_t i = 0; i < flat.rgb8.size(); i += 3) {
    const bool a = !std::equal(bg.begin(), bg.end(), &flat.rgb8[i]),
               b = !std::equal(bg.begin(), bg.end(), &indexed.rgb8[i]);
    ASSERT_EQ(a, b) << "pixel " << i / 3 << " covered by one upload only";
    covered += a;
    bool d = false;
    for (int k = 0; k < 3; ++k) {
      const int diff = std::abs(int(flat.rgb8[i + k]) - int(indexed.rgb8[i + k]));
      worst = std::max(worst, diff);
      d = d || diff;
    }
    differ += d;
  }
  EXPECT_GT(covered, std::size_t(kW * kH / 10));
  EXPECT_LE(worst, 1);
  EXPECT_LT(differ, covered / 20) << differ << " of " << covered;
}

TEST_P(PolygonUpload, LeftOutTrianglesKeepTheirPolygonsNormals) {
  const Scene s = polygons();
  const OffscreenImage all = render_once(GetParam(), s, true, false);
  const OffscreenImage fewer = render_once(GetParam(), s, true, true);
  EXPECT_TRUE(fewer.stats.effects.cull_back_faces) << "both meshes are closed and outward";
  EXPECT_GT(fewer.stats.not_sent_back_faces, triangles_of(s) / 3);
  EXPECT_GT(fewer.stats.not_sent_no_centre, 0u);
  EXPECT_EQ(fewer.stats.triangles, triangles_of(s));
  EXPECT_TRUE(fewer.rgb8 == all.rgb8) << "the images differ";
}

// Faces the flat buffer's fast path refuses, which send it down its general
// path: a pentagon with a corner listed twice, a quad with a collapsed edge, a
// quad folded over seen along its normal, at a few sizes (some below a pixel,
// some that go for want of a pixel centre), among plain squares. Indexed, they
// are drawn as the general path draws them, with or without the frame's test.
TEST_P(PolygonUpload, RefusedFacesAsTheGeneralPathDrawsThem) {
  Scene s = polygons();
  s.objects.resize(1);
  SceneObject sheet = s.objects[0];
  sheet.mesh = PolygonMesh{};
  for (int k = 0; k < 60; ++k)
    for (int i = 0; i < 4; ++i) {  // one face of each kind in a cell of its own: none overlaps another
      const double e = 0.004 * (1 + k % 20);
      const glm::dvec3 o(-1.0 + 0.1 * (k % 20), -1.3 + 0.1 * (4 * (k / 20) + i), 1.2);
      const glm::dvec3 x(e, 0, 0), y(0, e, 0), z(0, 0, e);
      using P = std::vector<glm::dvec3>;
      const P faces[4] = {{o, o + x, o + x, o + x + y, o + y},                // a corner twice
                          {o, o + x, o + x + y, o + x + y},                   // an edge collapsed
                          {o, o + x + y + 0.1 * z, o + x, o + y + 0.05 * z},  // folded over
                          {o, o + x, o + x + y, o + y}};
      sheet.mesh.add_polygon(faces[i]);
    }
  s.objects.push_back(sheet);
  FlatVertexBuffer general;
  build_flat_vertex_buffer(s.objects[1].mesh, glm::dvec3(0.0), general);
  const std::size_t sheet_triangles = general.triangle_count();
  ASSERT_LT(sheet_triangles, 60u * (3 + 2 + 2 + 2)) << "the general path gives some faces fewer";
  const OffscreenImage flat = render_once(GetParam(), s, false, true, true);
  const OffscreenImage all = render_once(GetParam(), s, true, false);
  const OffscreenImage fewer = render_once(GetParam(), s, true, true);
  const OffscreenImage kept = render_once(GetParam(), s, false);
  EXPECT_EQ(flat.stats.variant.find("PV_NORMAL_BUFFER=1"), std::string::npos) << "sent flat";
  EXPECT_NE(all.stats.variant.find("PV_NORMAL_BUFFER=1"), std::string::npos) << "indexed, not sent flat";
  EXPECT_NE(kept.stats.variant.find("PV_NORMAL_BUFFER=1"), std::string::npos) << "indexed, not sent flat";
  EXPECT_TRUE(kept.rgb8 == all.rgb8) << "the two indexed uploads drew different images";
  const std::size_t drawn =
      s.objects[0].mesh.face_indices.size() - 2 * s.objects[0].mesh.face_count() + sheet_triangles;
  EXPECT_EQ(flat.stats.triangles, drawn);
  EXPECT_EQ(all.stats.triangles, drawn);
  EXPECT_EQ(kept.stats.triangles, drawn);
  // A face left out whole, before its cut, counts its corners less two.
  EXPECT_GE(fewer.stats.triangles, drawn);
  EXPECT_LE(fewer.stats.triangles, triangles_of(s));
  EXPECT_GT(fewer.stats.not_sent_no_centre, 0u);
  EXPECT_TRUE(fewer.rgb8 == all.rgb8) << "the images differ";
  ASSERT_EQ(flat.rgb8.size(), all.rgb8.size());
  int worst = 0;
  for (std::size_t i = 0; i < flat.rgb8.size(); ++i)
    worst = std::max(worst, std::abs(int(flat.rgb8[i]) - int(all.rgb8[i])));
  EXPECT_LE(worst, 1);
}

// The viewer keeps its upload across frames: a polygon mesh that goes up
// indexed and is then drawn per vertex (the flat buffer built beside it), then
// per fragment again, draws what it drew first. The mesh's faces send the flat
// buffer down its general path: a folded quad, and a triangle closed on its
// first corner, which both cuts draw as nothing.
TEST_P(PolygonUpload, AShadingChangeAndBackDrawsTheSameImage) {
  Scene s = polygons();
  s.objects.resize(1);
  using P = std::vector<glm::dvec3>;
  PolygonMesh& m = s.objects[0].mesh;
  m.add_polygon(P{{0, 0, 1.3}, {0.2, 0.2, 1.32}, {0.2, 0, 1.3}, {0, 0.2, 1.31}});
  m.add_polygon(P{{0, 0, 1.3}, {0.1, 0, 1.3}, {0, 0, 1.3}});
  FlatVertexBuffer general;
  build_flat_vertex_buffer(m, glm::dvec3(0.0), general);
  OffscreenSession session(GetParam(), kW, kH);
  const FrameOptions opt = scene_frame_options(s);
  const OffscreenImage first = session.render(s, opt);
  EXPECT_NE(first.stats.variant.find("PV_NORMAL_BUFFER=1"), std::string::npos) << "indexed";
  EXPECT_EQ(first.stats.triangles, general.triangle_count()) << "the flat buffer's count";
  s.render.shading = ShadingFrequency::Vertex;
  const OffscreenImage per_vertex = session.render(s, opt, false);
  EXPECT_EQ(per_vertex.stats.variant.find("PV_NORMAL_BUFFER=1"), std::string::npos) << "flat";
  EXPECT_FALSE(per_vertex.rgb8 == first.rgb8) << "per vertex shades otherwise";
  s.render.shading = ShadingFrequency::Fragment;
  const OffscreenImage again = session.render(s, opt, false);
  EXPECT_EQ(again.stats.triangles, first.stats.triangles);
  EXPECT_TRUE(again.rgb8 == first.rgb8) << "the images differ";
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(PolygonUpload);

}  // namespace
}  // namespace polygon_upload_test
}  // namespace pv
