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

#include "context/gl_context.hpp"
#include "gl/program_cache.hpp"
#include "render/coincident_pass.hpp"
#include "render/draw_chunk_tuner.hpp"
#include "render/gpu_mesh.hpp"
#include "render/edges_overlay.hpp"
#include "render/normals_overlay.hpp"
#include "render/shadow_maps.hpp"
#include "analysis/depth_precision.hpp"
#include "analysis/effects.hpp"
#include "scene/scene.hpp"

namespace pv {

// What the lit pass shows: the image, or one quantity of the formula.

struct FrameOptions {
  PhongTerms terms{};  // the UI's term switches
  ViewMode view = ViewMode::Lit;
  int view_light = 0;        // the light whose cosines the false-colour views show
  bool full_shader = false;  // compile every term in (the unspecialised reference)
  bool clear = true;         // clear to the scene's background first
  ImageTile tile{};          // draw one tile of a larger image (draw's width, height: the tile's)
  // A single frame of the scene being drawn: its CPU meshes are freed once the
  // frame has read what it needs, unless a pass of this frame draws from them.
  Scene* release_geometry = nullptr;
  // A single offscreen frame: a large mesh's last half may be drawn by this
  // helper's context beside the main one (render/second_half.hpp), when the
  // frame draws nothing after it; the caller merges its image after glFinish.
  SecondHalf* second_half = nullptr;
};

struct RenderStats {
  EffectSet effects;
  DepthReport depth;
  std::string variant;  // the lit program's define set
  std::size_t faces = 0, triangles = 0;
  double normals_ms = 0;         // face normals, triangulation, expansion (CPU, at upload)
  double upload_ms = 0;          // GL buffer creation and transfer, glFinish-bounded
  bool upload_in_frame = false;  // a consuming upload: normals_ms and upload_ms were spent inside draw()
  double analysis_ms = 0;  // orientation analysis for the culling proof (once per upload, on a helper thread)
  double analysis_wait_ms = 0;  // how long the first draw waited for it
  double shadow_analysis_ms =
      0;                  // the shadow-pass proofs' facts (part of analysis_ms), and the per-frame decision
  double program_ms = 0;  // fetching (compiling and linking on first use) the variants of this frame
  double jit_ms = 0;      // llvmpipe's lazy code generation: a one-triangle draw with a new variant
  int programs_compiled = 0;              // over the renderer's life
  std::size_t second_half_triangles = 0;  // drawn by FrameOptions::second_half's context, to be merged
  std::size_t draw_chunk = 0;             // triangles per draw call of this frame's indexed draws
  // Triangles of which the frame draws nothing whatever the rounding, left out of a consuming
  // upload (GpuMesh, geometry/undrawn_triangles.hpp): back faces, and ones holding no pixel centre.
  std::size_t not_sent_back_faces = 0, not_sent_no_centre = 0;
  double undrawn_ms = 0;  // finding them (CPU, in the consuming upload)
};

class Renderer {
 public:
  // Loads GL through the loader of the current context; throws GlContextError.
  explicit Renderer(GlLoader loader);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads the scene's geometry (call again when geometry changes; materials,
  // lights and camera are read at every draw). The orientation analysis started
  // here reads the scene's geometry on a helper thread: it must stay alive and
  // unchanged until collect_analysis(), which the next draw calls.
  // release_geometry (the same scene, for one frame drawn with FrameOptions::release_geometry):
  // where no frame reads the CPU meshes (upload_may_consume) and no analysis runs, the
  // upload waits for that draw, which first reads what the frame needs of the meshes
  // (face counts, bounds, the effect decisions), then uploads them consuming
  // (GpuMesh's consuming constructor, stats().upload_in_frame), leaving them empty.
  void upload(const Scene& scene, Scene* release_geometry = nullptr);
  // Waits for the analysis of the last upload, if any; after it the scene
  // passed to upload() may be freed. Call it before freeing that scene.
  void collect_analysis();
  // Draws the uploaded geometry with the scene's parameters into the bound
  // framebuffer, whose size is width x height.
  void draw(const Scene& scene, const Camera& camera, int width, int height, const FrameOptions& opt = {});

  // Above this many faces upload() does not run the orientation analysis, so
  // nothing is culled: for a single frame the proof costs more than culling saves.
  void set_cull_proof_limit(std::size_t faces) { cull_proof_limit_ = faces; }
  // The next upload() takes this analysis, already started on the scene it is
  // given (start_geometry_analysis), instead of starting its own.
  void adopt_analysis(std::future<std::pair<GeometryFacts, double>> job) { started_job_ = std::move(job); }
  // Whether a consuming upload leaves out the triangles its frame draws
  // nothing of (the default; that frame's image is the same either way).
  void set_leave_out_undrawn(bool leave_out) { leave_out_undrawn_ = leave_out; }
  // Reversed (the default) needs glClipControl; without it draws fall back to Classic.
  void set_depth_mapping(DepthMapping wanted) { wanted_mapping_ = wanted; }
  bool has_clip_control() const { return clip_control_; }
  // Draws from now on as in a context without glClipControl (GL 3.3 without the
  // extension): the default clip depth and the classic mapping. For tests of the fallback.
  void assume_no_clip_control();
  const RenderStats& stats() const { return stats_; }
  const std::string& gl_description() const { return gl_description_; }
  gl::ProgramCache& programs() { return programs_; }
  const glm::dvec3& origin() const { return origin_; }  // vertex positions are relative to it
  const std::vector<GpuMesh>& meshes() const { return meshes_; }
  // The view-projection matrix of the last draw, relative to origin().
  const glm::mat4& view_projection() const { return view_projection_; }
  double scene_radius() const { return scene_radius_; }
  NormalsOverlay& normals_overlay() { return normals_overlay_; }

 private:
  void set_state(const EffectSet& e);
  // The upload deferred to this draw; frame: its mapping, where it may leave triangles out (undrawn_mapping).
  void upload_consuming(const WindowMapping* frame);
  // How this frame reaches the window, when a consuming upload may leave out what it draws nothing of.
  std::optional<WindowMapping> undrawn_mapping(const Scene& scene, const FrameOptions& opt, int width,
                                               int height) const;
  void finish_upload(const UploadTimings& t);  // glFinish, the upload's stats
  void choose_depth();
  void draw_coincident(const Scene& scene, const Camera& camera, const FrameOptions& opt, int width,
                       int height);
  gl::Id program_for(const GpuMesh& mesh, const FrameOptions& opt, int priority = 0);
  void set_frame_uniforms(gl::Id prog, const Scene& scene, const Camera& camera, const FrameOptions& opt);
  void warm_up(const Scene& scene, const Camera& camera, const FrameOptions& opt);
  // max_triangles: 0 draws everything; otherwise that many triangles of the first mesh.
  // priority: 0 the lit pass, 1 the coincident-faces pass.
  // split: the helper that may draw the last half of the mesh (the frame's main lit pass only).
  void draw_lit(const Scene& scene, const Camera& camera, const FrameOptions& opt,
                std::size_t max_triangles = 0, int priority = 0, SecondHalf* split = nullptr);
  // The helper this frame may hand half its triangles to: opt's, when the lit pass of one mesh is all it
  // draws.
  SecondHalf* frame_split(const Scene& scene, const FrameOptions& opt) const;
  // The shadow passes (render/shadow_volumes.cpp): after the base pass, per shadowed
  // light a stencil count of shadow volumes (exact) or its shadow map (fast), then its
  // direct terms where the count is 0, or times the map's vis.
  void set_shadow_gains(const Scene& scene, int light);  // light -1: the base pass
  void draw_shadow_passes(const Scene& scene, const Camera& camera, const FrameOptions& opt);
  void count_shadow_volumes(const Scene& scene, const Camera& camera, const PhongLight& light);
  // The fast method (render/shadow_maps.cpp): light's map, rendered before its pass.
  void render_shadow_map(const Scene& scene, const PhongLight& light);
  // The method of each simulated pass (scene/shadow_analysis.hpp), from the bound framebuffer.
  void choose_shadow_methods(const Scene& scene, const gl::BoundDepth& bound);

  std::string gl_description_;
  gl::ProgramCache programs_;
  std::vector<GpuMesh> meshes_;
  // Orientation facts for the culling proof: computed once per upload on a
  // helper thread (overlapping buffer building and upload), collected at the first draw.
  std::future<std::pair<GeometryFacts, double>> geometry_job_;  // facts, ms spent
  std::future<std::pair<GeometryFacts, double>> started_job_;   // for the next upload
  GeometryFacts geometry_;
  std::size_t cull_proof_limit_ = SIZE_MAX;
  glm::dvec3 origin_{0.0};
  Bounds bounds_;                     // the scene's at upload (its meshes may be gone since)
  Scene* consume_at_draw_ = nullptr;  // upload() deferred: the next draw uploads this scene consuming
  double scene_radius_ = 1.0;
  glm::mat4 view_projection_{1.0f};
  RenderStats stats_;
  // Triangles per draw call of repeated frames, from their times: one for
  // frames that cull back faces and one for those that do not (llvmpipe's
  // costs differ: a culled triangle is dropped before it is binned).
  DrawChunkTuner chunk_tuners_[2];
  NormalsOverlay normals_overlay_;
  EdgesOverlay edges_overlay_;
  CoincidentPass coincident_pass_;
  float base_gain_ = 1;  // PV_SHADOWS' weights of this pass (see shaders/phong.glsl)
  std::vector<float> ambient_gain_, direct_gain_;
  ShadowMaps shadow_maps_;
  ShadowMapKind map_pass_ = ShadowMapKind::None;  // the map the current light pass samples
  bool clip_control_ = false;
  int subpixel_bits_ = 4;          // GL_SUBPIXEL_BITS
  bool leave_out_undrawn_ = true;  // set_leave_out_undrawn
  bool sent_for_one_frame_ =
      false;  // the meshes lack triangles that the frame that uploaded them does not draw
  DepthMapping wanted_mapping_ = DepthMapping::Reversed, mapping_ = DepthMapping::Classic;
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
