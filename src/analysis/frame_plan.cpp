// The frame's plan (see frame_plan.hpp).
#include "analysis/frame_plan.hpp"

#include <algorithm>

namespace pv {
namespace {

// The coincident-faces pass copies the depth buffer and compares pixels:
// why it cannot run on this target, or "" where it can.
std::string coincident_obstacle(const FrameFacts& f) {
  if (!f.depth.present) return "no depth buffer";
  if (f.depth.window) return "the window's own depth buffer cannot be copied";
  if (f.depth.samples > 0) return "multisampled: the pass compares pixels, not samples";
  if (f.triangles >= kMaxPriorityTriangles) return "too many triangles to encode priorities";
  return "";
}

// The method of each simulated shadow pass, from the bound framebuffer: the
// light passes need its depth buffer, the exact method its 8-bit stencil.
void choose_shadows(EffectSet& e, const FrameFacts& f) {
  if (!f.depth.present) {
    for (auto& d : e.shadow_passes)
      if (d.simulate) d = {false, "the framebuffer has no depth buffer for the light passes"};
  } else {
    choose_shadow_methods(e.shadow_passes, f.scene.render.shadow_method, f.triangles,
                          f.depth.stencil_bits >= 8);
  }
  e.shadows = std::any_of(e.shadow_passes.begin(), e.shadow_passes.end(), [](auto& d) { return d.simulate; });
  if (e.shadows) return;
  std::erase(e.needed, std::string("shadows"));
  e.skipped.push_back(
      {"shadows", f.depth.present ? "the framebuffer has no 8-bit stencil" : "no depth buffer"});
}

// Only a frame whose every pass rasterises the lit pass's triangles through
// its matrix and the whole viewport: no shadow pass (its volumes and maps need
// every triangle), no coincident pass (its priorities number them), no
// overlay, no tile. Back faces go where it culls them; triangles holding no
// pixel centre where it takes one sample per pixel.
void plan_leave_out(FramePlan& p, const FrameFacts& f, const DriverProfile& driver) {
  const EffectSet& e = p.effects;
  std::string& why = p.leave_out_reason;
  if (!f.upload_pending) why = "no consuming upload in this frame";
  else if (!driver.leave_out_undrawn) why = "the driver profile sends every triangle";
  else if (e.shadows) why = "the shadow passes need every triangle";
  else if (e.coincident_priority) why = "the coincident-faces pass numbers every triangle";
  else if (e.normals_overlay || f.scene.render.show_edges) why = "an overlay is drawn";
  else if (f.tile.full_width > 0) why = "a band of a larger image";
  if (!why.empty()) return;
  WindowMapping w;
  w.clip_from_position = p.view_projection;
  w.width = f.width;
  w.height = f.height;
  w.zero_to_one_depth = p.depth.setup.mapping == DepthMapping::Reversed;  // glClipControl's GL_ZERO_TO_ONE
  w.subpixel_bits = f.subpixel_bits;
  w.culls_back_faces = e.cull_back_faces;
  w.single_sample = !f.multisampled_context && f.scene.render.msaa_samples <= 1;
  if (!w.culls_back_faces && !w.single_sample) {
    why = "multisampled and not culled: any triangle may cover a sample";
    return;
  }
  p.leave_out = w;
  why = w.culls_back_faces && w.single_sample ? "back faces and triangles that hold no pixel centre"
        : w.culls_back_faces ? "back faces (multisampled: every front face may cover a sample)"
                             : "triangles that hold no pixel centre (nothing is culled)";
}

void plan_release(FramePlan& p, const FrameFacts& f) {
  std::string& why = p.release_reason;
  if (!f.handed_over) why = "kept: the scene stays the caller's";
  else if (p.effects.normals_overlay || f.scene.render.show_edges) why = "kept: an overlay reads them";
  else if (!f.upload_pending && !(f.all_indexed && p.effects.shading == ShadingFrequency::Fragment))
    why = "kept: a flat representation is drawn from them";
  else p.release_meshes = true;
  if (p.release_meshes)
    why = f.upload_pending ? "consumed by the upload" : "freed: the frame draws from the GPU's copy alone";
}

ChunkChoice plan_chunk(const FrameFacts& f, const FrameTarget& target, const DriverProfile& d) {
  if (target.one_frame && f.triangles > d.single_frame_large_triangles)
    return {ChunkPolicy::Fixed, d.single_frame_draw_chunk,
            "one frame of " + std::to_string(f.triangles) + " triangles (more than " +
                std::to_string(d.single_frame_large_triangles) + "): fewer, larger calls"};
  if (!d.tune_draw_chunk) return {ChunkPolicy::Fixed, d.draw_chunk, "the driver profile's"};
  if (f.tile.full_width > 0)
    return {ChunkPolicy::Kept, 0, "a band of a larger image: the size chosen so far"};
  return {ChunkPolicy::Tuned, 0,
          "chosen between " + std::to_string(d.tuning.small) + " and " + std::to_string(d.tuning.large) +
              " from the times of repeated frames"};
}

std::string on_off(bool on, const std::string& why) { return std::string(on ? "on" : "off") + ": " + why; }

}  // namespace

FrameTarget one_frame_target(int width, int height, bool banded) {
  FrameTarget t;
  t.one_frame = true;
  t.pixels = static_cast<long long>(width) * height;
  t.banded = banded;
  return t;
}

AnalysisChoice plan_analysis(std::size_t faces, bool shadows, const FrameTarget& target,
                             const DriverProfile& driver) {
  using K = GeometryAnalysisKind;
  if (!target.one_frame) return {K::Full, "frames drawn again and again: it pays over them"};
  const std::string n = std::to_string(faces);
  if (faces <= driver.single_frame_full_analysis_faces)
    return {K::Full, n + " faces, at most " + std::to_string(driver.single_frame_full_analysis_faces) +
                         ": it pays in one frame"};
  // A single frame drawn whole leaves out every triangle that holds no pixel
  // centre whether or not it culls, so culling saves only the back faces that
  // hold one, about as many as the pixels the back of the surface covers,
  // while the proof reads every face: it pays up to a number of faces per pixel.
  const bool quick_pays =
      target.banded || double(faces) <= driver.quick_proof_faces_per_pixel * double(target.pixels);
  if (!shadows && quick_pays)
    return {K::Quick, target.banded ? "drawn in bands, which cull but leave nothing out"
                                    : n + " faces on " + std::to_string(target.pixels) + " pixels"};
  return {K::None,
          "not attempted: proving it for " + n + " faces costs more than culling saves in one frame"};
}

std::future<std::pair<GeometryFacts, double>> start_analysis(GeometryAnalysisKind kind, const Scene& scene) {
  switch (kind) {
    case GeometryAnalysisKind::Full:
      return start_geometry_analysis(scene);
    case GeometryAnalysisKind::Quick:
      return start_quick_geometry_analysis(scene);
    case GeometryAnalysisKind::None:
      break;
  }
  return {};
}

UploadChoice plan_upload(const UploadFacts& f, const DriverProfile& driver) {
  UploadChoice u;
  u.index_polygons = driver.index_polygons_when_kept;
  u.rgb32_positions = driver.rgb32_positions;
  if (!f.handed_over) u.reason = "the scene stays the caller's";
  else if (f.shading != ShadingFrequency::Fragment)
    u.reason = "per-vertex or per-face shading draws from the CPU mesh";
  else if (f.show_normals || f.show_edges) u.reason = "an overlay reads the CPU mesh";
  else if (!f.all_indexable) u.reason = "an object cannot go up indexed";
  else {
    u.consume = true;
    u.reason = "one frame, every object indexed and drawn per fragment";
  }
  return u;
}

FramePlan plan_frame(const FrameFacts& f, const FrameTarget& target, const DriverProfile& driver) {
  FramePlan p;
  p.analysis = f.analysis;
  p.upload = f.upload;
  // A tile keeps the whole image's projection.
  const ImageTile& t = f.tile;
  const double aspect =
      t.full_width > 0 ? double(t.full_width) / double(t.full_height) : double(f.width) / double(f.height);

  // Reversed-Z where the context can clip to [0, 1]; what the bound depth buffer resolves.
  DepthReport& r = p.depth;
  const bool wants_reversed = target.wanted_mapping == DepthMapping::Reversed;
  const DepthMapping mapping = wants_reversed && f.clip_control && driver.clip_control
                                   ? DepthMapping::Reversed
                                   : DepthMapping::Classic;
  if (wants_reversed && !f.clip_control)
    r.note = "no glClipControl (GL 4.5 or ARB_clip_control) in this context: classic mapping";
  else if (wants_reversed && !driver.clip_control)
    r.note = "the driver profile leaves glClipControl out: classic mapping";
  r.buffer = f.depth.present;
  r.setup = {f.depth.format, mapping};
  if (f.depth.present && f.depth.format == DepthFormat::Fixed24 && mapping == DepthMapping::Reversed)
    r.note = "24-bit fixed depth: reversed mapping gains nothing without a float buffer";
  p.view_projection =
      glm::mat4(projection_matrix(f.camera, aspect, mapping) * view_matrix(f.camera, f.origin));

  p.effects = analyze_effects(f.scene, f.terms, f.full_shader, f.geometry, f.camera, aspect);
  fill_depth_report(r, f.scene, f.camera, f.geometry.coincident.close_pairs);
  EffectSet& e = p.effects;
  const std::string obstacle = coincident_obstacle(f);
  if (e.coincident_priority && !obstacle.empty()) {
    e.coincident_priority = false;
    e.coincident_reason = obstacle;
    std::erase(e.needed, std::string("coincident-faces"));
    e.skipped.push_back({"coincident-faces", e.coincident_reason});
  }
  if (e.shadows) choose_shadows(e, f);

  plan_leave_out(p, f, driver);
  plan_release(p, f);
  p.chunk = plan_chunk(f, target, driver);
  p.warm_up = driver.warm_up && f.clears;
  return p;
}

std::vector<std::pair<std::string, std::string>> describe_plan(const FramePlan& p) {
  const char* kinds[] = {"full", "quick", "none"};
  const EffectSet& e = p.effects;
  std::string shadows;
  for (std::size_t i = 0; i < e.shadow_passes.size(); ++i) {
    const ShadowPassDecision& d = e.shadow_passes[i];
    shadows += (i ? "; light " : "light ") + std::to_string(i) + ": " +
               (d.simulate ? describe_shadow_method(d) : describe_shadow_pass(d));
  }
  std::string chunk;
  switch (p.chunk.policy) {
    case ChunkPolicy::Fixed:
      chunk = std::to_string(p.chunk.triangles);
      break;
    case ChunkPolicy::Tuned:
      chunk = "tuned";
      break;
    case ChunkPolicy::Kept:
      chunk = "kept";
      break;
  }
  return {
      {"analysis", std::string(kinds[static_cast<int>(p.analysis.kind)]) + ": " + p.analysis.reason},
      {"upload", std::string(p.upload.consume ? "consuming" : "kept") +
                     (p.upload.index_polygons ? "" : ", polygons flat") + ": " + p.upload.reason},
      {"depth", (p.depth.buffer ? describe_depth(p.depth.setup) : std::string("no depth buffer")) +
                    (p.depth.note.empty() ? "" : ": " + p.depth.note)},
      {"depth_test", on_off(e.depth_test, e.depth_reason)},
      {"culling", on_off(e.cull_back_faces, e.cull_reason)},
      {"coincident_pass", on_off(e.coincident_priority, e.coincident_reason)},
      {"shadows", shadows.empty() ? "off" : shadows},
      {"leave_out", std::string(p.leave_out ? "yes: " : "no: ") + p.leave_out_reason},
      {"release_meshes", p.release_reason},
      {"draw_chunk", chunk + ": " + p.chunk.reason},
      {"warm_up", p.warm_up ? "a new program's first draw is one triangle, cleared" : "no"},
  };
}

}  // namespace pv
