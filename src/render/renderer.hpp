// The renderer: scene -> GPU buffers -> passes (lit, normals overlay). It is
// handed a GL loader and draws into whatever framebuffer is bound; it never
// knows which context (window, OSMesa, EGL) it runs in.
#pragma once
#include <cstdint>
#include <future>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include <utility>

#include <glm/mat4x4.hpp>

#include "analysis/driver_profile.hpp"
#include "analysis/frame_plan.hpp"
#include "context/gl_context.hpp"
#include "gl/program_cache.hpp"
#include "render/coincident_pass.hpp"
#include "render/draw_chunk_tuner.hpp"
#include "render/edges_overlay.hpp"
#include "render/frame_stats.hpp"
#include "render/gpu_mesh.hpp"
#include "render/normals_overlay.hpp"
#include "render/shadow_maps.hpp"
#include "scene/scene.hpp"

namespace pv {

class Renderer {
 public:
  // Loads GL through the loader of the current context, and takes the driver
  // profile of its GL_RENDERER (DriverProfile::for_renderer); throws GlContextError.
  explicit Renderer(GlLoader loader);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The driver's quirks the plan follows (analysis/driver_profile.hpp); a
  // test or benchmark may set its own. Upload choices apply from the next upload.
  const DriverProfile& driver() const { return driver_; }
  void set_driver(const DriverProfile& driver) { driver_ = driver; }
  // What the frames of the next uploads are drawn for (analysis/frame_plan.hpp): by default frames
  // drawn again and again, in reversed depth where the context allows it.
  const FrameTarget& target() const { return target_; }
  void set_target(const FrameTarget& target) { target_ = target; }
  void set_depth_mapping(DepthMapping wanted) { target_.wanted_mapping = wanted; }

  // Uploads the scene's geometry (call again when geometry changes; materials,
  // lights and camera are read at every draw). The orientation analysis started
  // here (plan_analysis) reads the scene's geometry on a helper thread: it must
  // stay alive and unchanged until collect_analysis(), which the next draw calls.
  void upload(const Scene& scene);
  // Waits for the analysis of the last upload, if any; after it the scene
  // passed to upload() may be freed. Call it before freeing that scene.
  void collect_analysis();
  // Draws the uploaded geometry with the scene's parameters into the bound
  // framebuffer, whose size is width x height.
  void draw(const Scene& scene, const Camera& camera, int width, int height, const FrameOptions& opt = {});
  // One frame of a scene handed over to it: uploads and draws it. Where the
  // plan allows (UploadChoice::consume), the upload waits until the frame has
  // read what it needs of the meshes (face counts, bounds, the effect
  // decisions), then consumes them (GpuMesh's consuming constructor); where
  // the frame reads nothing else of them (FramePlan::release_meshes) they are
  // freed after a kept upload. Either way the scene's meshes are left empty
  // then; its other fields stay. stats().upload_in_frame is set: the upload's
  // times are part of the call.
  void draw_once(Scene&& scene, const Camera& camera, int width, int height, const FrameOptions& opt = {});

  // The next upload() takes this analysis, of this kind, already started on
  // the scene it is given (start_analysis), where its plan asks for that
  // kind; otherwise it waits for the job, drops it and starts its own.
  void adopt_analysis(GeometryAnalysisKind kind, std::future<std::pair<GeometryFacts, double>> job) {
    started_kind_ = kind;
    started_job_ = std::move(job);
  }
  const RenderStats& stats() const { return stats_; }
  const FramePlan& plan() const { return plan_; }  // the last draw's
  const std::string& gl_description() const { return gl_description_; }
  gl::ProgramCache& programs() { return programs_; }
  const glm::dvec3& origin() const { return origin_; }  // vertex positions are relative to it
  const std::vector<GpuMesh>& meshes() const { return meshes_; }
  // The view-projection matrix of the last draw, relative to origin().
  const glm::mat4& view_projection() const { return view_projection_; }
  double scene_radius() const { return scene_radius_; }
  NormalsOverlay& normals_overlay() { return normals_overlay_; }

 private:
  // handed_over: the scene is draw_once's, which may consume its meshes.
  void upload(const Scene& scene, bool handed_over);
  // handed_over: draw_once's scene, whose meshes the plan may consume or free.
  void draw(const Scene& scene, const Camera& camera, int width, int height, const FrameOptions& opt,
            Scene* handed_over);
  FrameFacts frame_facts(const Scene& scene, const Camera& camera, int width, int height,
                         const FrameOptions& opt, bool handed_over) const;
  void set_state(const EffectSet& e);
  // The upload deferred to this draw; frame: its mapping, where it may leave triangles out.
  void upload_consuming(Scene& scene, const WindowMapping* frame);
  void finish_upload(const UploadTimings& t);  // glFinish, the upload's stats
  void apply_depth_mapping();
  // The plan's draw chunk: fixed, or the tuner's for this frame. Returns whether to time the lit pass.
  bool choose_draw_chunk();
  void draw_coincident(const Scene& scene, const Camera& camera, const FrameOptions& opt, int width,
                       int height);
  gl::Id program_for(const GpuMesh& mesh, const FrameOptions& opt, int priority = 0);
  void set_frame_uniforms(gl::Id prog, const Scene& scene, const Camera& camera, const FrameOptions& opt);
  void warm_up(const Scene& scene, const Camera& camera, const FrameOptions& opt);
  // max_triangles: 0 draws everything; otherwise that many triangles of the first mesh.
  // priority: 0 the lit pass, 1 the coincident-faces pass.
  void draw_lit(const Scene& scene, const Camera& camera, const FrameOptions& opt,
                std::size_t max_triangles = 0, int priority = 0);
  // The shadow passes (render/shadow_volumes.cpp): after the base pass, per shadowed
  // light a stencil count of shadow volumes (exact) or its shadow map (fast), then its
  // direct terms where the count is 0, or times the map's vis.
  void set_shadow_gains(const Scene& scene, int light);  // light -1: the base pass
  void draw_shadow_passes(const Scene& scene, const Camera& camera, const FrameOptions& opt);
  void count_shadow_volumes(const Scene& scene, const Camera& camera, const PhongLight& light);
  // The fast method (render/shadow_maps.cpp): light's map, rendered before its pass.
  void render_shadow_map(const Scene& scene, const PhongLight& light);

  std::string gl_description_;
  DriverProfile driver_;
  FrameTarget target_;
  gl::ProgramCache programs_;
  std::vector<GpuMesh> meshes_;
  // Orientation facts for the culling proof: computed once per upload on a
  // helper thread (overlapping buffer building and upload), collected at the first draw.
  std::future<std::pair<GeometryFacts, double>> geometry_job_;  // facts, ms spent
  std::future<std::pair<GeometryFacts, double>> started_job_;   // for the next upload
  std::optional<GeometryAnalysisKind> started_kind_;            // started_job_'s (adopt_analysis)
  GeometryFacts geometry_;
  AnalysisChoice analysis_;  // the last upload's
  UploadChoice upload_;      // the last upload's
  glm::dvec3 origin_{0.0};
  Bounds bounds_;                 // the scene's at upload (its meshes may be gone since)
  bool consume_pending_ = false;  // upload_ consumes: the next draw (draw_once's) uploads
  double scene_radius_ = 1.0;
  glm::mat4 view_projection_{1.0f};
  FramePlan plan_;
  RenderStats stats_;
  // Triangles per draw call of repeated frames, from their times: one for
  // frames that cull back faces and one for those that do not (llvmpipe's
  // costs differ: a culled triangle is dropped before it is binned).
  DrawChunkTuner chunk_tuners_[2];
  std::size_t draw_chunk_ = 0;  // this frame's triangles per indexed draw call
  NormalsOverlay normals_overlay_;
  EdgesOverlay edges_overlay_;
  CoincidentPass coincident_pass_;
  float base_gain_ = 1;  // PV_SHADOWS' weights of this pass (see shaders/phong.glsl)
  std::vector<float> ambient_gain_, direct_gain_;
  ShadowMaps shadow_maps_;
  ShadowMapKind map_pass_ = ShadowMapKind::None;  // the map the current light pass samples
  DepthMapping mapping_ = DepthMapping::Classic;  // the plan's
  bool clip_control_ = false;                     // the context has glClipControl
  int subpixel_bits_ = 4;                         // GL_SUBPIXEL_BITS
  bool sent_for_one_frame_ =
      false;  // the meshes lack triangles that the frame that uploaded them does not draw
};

// The lit program's define set for an effect set (also shown by --stats).
// normal_buffer: the mesh is indexed and its normals come from a buffer texture.
// priority: 1 for the coincident-faces pass. shadow_map: a fast-method light pass's map.
// rgb32_positions: the pulled corners read each position as one RGB32F texel.
gl::ShaderVariantKey lit_variant_key(const EffectSet& effects, ViewMode view = ViewMode::Lit,
                                     bool normal_buffer = false, int priority = 0,
                                     ShadowMapKind shadow_map = ShadowMapKind::None,
                                     bool rgb32_positions = false);

}  // namespace pv
