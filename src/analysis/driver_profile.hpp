// A driver's quirks as one value: the sizes and switches that the frame's plan
// (analysis/frame_plan.hpp) takes from the driver it draws with. The renderer
// picks one from GL_RENDERER when it loads a context; tests and benchmarks
// pass their own. No GL here.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pv {

// Frames drawn again and again choose their draw chunk between two sizes by
// timing their own frames (render/draw_chunk_tuner.hpp): one round, once per
// upload, each candidate for `group` frames in turn, the first frame of each
// group not counted (a driver's first frame in a new chunk size can pay for
// its binning memory); the large chunk is kept only when its sum is `margin`
// below the small one's. With a group of 3, two kinds of frame drawn
// alternately fall one of each into both sums.
struct DrawChunkTuning {
  std::size_t small = 16384, large = 262144;
  int group = 3;
  double margin = 0.05;
  // Below this many triangles both candidates draw in one or two calls alike: nothing to choose.
  std::size_t min_triangles() const { return 2 * small; }
  int probe_frames() const { return 2 * group; }
};

struct DriverProfile {
  std::string name;  // "llvmpipe", "gpu"

  // The effect analysis of a process's one frame (the viewer, drawing many
  // frames, always runs the whole of it). Up to full_analysis_faces faces the
  // whole analysis (culling proof and coincident-faces check) pays for itself
  // in one frame; above it, the quick closed-surface proof runs where the
  // image has at least one pixel per quick_proof_faces_per_pixel faces (or
  // is drawn in bands), and no analysis at all elsewhere. Both chosen with
  // bench/ab_binaries.py (the whole `render` process at each size, with and
  // without the proof) and bench/analysis_time_main.cpp (the proofs alone).
  std::size_t single_frame_full_analysis_faces = 200000;
  double quick_proof_faces_per_pixel = 2.0;

  // The upload. rgb32_positions: the pulled corners read a position as one
  // RGB32F texel where the context has them (else three R32F ones).
  // index_polygons_when_kept: a polygon mesh that stays on the CPU goes up
  // cut into triangles and indexed (else flat). leave_out_undrawn: a
  // consuming upload leaves out the triangles its one frame draws nothing of
  // (geometry/undrawn_triangles.hpp), which pays where the CPU rasterises.
  bool rgb32_positions = true;
  bool index_polygons_when_kept = true;
  bool leave_out_undrawn = true;

  // Reversed depth through glClipControl where the context has it.
  bool clip_control = true;

  // Triangles per draw call of the indexed draws, each call flushed but the
  // last (render/gpu_mesh.cpp says why). A process's one frame of more than
  // single_frame_large_triangles draws in single_frame_draw_chunk; frames
  // drawn again and again choose theirs (tuning) when tune_draw_chunk is on,
  // and everything else draws in draw_chunk. Chosen with bench/gl_frame_bench.cpp
  // (BM_DrawChunks) and, for the one frame, bench/ab_binaries.py.
  std::size_t draw_chunk = 16384;
  std::size_t single_frame_draw_chunk = 65536;
  std::size_t single_frame_large_triangles = 2'000'000;
  bool tune_draw_chunk = true;
  DrawChunkTuning tuning;

  // The driver generates a program's code at its first draw, not at link
  // time: a one-triangle draw, cleared afterwards, moves that cost out of the frame.
  bool warm_up = true;

  // Mesa's llvmpipe: triangles set up on the drawing thread, binned and
  // rasterised on the CPU.
  static DriverProfile llvmpipe();
  // A GPU driver: rasterising is cheap next to any CPU work that would spare
  // it, and a draw call is not binned on the CPU. No benchmark in bench/
  // chooses its sizes yet: they follow from that model alone.
  static DriverProfile gpu();
  // The profile of the driver whose GL_RENDERER string this is.
  static DriverProfile for_renderer(std::string_view gl_renderer);
};

// --stats' listing of the profile: (field, value) in declaration order.
std::vector<std::pair<std::string, std::string>> describe_profile(const DriverProfile& d);

}  // namespace pv
