// The frame's plan without a context (analysis/frame_plan.hpp): each decision
// against what the driver profile's sizes and the target's facts give by hand.
#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <map>

#include <glm/vec4.hpp>

#include "analysis/frame_plan.hpp"
#include "lighting_builders.hpp"

namespace pv {
namespace frame_plan_test {
namespace {

using test::grey_material;
using test::white_light;

constexpr auto cube = &test::cube_object;
constexpr auto square = &test::square_object;

Scene lit(Scene s) {
  s.lights.push_back(white_light({4, 3, 5}, 0.2, 1, 1));
  s.has_camera = true;
  s.camera.eye = {3, -6, 5};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.camera.near_plane = 0.5;
  s.camera.far_plane = 50;
  return s;
}

Scene one_cube() {
  Scene s;
  s.objects.push_back(cube("box", {0, 0, 0}, 1));
  return lit(s);
}

// What a frame of scene s into a 64 x 48 float depth buffer with an 8-bit
// stencil of its own framebuffer knows, the meshes kept and indexed.
struct Frame {
  explicit Frame(Scene scene) : s(std::move(scene)), camera(s.camera), geometry(analyze_geometry(s)) {
    facts.triangles = 0;
    for (const auto& o : s.objects) facts.triangles += o.mesh.face_indices.size() - 2 * o.mesh.face_count();
  }
  Scene s;
  Camera camera;
  GeometryFacts geometry;
  FrameFacts facts{.scene = s,
                   .camera = camera,
                   .geometry = geometry,
                   .all_indexed = true,
                   .width = 64,
                   .height = 48,
                   .clip_control = true,
                   .depth = {.present = true, .format = DepthFormat::Float32, .stencil_bits = 8}};
  FramePlan plan(const FrameTarget& target = {}, const DriverProfile& d = DriverProfile::llvmpipe()) const {
    return plan_frame(facts, target, d);
  }
};

std::map<std::string, std::string> described(const FramePlan& p) {
  std::map<std::string, std::string> m;
  for (const auto& [k, v] : describe_plan(p)) m[k] = v;
  return m;
}

TEST(DriverProfile, PickedFromGlRenderer) {
  EXPECT_EQ(DriverProfile::for_renderer("llvmpipe (LLVM 15.0.6, 256 bits)").name, "llvmpipe");
  const DriverProfile g = DriverProfile::for_renderer("NVIDIA GeForce RTX 3060/PCIe/SSE2");
  EXPECT_EQ(g.name, "gpu");
  EXPECT_FALSE(g.leave_out_undrawn);
  EXPECT_FALSE(g.tune_draw_chunk);
  EXPECT_FALSE(g.warm_up);
  // One call per mesh: 2^26 triangles, 3 * 2^26 corners still a GLsizei.
  EXPECT_EQ(g.draw_chunk, std::size_t(1) << 26);
  EXPECT_LT(3.0 * double(g.draw_chunk), 2147483647.0);
  const DriverProfile l = DriverProfile::llvmpipe();
  EXPECT_EQ(l.tuning.min_triangles(), 2 * l.tuning.small);
  EXPECT_EQ(l.tuning.probe_frames(), 2 * l.tuning.group);
  std::map<std::string, std::string> fields;
  for (const auto& [k, v] : describe_profile(l)) fields[k] = v;
  EXPECT_EQ(fields.at("name"), "llvmpipe");
  EXPECT_EQ(fields.at("draw_chunk"), "16384");
  EXPECT_EQ(fields.at("tune_draw_chunk"), "16384 or 262144, 3 frames each");
}

TEST(FramePlan, AnalysisOfOneFrameByFacesPerPixel) {
  using K = GeometryAnalysisKind;
  const DriverProfile d = DriverProfile::llvmpipe();  // 200000 faces; 2 faces a pixel
  const FrameTarget again;                            // frames drawn again and again
  EXPECT_EQ(plan_analysis(50'000'000, true, again, d).kind, K::Full);
  const FrameTarget one = one_frame_target(1280, 720, false);  // 921,600 pixels: the quick proof to 1,843,200
  EXPECT_EQ(one.pixels, 921600);
  EXPECT_EQ(plan_analysis(200000, true, one, d).kind, K::Full);
  EXPECT_EQ(plan_analysis(200001, false, one, d).kind, K::Quick);
  EXPECT_EQ(plan_analysis(1843200, false, one, d).kind, K::Quick);
  const AnalysisChoice none = plan_analysis(1843201, false, one, d);
  EXPECT_EQ(none.kind, K::None);
  EXPECT_EQ(none.reason,
            "not attempted: proving it for 1843201 faces costs more than culling saves in one frame");
  EXPECT_EQ(plan_analysis(200001, true, one, d).kind, K::None) << "the quick proof has no shadow facts";
  const FrameTarget bands = one_frame_target(4000, 3000, true);
  EXPECT_EQ(plan_analysis(50'000'000, false, bands, d).kind, K::Quick) << "bands leave nothing out";
  EXPECT_FALSE(start_analysis(K::None, Scene{}).valid());
}

TEST(FramePlan, UploadConsumesOnlyASceneHandedOverAndDrawnFromTheGpu) {
  const DriverProfile d = DriverProfile::llvmpipe();
  UploadFacts f{.handed_over = true, .all_indexable = true};
  EXPECT_TRUE(plan_upload(f, d).consume);
  for (int k = 0; k < 5; ++k) {
    UploadFacts g = f;
    if (k == 0) g.handed_over = false;
    if (k == 1) g.shading = ShadingFrequency::Vertex;
    if (k == 2) g.show_normals = true;
    if (k == 3) g.show_edges = true;
    if (k == 4) g.all_indexable = false;
    EXPECT_FALSE(plan_upload(g, d).consume) << k;
  }
  DriverProfile flat = d;
  flat.index_polygons_when_kept = false;
  flat.rgb32_positions = false;
  const UploadChoice u = plan_upload(f, flat);
  EXPECT_FALSE(u.index_polygons);
  EXPECT_FALSE(u.rgb32_positions);
}

TEST(FramePlan, DepthMappingFromTheContextTheProfileAndTheBuffer) {
  Frame fr(one_cube());
  FramePlan p = fr.plan();
  EXPECT_EQ(p.depth.setup.mapping, DepthMapping::Reversed);
  EXPECT_EQ(p.depth.setup.format, DepthFormat::Float32);
  EXPECT_TRUE(p.depth.note.empty());
  // The near plane's centre lands at depth 1 reversed ([0, 1] clip depth), -1 classic.
  const glm::dvec3 fwd = glm::normalize(fr.camera.target - fr.camera.eye);
  const glm::dvec3 near_point = fr.camera.eye + fwd * fr.camera.near_plane - fr.facts.origin;
  const glm::vec4 c = p.view_projection * glm::vec4(glm::vec3(near_point), 1.0f);
  EXPECT_NEAR(c.z / c.w, 1.0, 1e-5);

  fr.facts.clip_control = false;
  p = fr.plan();
  EXPECT_EQ(p.depth.setup.mapping, DepthMapping::Classic);
  EXPECT_NE(p.depth.note.find("no glClipControl"), std::string::npos);
  const glm::vec4 k = p.view_projection * glm::vec4(glm::vec3(near_point), 1.0f);
  EXPECT_NEAR(k.z / k.w, -1.0, 1e-5);

  fr.facts.clip_control = true;
  DriverProfile no_clip = DriverProfile::llvmpipe();
  no_clip.clip_control = false;
  p = fr.plan({}, no_clip);
  EXPECT_EQ(p.depth.setup.mapping, DepthMapping::Classic);
  EXPECT_NE(p.depth.note.find("driver profile"), std::string::npos);

  FrameTarget classic;
  classic.wanted_mapping = DepthMapping::Classic;
  p = fr.plan(classic);
  EXPECT_EQ(p.depth.setup.mapping, DepthMapping::Classic);
  EXPECT_TRUE(p.depth.note.empty());

  fr.facts.depth.format = DepthFormat::Fixed24;
  p = fr.plan();
  EXPECT_EQ(p.depth.setup.mapping, DepthMapping::Reversed);
  EXPECT_NE(p.depth.note.find("24-bit"), std::string::npos);
  EXPECT_EQ(described(p).at("depth").rfind("24-bit fixed", 0), 0u) << described(p).at("depth");
}

TEST(FramePlan, ATileKeepsTheWholeImagesAspect) {
  Frame fr(one_cube());
  const FramePlan whole = fr.plan();  // 64 x 48
  fr.facts.width = 64;
  fr.facts.height = 12;
  fr.facts.tile = {64, 48, 0, 12};  // a band of the 64 x 48 image
  fr.facts.upload_pending = true;
  const FramePlan band = fr.plan();
  EXPECT_EQ(band.view_projection, whole.view_projection);
  fr.facts.tile = {};  // the same 64 x 12 draw as a whole image: aspect 16 / 3, not 4 / 3
  const FramePlan wide = fr.plan();
  // x_clip = (f / aspect) x_view: at 4 times the aspect, a quarter of x's scale; y's the same.
  const glm::vec4 p(0.3f, 0.2f, 0.1f, 1.0f);
  const glm::vec4 a = whole.view_projection * p, b = wide.view_projection * p;
  EXPECT_NEAR(b.x, a.x / 4, 1e-5);
  EXPECT_NEAR(b.y, a.y, 1e-5);
  EXPECT_FALSE(band.leave_out);
  EXPECT_EQ(band.leave_out_reason, "a band of a larger image");
  EXPECT_TRUE(wide.leave_out);
}

TEST(FramePlan, CullingOfAClosedCubeSeenFromOutside) {
  Frame fr(one_cube());
  EXPECT_TRUE(fr.plan().effects.cull_back_faces);
  EXPECT_EQ(described(fr.plan()).at("culling").rfind("on: ", 0), 0u);
  Frame open(one_cube());
  open.s.objects[0].mesh.face_offsets.pop_back();  // one quad less: open
  open.s.objects[0].mesh.face_indices.resize(20);
  open.geometry = analyze_geometry(open.s);
  EXPECT_FALSE(open.plan().effects.cull_back_faces);
}

TEST(FramePlan, CoincidentPassNeedsACopyableSingleSampledDepthBuffer) {
  Scene s;
  s.objects.push_back(square("a", {0, 0, 0}, 1));
  s.objects.push_back(square("b", {0.5, 0, 0}, 1));  // the same plane, overlapping
  Frame fr(lit(s));
  ASSERT_TRUE(fr.plan().effects.coincident_priority) << fr.plan().effects.coincident_reason;
  const std::vector<std::pair<std::string, std::function<void(FrameFacts&)>>> obstacles = {
      {"no depth buffer", [](FrameFacts& f) { f.depth.present = false; }},
      {"the window's own depth buffer cannot be copied", [](FrameFacts& f) { f.depth.window = true; }},
      {"multisampled: the pass compares pixels, not samples", [](FrameFacts& f) { f.depth.samples = 4; }},
      {"too many triangles to encode priorities", [](FrameFacts& f) { f.triangles = std::size_t(1) << 22; }}};
  for (const auto& [why, change] : obstacles) {
    Frame g(lit(s));
    change(g.facts);
    const FramePlan p = g.plan();
    EXPECT_FALSE(p.effects.coincident_priority) << why;
    EXPECT_EQ(p.effects.coincident_reason, why);
    EXPECT_EQ(std::count(p.effects.needed.begin(), p.effects.needed.end(), "coincident-faces"), 0);
  }
  fr.facts.triangles = (std::size_t(1) << 22) - 1;
  EXPECT_TRUE(fr.plan().effects.coincident_priority);
}

TEST(FramePlan, EachLightsShadowMethod) {
  Scene s;
  s.objects.push_back(square("floor", {0, 0, 0}, 2));
  s.objects.push_back(square("plate", {0, 0, 1}, 0.5));
  s = lit(s);
  s.lights[0].position = {0, 0, 3};
  s.render.shadows = true;  // "auto": exact up to 20000 triangles, maps above
  Frame fr(s);
  FramePlan p = fr.plan();
  ASSERT_EQ(p.effects.shadow_passes.size(), 1u);
  ASSERT_TRUE(p.effects.shadow_passes[0].simulate);
  EXPECT_EQ(p.effects.shadow_passes[0].method, ShadowMethod::Exact);  // 4 triangles
  fr.facts.triangles = 20001;
  EXPECT_EQ(fr.plan().effects.shadow_passes[0].method, ShadowMethod::Map);
  fr.facts.triangles = 4;
  fr.facts.depth.stencil_bits = 0;  // no stencil to count volumes in: maps
  EXPECT_EQ(fr.plan().effects.shadow_passes[0].method, ShadowMethod::Map);
  fr.s.render.shadow_method = ShadowMethod::Exact;  // asked for exact, without a stencil: skipped
  p = fr.plan();
  EXPECT_FALSE(p.effects.shadows);
  EXPECT_EQ(p.effects.skipped.back().reason, "the framebuffer has no 8-bit stencil");
  fr.facts.depth.present = false;
  p = fr.plan();
  EXPECT_FALSE(p.effects.shadow_passes[0].simulate);
  EXPECT_EQ(p.effects.shadow_passes[0].reason, "the framebuffer has no depth buffer for the light passes");
  EXPECT_EQ(p.effects.skipped.back().reason, "no depth buffer");
  EXPECT_EQ(std::count(p.effects.needed.begin(), p.effects.needed.end(), "shadows"), 0);
}

TEST(FramePlan, WhatAConsumingUploadLeavesOut) {
  Frame fr(one_cube());
  EXPECT_FALSE(fr.plan().leave_out) << "no consuming upload";
  fr.facts.upload_pending = true;
  FramePlan p = fr.plan();
  ASSERT_TRUE(p.leave_out);
  EXPECT_TRUE(p.leave_out->culls_back_faces);
  EXPECT_TRUE(p.leave_out->single_sample);
  EXPECT_TRUE(p.leave_out->zero_to_one_depth);  // reversed
  EXPECT_EQ(p.leave_out->width, 64);
  EXPECT_EQ(p.leave_out->height, 48);
  EXPECT_EQ(p.leave_out->clip_from_position, p.view_projection);
  fr.facts.multisampled_context = true;  // culled, multisampled: back faces only
  p = fr.plan();
  ASSERT_TRUE(p.leave_out);
  EXPECT_FALSE(p.leave_out->single_sample);
  DriverProfile all = DriverProfile::llvmpipe();
  all.leave_out_undrawn = false;
  EXPECT_FALSE(fr.plan({}, all).leave_out);
  EXPECT_FALSE(fr.plan({}, DriverProfile::gpu()).leave_out);

  Frame open(one_cube());  // not culled and multisampled: nothing can go
  open.s.objects[0].mesh.face_offsets.pop_back();
  open.s.objects[0].mesh.face_indices.resize(20);
  open.geometry = analyze_geometry(open.s);
  open.facts.upload_pending = true;
  open.facts.triangles = 10;
  ASSERT_TRUE(open.plan().leave_out);
  EXPECT_FALSE(open.plan().leave_out->culls_back_faces);
  open.s.render.msaa_samples = 4;
  EXPECT_FALSE(open.plan().leave_out);

  Frame edges(one_cube());
  edges.facts.upload_pending = true;
  edges.s.render.show_edges = true;
  EXPECT_FALSE(edges.plan().leave_out);
}

TEST(FramePlan, MeshesFreedOnlyWhenHandedOverAndNotReadAgain) {
  Frame fr(one_cube());
  EXPECT_FALSE(fr.plan().release_meshes) << "the caller's scene";
  fr.facts.handed_over = true;
  EXPECT_TRUE(fr.plan().release_meshes) << "kept, every mesh indexed, per fragment";
  fr.facts.all_indexed = false;
  EXPECT_FALSE(fr.plan().release_meshes) << "a flat mesh is drawn from the CPU mesh";
  fr.facts.upload_pending = true;
  EXPECT_TRUE(fr.plan().release_meshes) << "consumed";
  EXPECT_EQ(described(fr.plan()).at("release_meshes"), "consumed by the upload");
  fr.s.render.show_edges = true;
  EXPECT_FALSE(fr.plan().release_meshes);
}

TEST(FramePlan, DrawChunkAndWarmUp) {
  Frame fr(one_cube());
  const DriverProfile d = DriverProfile::llvmpipe();
  const FrameTarget one = one_frame_target(64, 48, false);
  fr.facts.triangles = 2'000'000;
  EXPECT_EQ(fr.plan(one).chunk.policy, ChunkPolicy::Tuned) << "2M: not more than 2M";
  fr.facts.triangles = 2'000'001;
  const ChunkChoice large = fr.plan(one).chunk;
  EXPECT_EQ(large.policy, ChunkPolicy::Fixed);
  EXPECT_EQ(large.triangles, 65536u);
  EXPECT_EQ(fr.plan().chunk.policy, ChunkPolicy::Tuned) << "repeated frames tune at any size";
  fr.facts.tile = {64, 96, 0, 48};
  EXPECT_EQ(fr.plan().chunk.policy, ChunkPolicy::Kept) << "a band is not measured";
  const ChunkChoice gpu = fr.plan({}, DriverProfile::gpu()).chunk;
  EXPECT_EQ(gpu.policy, ChunkPolicy::Fixed);
  EXPECT_EQ(gpu.triangles, std::size_t(1) << 26);

  EXPECT_TRUE(fr.plan({}, d).warm_up);
  EXPECT_FALSE(fr.plan({}, DriverProfile::gpu()).warm_up);
  fr.facts.clears = false;  // a frame drawn over another: no cleared warm-up draw
  EXPECT_FALSE(fr.plan({}, d).warm_up);
}

TEST(FramePlan, DescribedDecisionByDecision) {
  const Frame fr(one_cube());
  const auto m = described(fr.plan());
  for (const char* k : {"analysis", "upload", "depth", "depth_test", "culling", "coincident_pass", "shadows",
                        "leave_out", "release_meshes", "draw_chunk", "warm_up"})
    EXPECT_EQ(m.count(k), 1u) << k;
  EXPECT_EQ(m.size(), 11u);
  EXPECT_EQ(m.at("shadows"), "off");
  EXPECT_EQ(m.at("depth"), "32-bit float, reversed (near 1, far 0)");
}

}  // namespace
}  // namespace frame_plan_test
}  // namespace pv
