// The consuming upload (`render`'s single frame frees the CPU meshes while they
// go up) draws the pixels of the ordinary upload, bit for bit, and reports the
// same faces, triangles and bounds-dependent facts: for positions that are
// exactly floats (binary PLY and STL data; the float copies replace the
// doubles) and for positions that are not (decimal OBJ; the normals are made
// from the doubles first), with and without a shadow-map pass (its bounds).
#include <gtest/gtest.h>

#include "backends.hpp"
#include "geometry/uv_sphere.hpp"
#include "render/offscreen_render.hpp"

namespace pv {
namespace consuming_upload_test {
namespace {

class ConsumingUpload : public ::testing::TestWithParam<OffscreenBackend> {};

constexpr int kW = 80, kH = 60;

// v rounded to a float, through memory: in this file, at -O3, GCC 12 left the
// plain round trip double(float(v)) out of the code (the values stayed doubles).
double nearest_float(double v) {
  volatile float f = float(v);
  return f;
}

// Coordinates that are not exactly a float (one is enough to keep the doubles for the normals).
std::size_t non_float_coordinates(const Scene& s) {
  std::size_t n = 0;
  for (const auto& o : s.objects)
    for (const auto& p : o.mesh.positions)
      for (int k = 0; k < 3; ++k) n += nearest_float(p[k]) != p[k];
  return n;
}

// Two spheres off the origin (so positions relative to the bounds' centre
// differ from the stored ones), framed automatically; float_exact rounds
// every coordinate to a float.
Scene two_spheres(bool float_exact, bool shadows) {
  Scene s = default_scene();
  s.has_camera = false;
  s.objects.clear();
  for (int k = 0; k < 2; ++k) {
    SceneObject o;
    o.name = "sphere " + std::to_string(k);
    o.mesh = uv_sphere(7, 11);
    for (auto& p : o.mesh.positions)
      p = p * (0.7 + 0.3 * k) + glm::dvec3(1.3 * k + 0.1, 0.2 - 0.45 * k, 0.3 * k);
    if (float_exact)
      for (auto& p : o.mesh.positions) p = {nearest_float(p.x), nearest_float(p.y), nearest_float(p.z)};
    o.material.diffuse = rgb(0.7, 0.5, 0.3);
    o.material.specular = rgb(0.5);
    o.material.shininess = 20;
    s.objects.push_back(std::move(o));
  }
  s.render.shadows = shadows;
  s.render.shadow_method = ShadowMethod::Map;
  return s;
}

// As `render` draws above its analysis limits: one frame, nothing analysed. release: the scene is
// handed over (OffscreenSession::render_once), so the upload may consume it.
OffscreenImage render_once(OffscreenBackend backend, Scene& s, bool release) {
  OffscreenSession session(backend, kW, kH);
  DriverProfile driver = session.renderer().driver();
  driver.single_frame_full_analysis_faces = 0;
  driver.quick_proof_faces_per_pixel = 0;
  session.renderer().set_driver(driver);
  session.renderer().set_target(one_frame_target(kW, kH, false));
  return release ? session.render_once(std::move(s)) : session.render(s);
}

TEST_P(ConsumingUpload, SamePixelsAndStatsAsTheOrdinaryUpload) {
  for (const bool float_exact : {false, true})
    for (const bool shadows : {false, true}) {
      SCOPED_TRACE(std::string(float_exact ? "float-exact" : "not float-exact") +
                   (shadows ? ", shadow map" : ""));
      Scene kept = two_spheres(float_exact, shadows);
      if (float_exact) EXPECT_EQ(non_float_coordinates(kept), 0u);
      else EXPECT_GT(non_float_coordinates(kept), 0u);
      const OffscreenImage ref = render_once(GetParam(), kept, false);
      Scene consumed = kept;
      const OffscreenImage img = render_once(GetParam(), consumed, true);

      EXPECT_FALSE(ref.stats.upload_in_frame);
      EXPECT_TRUE(img.stats.upload_in_frame);  // the consuming path ran
      for (const auto& o : consumed.objects) {
        EXPECT_EQ(o.mesh.face_count(), 0u);
        EXPECT_TRUE(o.mesh.positions.empty());
      }
      EXPECT_TRUE(img.rgb8 == ref.rgb8) << "the images differ";
      EXPECT_EQ(img.stats.faces, scene_face_count(kept));
      EXPECT_EQ(img.stats.triangles, 2u * 2 * 7 * 11);  // 2 slices rings triangles per sphere
      EXPECT_EQ(img.stats.triangles, ref.stats.triangles);
      EXPECT_EQ(img.stats.variant, ref.stats.variant);
      EXPECT_EQ(img.stats.effects.needed, ref.stats.effects.needed);
      EXPECT_EQ(img.stats.effects.cull_reason, ref.stats.effects.cull_reason);
      EXPECT_EQ(img.stats.effects.shadows, shadows);
      // The depth report reads the scene's bounds.
      EXPECT_GT(ref.stats.depth.nearest, 0.0);
      EXPECT_EQ(img.stats.depth.nearest, ref.stats.depth.nearest);
      EXPECT_EQ(img.stats.depth.farthest, ref.stats.depth.farthest);
      EXPECT_EQ(img.stats.depth.nearest_resolution, ref.stats.depth.nearest_resolution);
      EXPECT_EQ(depth_summary(img.stats.depth), depth_summary(ref.stats.depth));
    }
}

// The renderer takes its driver profile from the context's GL_RENDERER, and
// reports each frame's plan: a scene handed over goes up consuming, one kept
// by the caller goes up kept. A profile set on one renderer stays its own.
TEST_P(ConsumingUpload, TheDriverIsTheContextsAndThePlanIsReported) {
  OffscreenSession session(GetParam(), kW, kH);
  const bool software = session.renderer().gl_description().find("llvmpipe") != std::string::npos;
  EXPECT_EQ(session.renderer().driver().name, software ? "llvmpipe" : "gpu");
  Scene s = two_spheres(true, false);
  const OffscreenImage kept = session.render(s);
  const OffscreenImage once = session.render_once(std::move(s));
  EXPECT_EQ(kept.stats.driver, session.renderer().driver().name);
  auto decision = [](const RenderStats& st, const std::string& key) {
    for (const auto& [k, v] : st.plan)
      if (k == key) return v;
    return std::string("(none)");
  };
  EXPECT_EQ(decision(kept.stats, "upload").rfind("kept: ", 0), 0u) << decision(kept.stats, "upload");
  EXPECT_EQ(decision(once.stats, "upload").rfind("consuming: ", 0), 0u) << decision(once.stats, "upload");
  EXPECT_EQ(decision(once.stats, "release_meshes"), "consumed by the upload");
  DriverProfile changed = session.renderer().driver();
  changed.leave_out_undrawn = false;
  session.renderer().set_driver(changed);
  OffscreenSession other(GetParam(), kW, kH);
  EXPECT_TRUE(other.renderer().driver().leave_out_undrawn);
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(ConsumingUpload);

}  // namespace
}  // namespace consuming_upload_test
}  // namespace pv
