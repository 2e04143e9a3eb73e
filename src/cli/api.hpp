// What render, probe and normals compute, as values instead of output: the
// image `render` writes, and the JSON objects `render --stats`, `probe` and
// `normals --json` print. The commands print these values; the Python module
// (python/, docs/python.md) returns them, so both give the same bytes from the
// same calls.
#pragma once
#include <cstddef>
#include <future>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/driver_profile.hpp"
#include "analysis/effects.hpp"
#include "analysis/frame_plan.hpp"
#include "geometry/polygon_mesh.hpp"
#include "io/scene_json.hpp"
#include "reference/reference_renderer.hpp"
#include "render/offscreen_render.hpp"
#include "scene/scene.hpp"

namespace pv {

// ---- Scenes given otherwise than as a file.

// A mesh handed over in memory (the Python module's phongview.mesh), as a mesh
// file alone would be read (load_scene_file): one object named name, the
// default material, a light placed for it, a framing camera, the scene limits
// checked; then the overrides. The mesh's indices must already be checked
// against its positions. The overrides see the object as an inline object
// (its geometry is not theirs to set); a transform they give moves the mesh.
Scene mesh_memory_scene(PolygonMesh mesh, const std::string& name,
                        const std::vector<SceneOverride>& overrides = {});

// ---- render: one frame.

// The effect analysis of render's single frame of the scene at this size, as
// the frame's plan chooses it for the driver the backend is expected to give
// (expected_driver); started on its own thread before the context is made, so
// that it overlaps the context's creation, normals and upload. No job when the
// plan runs none.
struct SingleFrameAnalysis {
  FrameTarget target;
  GeometryAnalysisKind kind = GeometryAnalysisKind::None;
  std::future<std::pair<GeometryFacts, double>> job;
};
SingleFrameAnalysis start_single_frame_analysis(const Scene& scene, int width, int height,
                                                OffscreenBackend backend);
// Readies the session's renderer for that frame: its target (one frame, so
// the plan's single-frame analysis, upload and draw chunk) and the job above,
// which the upload drops if the real driver's plan differs. Whatever target an
// earlier call set on the session is replaced.
void prepare_single_frame(OffscreenSession& session, SingleFrameAnalysis analysis);
// The frame render_png draws and writes, kept in memory instead: the same
// frame options, the scene handed over as render_png's (a single image may
// consume its meshes), in bands above kBandedImagePixels; rgb8 holds every pixel.
OffscreenImage render_single_frame(OffscreenSession& session, Scene&& scene);

// What render --stats reports besides the frame's own stats.
struct CommandTimings {
  double load_ms = 0, context_ms = 0, encode_ms = 0, total_ms = 0;
};
// The object render --stats prints; driver: the profile the frame's plan followed.
nlohmann::json render_stats_json(const OffscreenImage& img, const DriverProfile& driver,
                                 const CommandTimings& t);

// ---- probe.

// Refuses a pixel outside the width x height image; text is the pixel as given (X,Y).
void check_probe_pixel(const std::string& text, int x, int y, int width, int height);
// The object probe prints for pixel (x, y) of the session's image size: the
// CPU contract at that pixel and the pixel the GPU drew there.
nlohmann::json probe_pixel_json(OffscreenSession& session, const Scene& scene, int x, int y);

// ---- normals.

// A scene's objects as one mesh, faces numbered in object order.
struct NormalsInput {
  struct Part {
    std::string name;
    std::size_t first_face = 0, faces = 0;
  };
  PolygonMesh mesh;
  std::vector<Part> parts;
};
// What `normals FILE` reads: a mesh file (one part named by the path) or a scene's objects.
NormalsInput normals_input_file(const std::string& file);
// A scene already loaded.
NormalsInput normals_input_scene(const Scene& scene);
// The text normals --json prints (a newline at its end).
std::string normals_json_text(const NormalsInput& in);
// The text normals --explain [--face K] --json prints (a newline at its end);
// face already checked (parse_face_option).
std::string normals_explain_json_text(const NormalsInput& in, std::optional<std::size_t> face);

// ---- The reference: the double-precision image of the scene's frame (its terms; the lit view).
ReferenceImage scene_reference_image(const Scene& scene, int width, int height);

}  // namespace pv
