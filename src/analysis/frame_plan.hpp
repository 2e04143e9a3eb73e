// The frame planned in one place: from what is known of the scene, the upload
// and the target, and the driver's profile, every choice the renderer then
// carries out: the geometry analysis, the upload, the depth mapping, the
// effects (depth test, culling, the coincident-faces pass, each light's
// shadow method), what a consuming upload leaves out, the freeing of the CPU
// meshes, the draw chunk and the warm-up draw. No GL here: the renderer reads
// the context's facts and hands them in.
#pragma once
#include <cstddef>
#include <future>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "analysis/depth_precision.hpp"
#include "analysis/driver_profile.hpp"
#include "analysis/effects.hpp"
#include "geometry/undrawn_triangles.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace pv {

// What the frames of an upload are drawn for.
struct FrameTarget {
  // A process's one frame of its scene (`render`), not frames drawn again and
  // again (the viewer, the reports): the analysis and the draw chunk are chosen for it.
  bool one_frame = false;
  long long pixels = 0;  // the whole image's (one_frame)
  bool banded = false;   // drawn in bands of full-width rows (one_frame)
  DepthMapping wanted_mapping = DepthMapping::Reversed;
};
// `render`'s target: one frame of width x height, in bands when banded.
FrameTarget one_frame_target(int width, int height, bool banded);

enum class GeometryAnalysisKind { Full, Quick, None };
struct AnalysisChoice {
  GeometryAnalysisKind kind = GeometryAnalysisKind::Full;
  std::string reason;
};
// Which geometry analysis an upload of this many faces runs (analyze_geometry,
// analyze_geometry_quickly, none). The quick one has no shadow facts: not with shadows.
AnalysisChoice plan_analysis(std::size_t faces, bool shadows, const FrameTarget& target,
                             const DriverProfile& driver);
// That analysis started on its own thread (start_geometry_analysis, start_quick_geometry_analysis),
// or no job for None.
std::future<std::pair<GeometryFacts, double>> start_analysis(GeometryAnalysisKind kind, const Scene& scene);

// What the upload's choice reads: whether the scene was handed over for one
// frame (Renderer::draw_once), what its frames draw, and whether every object
// can go up indexed (GpuMesh::can_index_cut, which asks the context).
struct UploadFacts {
  bool handed_over = false;
  ShadingFrequency shading = ShadingFrequency::Fragment;
  bool show_normals = false, show_edges = false;
  bool all_indexable = false;
};
struct UploadChoice {
  // The frame's one upload takes the meshes, after the frame's plan has read
  // what it needs of them (GpuMesh's consuming upload); else they are kept.
  bool consume = false;
  bool index_polygons = true;   // a kept polygon mesh goes up cut and indexed, else flat
  bool rgb32_positions = true;  // one RGB32F texel per position where the context has them
  std::string reason;
};
UploadChoice plan_upload(const UploadFacts& facts, const DriverProfile& driver);

// The bound framebuffer's depth buffer.
struct TargetDepth {
  bool present = false;
  DepthFormat format = DepthFormat::Float32;
  int samples = 0, stencil_bits = 0;
  bool window = false;  // the window's own (framebuffer 0), which cannot be copied
};

// What one frame's plan reads: the scene and camera of this frame, the
// upload's state, the draw's rectangle and the context's facts.
struct FrameFacts {
  const Scene& scene;
  const Camera& camera;
  PhongTerms terms{};
  bool full_shader = false;
  const GeometryFacts& geometry;
  AnalysisChoice analysis{};    // what the upload ran
  UploadChoice upload{};        // what the upload chose
  glm::dvec3 origin{0.0};       // positions go up relative to it
  std::size_t triangles = 0;    // sent, or to be sent by the pending upload
  bool upload_pending = false;  // upload.consume, and this frame makes it
  bool all_indexed = false;     // every uploaded mesh is indexed (kept uploads)
  bool handed_over = false;     // the scene is this frame's to free (Renderer::draw_once)
  int width = 0, height = 0;    // this draw's
  ImageTile tile{};
  bool clears = true;
  bool clip_control = false;  // the context has glClipControl
  int subpixel_bits = 4;
  bool multisampled_context = false;  // GL_SAMPLE_BUFFERS > 0
  TargetDepth depth{};
};

enum class ChunkPolicy { Fixed, Tuned, Kept };
struct ChunkChoice {
  // Fixed: `triangles`; Tuned: the renderer's tuner decides; Kept: the tuner's
  // choice so far, not tuned again.
  ChunkPolicy policy = ChunkPolicy::Fixed;
  std::size_t triangles = 0;  // Fixed: the size
  std::string reason;
};

struct FramePlan {
  AnalysisChoice analysis;
  UploadChoice upload;
  DepthReport depth;  // the buffer, its format, the mapping (note: why classic) and what it resolves
  glm::mat4 view_projection{1.0f};  // relative to the origin, in the chosen mapping
  EffectSet effects;                // depth test, culling, the coincident pass, each light's shadow method
  // The pending consuming upload leaves out what this frame draws nothing of, through this mapping.
  std::optional<WindowMapping> leave_out;
  std::string leave_out_reason;
  bool release_meshes = false;  // the scene's CPU meshes are freed once uploaded
  std::string release_reason;
  ChunkChoice chunk;
  bool warm_up = false;  // a program compiled for this frame is drawn once with one triangle first
};

FramePlan plan_frame(const FrameFacts& facts, const FrameTarget& target, const DriverProfile& driver);

// --stats' listing of the plan: (decision, what was chosen and why).
std::vector<std::pair<std::string, std::string>> describe_plan(const FramePlan& plan);

}  // namespace pv
