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

#include "analysis/effects.hpp"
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

// The effect analysis that render's single frame of the scene at this size
// starts before its context is made, so that it overlaps the context's
// creation, normals and upload; none (an invalid future) when it does not pay.
std::future<std::pair<GeometryFacts, double>> start_single_frame_analysis(const Scene& scene, int width,
                                                                          int height);
// Readies the session's renderer for that frame (the culling proof's limit,
// the draw chunk of one frame, the analysis started above). A session used
// before is left as a new one would be.
void prepare_single_frame(OffscreenSession& session, const Scene& scene,
                          std::future<std::pair<GeometryFacts, double>> analysis);
// The frame render_png draws and writes, kept in memory instead: the same
// frame options, in bands above kBandedImagePixels; rgb8 holds every pixel.
// release_geometry: as for render_png.
OffscreenImage render_single_frame(OffscreenSession& session, const Scene& scene,
                                   Scene* release_geometry = nullptr);

// What render --stats reports besides the frame's own stats.
struct CommandTimings {
  double load_ms = 0, context_ms = 0, encode_ms = 0, total_ms = 0;
};
// The object render --stats prints.
nlohmann::json render_stats_json(const OffscreenImage& img, const CommandTimings& t);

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
