// Specialised renders against the full shader on OSMesa and EGL: each effect on
// and off gives the same image on face interiors (within 1 level), culling
// only where proven, stats name what was skipped, variants compile once.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "backends.hpp"
#include "full_shader.hpp"
#include "gl/program_cache.hpp"
#include "planar_reference.hpp"
#include "render/offscreen_render.hpp"
#include "../support/cameras.hpp"

namespace pv {
namespace effects_render_test {
namespace {

constexpr int kW = 160, kH = 120;

// Cube [-1, 1]^3, outward; as quads, or as 12 triangles (the indexed upload path).
PolygonMesh cube(bool triangles) {
  PolygonMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({(i == 1 || i == 2 || i == 5 || i == 6) ? 1.0 : -1.0,
                           (i == 2 || i == 3 || i == 6 || i == 7) ? 1.0 : -1.0, i < 4 ? -1.0 : 1.0});
  const std::array<std::array<std::uint32_t, 4>, 6> faces{
      {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}}};
  for (const auto& f : faces) {
    if (!triangles) {
      m.add_face(f);
      continue;
    }
    const std::array<std::uint32_t, 3> a{f[0], f[1], f[2]}, b{f[0], f[2], f[3]};
    m.add_face(a);
    m.add_face(b);
  }
  return m;
}

Scene cube_scene(bool triangles = false) {
  Scene s;
  SceneObject o;
  o.name = "cube";
  o.mesh = cube(triangles);
  o.material.ambient = rgb(0.15, 0.1, 0.1);
  o.material.diffuse = rgb(0.7, 0.5, 0.3);
  o.material.specular = rgb(0.6);
  o.material.shininess = 20;
  s.objects.push_back(std::move(o));
  PhongLight l;
  l.position = {2.5, 3, 4};
  l.ambient = rgb(0.2);
  l.diffuse = rgb(1, 0.9, 0.8);
  l.specular = rgb(1);
  s.lights.push_back(l);
  s.has_camera = true;
  s.camera = test::aimed_at_origin({2.6, 2.1, 3.4}, 50, 30);
  s.background = rgb(0.05, 0.1, 0.15);
  return s;
}

bool skipped(const RenderStats& s, const std::string& name) {
  const auto& k = s.effects.skipped;
  return std::any_of(k.begin(), k.end(), [&](const SkippedEffect& e) { return e.effect == name; });
}

class EffectsRender : public ::testing::TestWithParam<OffscreenBackend> {
 protected:
  // special (with opt) against reference (the full shader, of ref_scene when given).
  RenderStats expect_same(const Scene& scene, const std::string& name, FrameOptions opt = {},
                          const Scene* ref_scene = nullptr) {
    OffscreenSession session(GetParam(), kW, kH);
    const Scene& rs = ref_scene ? *ref_scene : scene;
    const OffscreenImage full = test::render_full_shader(session, rs);
    const OffscreenImage special = session.render(scene, opt);
    test::PlanarReference ref = test::planar_reference(rs, kW, kH);
    const test::PlanarReference contract = ref;
    ref.rgb8 = full.rgb8;  // face ids from the CPU, colours from the full shader
    const test::PixelComparison cmp = test::compare_interiors(ref, special.rgb8);
    EXPECT_GT(cmp.face_pixels, kW * kH / 10) << name;
    std::string where;
    if (cmp.max_error > 1)
      where = test::write_failure_images(name + "_" + special.backend, ref, special.rgb8);
    EXPECT_LE(cmp.max_error, 1) << name << " on " << special.backend << ": at (" << cmp.worst_x << ","
                                << cmp.worst_y << ") variant " << special.stats.variant
                                << "; images: " << where;
    if (rs.render.shading == ShadingFrequency::Fragment) {  // the planar reference evaluates per fragment
      const test::PixelComparison c2 = test::compare_interiors(contract, full.rgb8);
      EXPECT_LE(c2.max_error, 1) << name << ": the full shader itself departs from the contract";
    }
    return special.stats;
  }
};

TEST_P(EffectsRender, EveryTermOnQuadsAndIndexedTriangles) {
  EXPECT_FALSE(skipped(expect_same(cube_scene(false), "all_terms_quads"), "specular"));
  EXPECT_FALSE(skipped(expect_same(cube_scene(true), "all_terms_triangles"), "specular"));
}

TEST_P(EffectsRender, SpecularSkippedForZeroMaterialOrLightOrSwitch) {
  Scene m = cube_scene(true);
  m.objects[0].material.specular = rgb(0);
  EXPECT_TRUE(skipped(expect_same(m, "no_material_specular"), "specular"));
  Scene l = cube_scene(true);
  l.lights[0].specular = rgb(0);
  EXPECT_TRUE(skipped(expect_same(l, "no_light_specular"), "specular"));
  FrameOptions off;
  off.terms.specular = false;  // the full shader of the same scene with m_s = 0 means the same
  EXPECT_TRUE(skipped(expect_same(cube_scene(true), "specular_switched_off", off, &m), "specular"));
}

TEST_P(EffectsRender, AmbientAndDiffuseOff) {
  Scene a = cube_scene(false);
  a.lights[0].ambient = rgb(0);
  EXPECT_TRUE(skipped(expect_same(a, "no_ambient"), "ambient"));
  Scene d = cube_scene(true);
  d.objects[0].material.diffuse = rgb(0);
  EXPECT_TRUE(skipped(expect_same(d, "no_diffuse"), "diffuse"));
}

TEST_P(EffectsRender, TwoLightsTwoSidedAndShadingFrequencies) {
  Scene s = cube_scene(true);
  PhongLight l2 = s.lights[0];
  l2.position = {-3, 1, 2};
  l2.specular = rgb(0.5, 0, 0);
  s.lights.push_back(l2);
  expect_same(s, "two_lights");
  s.render.two_sided = true;
  expect_same(s, "two_sided");
  s.render.two_sided = false;
  s.render.shading = ShadingFrequency::Vertex;
  expect_same(s, "per_vertex");
  s.render.shading = ShadingFrequency::Face;
  expect_same(s, "per_face");
}

TEST_P(EffectsRender, OneConvexPolygonSkipsTheDepthTest) {
  Scene s = cube_scene(false);
  PolygonMesh quad;
  const std::array<glm::dvec3, 4> p{glm::dvec3{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  quad.add_polygon(p);
  s.objects[0].mesh = quad;
  s.camera.eye = {0.3, 0.2, 3};
  const RenderStats st = expect_same(s, "single_quad");
  EXPECT_FALSE(st.effects.depth_test);
  EXPECT_TRUE(skipped(st, "depth-test"));
}

TEST_P(EffectsRender, ClosedMeshSeenFromOutsideCullsWithTheSameImage) {
  for (bool tri : {false, true}) {
    const RenderStats st = expect_same(cube_scene(tri), tri ? "cull_triangles" : "cull_quads");
    EXPECT_TRUE(st.effects.cull_back_faces) << st.effects.cull_reason;
  }
}

TEST_P(EffectsRender, OpenFlippedOrCameraInsideDoNotCull) {
  Scene open = cube_scene(false);
  open.objects[0].mesh.face_indices.resize(20);  // the last quad removed
  open.objects[0].mesh.face_offsets.pop_back();
  Scene flipped = cube_scene(false);
  std::reverse(flipped.objects[0].mesh.face_indices.begin(),
               flipped.objects[0].mesh.face_indices.begin() + 4);
  Scene inside = cube_scene(false);
  inside.camera.eye = {0.2, 0.1, 0.5};
  inside.camera.target = {0, 0, -1};
  inside.render.two_sided = false;
  OffscreenSession session(GetParam(), kW, kH);
  for (const Scene* s : {&open, &flipped, &inside}) {
    const RenderStats st = session.render(*s).stats;
    EXPECT_FALSE(st.effects.cull_back_faces) << st.effects.cull_reason;
  }
  expect_same(inside, "camera_inside");
}

TEST_P(EffectsRender, VariantCacheCompilesEachDefineSetOnce) {
  OffscreenSession session(GetParam(), kW, kH);
  const Scene s = cube_scene(true);
  session.render(s);
  const int first = session.renderer().stats().programs_compiled;
  session.render(s, {}, false);
  EXPECT_EQ(session.renderer().stats().programs_compiled, first);
  FrameOptions off;
  off.terms.specular = false;
  session.render(s, off, false);
  EXPECT_EQ(session.renderer().stats().programs_compiled, first + 1);  // a new define set
  session.render(s, {}, false);
  session.render(s, off, false);
  EXPECT_EQ(session.renderer().stats().programs_compiled, first + 1);  // both fetched from the cache
  EXPECT_EQ(session.renderer().programs().size(), std::size_t(first + 1));
}

TEST_P(EffectsRender, CompileFailureReportsTheLogAndTheDefines) {
  OffscreenSession session(GetParam(), kW, kH);
  const gl::ProgramSource bad{"broken",
                              {"void main() { gl_Position = vec4(0.0); }\n"},
                              {"out vec4 c; void main() { c = undefined_thing; }\n"}};
  try {
    session.renderer().programs().get(bad, {{"PV_TEST_DEFINE", "7"}});
    FAIL() << "the broken shader compiled";
  } catch (const gl::ShaderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("PV_TEST_DEFINE=7"), std::string::npos) << what;
    EXPECT_NE(what.find("undefined_thing"), std::string::npos) << what;  // the driver's log names it
  }
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(EffectsRender);

}  // namespace
}  // namespace effects_render_test
}  // namespace pv
