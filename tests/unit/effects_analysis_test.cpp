// The GL-free effect analysis: which terms a scene needs, depth test, and the back-face culling proof.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "geometry/flat_vertex_buffer.hpp"
#include "geometry/orientation.hpp"
#include "analysis/effects.hpp"
#include "analysis/inside_mesh.hpp"

namespace pv {
namespace effects_analysis_test {
namespace {

// A cube [-1, 1]^3 whose quads wind counter-clockwise seen from outside.
PolygonMesh cube() {
  PolygonMesh m;
  for (int i = 0; i < 8; ++i) {
    const double x = (i == 1 || i == 2 || i == 5 || i == 6) ? 1 : -1;
    const double y = (i == 2 || i == 3 || i == 6 || i == 7) ? 1 : -1;
    m.positions.push_back({x, y, i < 4 ? -1.0 : 1.0});
  }
  const std::array<std::array<std::uint32_t, 4>, 6> faces{
      {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}}};
  for (const auto& f : faces) m.add_face(f);
  return m;
}

PhongLight light(rgb ambient, rgb diffuse, rgb specular) {
  PhongLight l;
  l.position = {0, 5, 5};
  l.ambient = ambient;
  l.diffuse = diffuse;
  l.specular = specular;
  return l;
}

Scene scene_with(PolygonMesh mesh, rgb material_specular, rgb light_specular) {
  Scene s;
  SceneObject o;
  o.name = "cube";
  o.mesh = std::move(mesh);
  o.material.ambient = rgb(0.1);
  o.material.diffuse = rgb(0.7);
  o.material.specular = material_specular;
  o.material.shininess = 16;
  s.objects.push_back(std::move(o));
  s.lights.push_back(light(rgb(0.2), rgb(1), light_specular));
  s.has_camera = true;
  s.camera.eye = {3, 2, 6};
  s.camera.near_plane = 0.1;
  return s;
}

bool skipped(const EffectSet& e, const std::string& name) {
  return std::any_of(e.skipped.begin(), e.skipped.end(),
                     [&](const SkippedEffect& k) { return k.effect == name; });
}
bool needed(const EffectSet& e, const std::string& name) {
  return std::find(e.needed.begin(), e.needed.end(), name) != e.needed.end();
}

TEST(EffectsTerms, SpecularSkippedWhenEveryMaterialSpecularIsZero) {
  const EffectSet e = analyze_effects(scene_with(cube(), rgb(0), rgb(1)));
  EXPECT_FALSE(e.specular);
  EXPECT_TRUE(skipped(e, "specular"));
  EXPECT_TRUE(e.diffuse && e.ambient);
}

TEST(EffectsTerms, SpecularSkippedWhenEveryLightSpecularIsZero) {
  EXPECT_TRUE(skipped(analyze_effects(scene_with(cube(), rgb(0.5), rgb(0))), "specular"));
}

TEST(EffectsTerms, SpecularSkippedWhenSwitchedOff) {
  PhongTerms t;
  t.specular = false;
  const EffectSet e = analyze_effects(scene_with(cube(), rgb(0.5), rgb(1)), t);
  ASSERT_TRUE(skipped(e, "specular"));
  const auto it =
      std::find_if(e.skipped.begin(), e.skipped.end(), [](auto& k) { return k.effect == "specular"; });
  EXPECT_EQ(it->reason, "switched off");
}

TEST(EffectsTerms, SpecularNeededOtherwise) {
  const EffectSet e = analyze_effects(scene_with(cube(), rgb(0.5), rgb(1)));
  EXPECT_TRUE(e.specular);
  EXPECT_TRUE(needed(e, "specular"));
  EXPECT_FALSE(skipped(e, "specular"));
}

TEST(EffectsTerms, ChannelsMustMeet) {
  // m_s * l_s is zero in every channel when red meets blue; non-zero when both have red.
  EXPECT_FALSE(analyze_effects(scene_with(cube(), rgb(1, 0, 0), rgb(0, 0, 1))).specular);
  EXPECT_TRUE(analyze_effects(scene_with(cube(), rgb(1, 0, 0), rgb(0.3, 0, 1))).specular);
}

TEST(EffectsTerms, FullShaderKeepsEveryTerm) {
  const EffectSet e = analyze_effects(scene_with(cube(), rgb(0), rgb(0)), {}, true);
  EXPECT_TRUE(e.ambient && e.diffuse && e.specular && e.depth_test);
  EXPECT_FALSE(e.cull_back_faces);
}

TEST(InsideMesh, OctantSolidAngleIsAnEighthOfTheSphere) {
  const double w = triangle_solid_angle({1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  EXPECT_NEAR(w, 4 * std::numbers::pi / 8, 1e-12);  // normal (1,1,1) points away from the origin: positive
  EXPECT_NEAR(triangle_solid_angle({1, 0, 0}, {0, 0, 1}, {0, 1, 0}), -w, 1e-12);
}

TEST(InsideMesh, WindingNumberOfACube) {
  const PolygonMesh m = cube();
  EXPECT_NEAR(relate_point_to_mesh(m, {0.2, -0.3, 0.4}).winding, 1.0, 1e-12);
  EXPECT_NEAR(relate_point_to_mesh(m, {3, 0.5, 0}).winding, 0.0, 1e-12);
  EXPECT_NEAR(relate_point_to_mesh(m, {0.99, 0.99, -0.99}).winding, 1.0, 1e-9);
}

TEST(InsideMesh, DistanceToTheSurface) {
  const PolygonMesh m = cube();
  EXPECT_NEAR(relate_point_to_mesh(m, {3, 0.5, 0}).min_distance, 2.0, 1e-12);           // to the face x = 1
  EXPECT_NEAR(relate_point_to_mesh(m, {2, 2, 2}).min_distance, std::sqrt(3.0), 1e-12);  // to the corner
  EXPECT_NEAR(relate_point_to_mesh(m, {0, 0, 0.5}).min_distance, 0.5, 1e-12);           // inside, to z = 1
  EXPECT_NEAR(point_triangle_distance({0, 0, 2}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}), 2.0, 1e-15);
  EXPECT_NEAR(point_triangle_distance({2, 2, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}), std::sqrt(4.5), 1e-12);
}

TEST(EffectsCulling, NearRectangleReach) {
  Camera c;
  c.fov_y_deg = 90;  // tan(45 deg) = 1: corners at (+-aspect, +-1, -1) times near
  c.near_plane = 2;
  EXPECT_NEAR(near_rectangle_reach(c, 1.0), 2 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(near_rectangle_reach(c, 2.0), 2 * std::sqrt(6.0), 1e-12);
}

EffectSet with_geometry(const Scene& s) {
  return analyze_effects(s, {}, false, analyze_geometry(s), s.camera, 16.0 / 9.0);
}

TEST(EffectsCulling, ClosedOutwardMeshSeenFromOutsideCulls) {
  const EffectSet e = with_geometry(scene_with(cube(), rgb(0.5), rgb(1)));
  EXPECT_TRUE(e.cull_back_faces) << e.cull_reason;
}

// A cube of six quads listed closed and outward, its corners moved so that face
// 2's quad folds over seen along its normal: drawn as one triangle of its two,
// the surface drawn has a hole there.
PolygonMesh cube_with_a_folded_quad() {
  PolygonMesh m;
  m.positions = {{0.049, 0.536, 0.140},  {1.236, 0.166, -0.137}, {0.188, 1.586, 0.128},
                 {0.719, 1.185, -0.154}, {0.508, -0.567, 1.887}, {0.459, -0.198, 1.824},
                 {-0.070, 1.163, 1.896}, {0.742, 1.066, 1.972}};
  const std::uint32_t f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                 {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : f) m.add_face(q);
  return m;
}

TEST(EffectsCulling, AClosedMeshDrawnWithAHoleDoesNotCull) {
  const PolygonMesh m = cube_with_a_folded_quad();
  ASSERT_TRUE(analyze_orientation(m).closed_consistent_outward) << "closed and outward as listed";
  FlatVertexBuffer b;
  build_flat_vertex_buffer(m, glm::dvec3(0.0), b);
  ASSERT_EQ(b.triangle_count(), 11u) << "one quad drawn as one triangle";
  Scene s = scene_with(m, rgb(0.5), rgb(1));
  s.camera.eye = {0.5, 0.5, 8};
  s.camera.target = {0.5, 0.5, 0.9};
  const EffectSet e = with_geometry(s);
  EXPECT_FALSE(e.cull_back_faces);
  EXPECT_NE(e.cull_reason.find("drawn as fewer triangles than its corners less two"), std::string::npos)
      << e.cull_reason;
}

TEST(EffectsCulling, EyeInsideTheBoxButOutsideTheMeshCulls) {
  // Two cubes, x in [-1, 1] and [3, 5], in one mesh: the eye at x = 2 is inside
  // the bounding box, so the winding number and the surface distance decide.
  PolygonMesh m = cube();
  const PolygonMesh second = cube();
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (const auto& p : second.positions) m.positions.push_back(p + glm::dvec3(4, 0, 0));
  for (std::size_t f = 0; f < second.face_count(); ++f) {
    std::vector<std::uint32_t> idx(second.face(f).begin(), second.face(f).end());
    for (auto& i : idx) i += base;
    m.add_face(idx);
  }
  Scene s = scene_with(m, rgb(0.5), rgb(1));
  s.camera.eye = {2, 0, 0};
  s.camera.target = {2, 0, -1};
  s.camera.near_plane = 0.1;  // reach about 0.13, the surface is 1 away
  EXPECT_TRUE(with_geometry(s).cull_back_faces) << with_geometry(s).cull_reason;
  s.camera.eye = {4, 0, 0};  // inside the second cube
  EXPECT_FALSE(with_geometry(s).cull_back_faces);
}

TEST(EffectsCulling, OpenMeshDoesNotCull) {
  PolygonMesh m = cube();
  m.face_indices.resize(m.face_indices.size() - 4);
  m.face_offsets.pop_back();
  const EffectSet e = with_geometry(scene_with(m, rgb(0.5), rgb(1)));
  EXPECT_FALSE(e.cull_back_faces);
  EXPECT_NE(e.cull_reason.find("open"), std::string::npos) << e.cull_reason;
}

TEST(EffectsCulling, OneFlippedFaceDoesNotCull) {
  PolygonMesh m = cube();
  std::reverse(m.face_indices.begin(), m.face_indices.begin() + 4);
  const EffectSet e = with_geometry(scene_with(m, rgb(0.5), rgb(1)));
  EXPECT_FALSE(e.cull_back_faces);
  EXPECT_NE(e.cull_reason.find("inconsistent"), std::string::npos) << e.cull_reason;
}

TEST(EffectsCulling, InwardMeshDoesNotCull) {
  PolygonMesh m = cube();
  for (std::size_t f = 0; f < m.face_count(); ++f)
    std::reverse(m.face_indices.begin() + m.face_offsets[f], m.face_indices.begin() + m.face_offsets[f + 1]);
  EXPECT_FALSE(with_geometry(scene_with(m, rgb(0.5), rgb(1))).cull_back_faces);
}

TEST(EffectsCulling, CameraInsideDoesNotCull) {
  Scene s = scene_with(cube(), rgb(0.5), rgb(1));
  s.camera.eye = {0.2, 0.1, 0.3};
  s.camera.near_plane = 0.01;
  const EffectSet e = with_geometry(s);
  EXPECT_FALSE(e.cull_back_faces);
  EXPECT_NE(e.cull_reason.find("contains the camera"), std::string::npos) << e.cull_reason;
}

TEST(EffectsCulling, NearPlaneCuttingTheMeshDoesNotCull) {
  Scene s = scene_with(cube(), rgb(0.5), rgb(1));
  s.camera.eye = {0, 0, 1.2};  // outside, 0.2 from the face z = 1
  s.camera.target = {0, 0, 0};
  s.camera.near_plane = 0.5;
  const EffectSet e = with_geometry(s);
  EXPECT_FALSE(e.cull_back_faces);
  EXPECT_NE(e.cull_reason.find("near plane"), std::string::npos) << e.cull_reason;
}

TEST(EffectsCulling, TwoSidedLightingDoesNotCull) {
  Scene s = scene_with(cube(), rgb(0.5), rgb(1));
  s.render.two_sided = true;
  EXPECT_FALSE(with_geometry(s).cull_back_faces);
}

TEST(EffectsDepth, OnePlanarConvexPolygonNeedsNoDepthTest) {
  PolygonMesh quad;
  const std::array<glm::dvec3, 4> p{glm::dvec3{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  quad.add_polygon(p);
  Scene s = scene_with(quad, rgb(0.5), rgb(1));
  EXPECT_FALSE(with_geometry(s).depth_test);
  EXPECT_TRUE(skipped(with_geometry(s), "depth-test"));
  s.render.show_normals = true;  // the overlay is depth-tested against the surface
  EXPECT_TRUE(with_geometry(s).depth_test);
  EXPECT_TRUE(with_geometry(scene_with(cube(), rgb(0.5), rgb(1))).depth_test);
  EXPECT_TRUE(analyze_effects(scene_with(quad, rgb(0.5), rgb(1))).depth_test);  // no facts: conservative
}

}  // namespace
}  // namespace effects_analysis_test
}  // namespace pv
