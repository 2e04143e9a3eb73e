// What a frame is asked for (FrameOptions) and what it reports (RenderStats):
// the renderer's vocabulary, without the renderer.
#pragma once
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "analysis/depth_precision.hpp"
#include "analysis/effects.hpp"
#include "scene/camera.hpp"
#include "scene/material.hpp"
#include "scene/scene.hpp"

namespace pv {

struct FrameOptions {
  PhongTerms terms{};             // the UI's term switches
  ViewMode view = ViewMode::Lit;  // the image, or one quantity of the formula
  int view_light = 0;             // the light whose cosines the false-colour views show
  bool full_shader = false;       // compile every term in (the unspecialised reference)
  bool clear = true;              // clear to the scene's background first
  ImageTile tile{};               // draw one tile of a larger image (draw's width, height: the tile's)
};

struct RenderStats {
  EffectSet effects;
  DepthReport depth;
  std::string variant;  // the lit program's define set
  std::size_t faces = 0, triangles = 0;
  double normals_ms = 0;         // face normals, triangulation, expansion (CPU, at upload)
  double upload_ms = 0;          // GL buffer creation and transfer, glFinish-bounded
  bool upload_in_frame = false;  // the upload ran inside the draw (Renderer::draw_once): its times are in it
  double analysis_ms = 0;  // orientation analysis for the culling proof (once per upload, on a helper thread)
  double analysis_wait_ms = 0;    // how long the first draw waited for it
  double shadow_analysis_ms = 0;  // the shadow-pass proofs' facts (part of analysis_ms), and the frame's plan
  double program_ms = 0;          // fetching (compiling and linking on first use) the variants of this frame
  double jit_ms = 0;              // the warm-up draw of a new variant (DriverProfile::warm_up)
  int programs_compiled = 0;      // over the renderer's life
  std::size_t draw_chunk = 0;     // triangles per draw call of this frame's indexed draws
  // Triangles of which the frame draws nothing whatever the rounding, left out of a consuming
  // upload (GpuMesh, geometry/undrawn_triangles.hpp): back faces, and ones holding no pixel centre.
  std::size_t not_sent_back_faces = 0, not_sent_no_centre = 0;
  double undrawn_ms = 0;  // finding them (CPU, in the consuming upload)
  std::string driver;     // the driver profile's name (analysis/driver_profile.hpp)
  // The frame's plan (analysis/frame_plan.hpp): each decision, with what was chosen and why.
  std::vector<std::pair<std::string, std::string>> plan;
};

}  // namespace pv
