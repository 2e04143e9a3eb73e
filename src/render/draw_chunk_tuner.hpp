// Triangles per draw call for frames drawn again and again, chosen from their
// measured times. Each flushed call hands its triangles over to llvmpipe's
// threads: on one machine that costs next to nothing and small calls pipeline
// best; on another, or on the same one at another moment, each hand-off costs
// up to half a millisecond and large calls draw a frame a quarter faster
// (README "Speed"). No fixed size suits both, so repeated frames measure them.
// No GL here: the renderer measures, this decides.
#pragma once
#include <cstddef>

namespace pv {

class DrawChunkTuner {
 public:
  static constexpr std::size_t kSmall = 16384, kLarge = 262144;
  // Below this many triangles both candidates draw in one or two calls alike: nothing to choose.
  static constexpr std::size_t kMinTriangles = 2 * kSmall;
  // One round, once per upload: each candidate for kGroup frames in turn, the
  // first of each group not counted (llvmpipe's first frame in a new chunk
  // size can pay for its binning memory: 280 ms against 86 at 1M); the
  // large chunk is kept from then on only when its sum is kMargin below the
  // small one's. With kGroup 3, two kinds of frame drawn alternately fall one
  // of each into both sums.
  static constexpr int kGroup = 3;
  static constexpr int kProbeFrames = 2 * kGroup;
  static constexpr double kMargin = 0.05;

  struct Plan {
    std::size_t chunk = kSmall;
    bool measure = false;  // time this frame's lit pass (glFinish before and after) and record() it
  };
  // The plan for the next frame of this many triangles. The first frame that
  // could be tuned is neither measured nor changed (`render` draws only that
  // one; the renderer does not ask for the bands of a large image).
  Plan next(std::size_t triangles);
  // The measured frame's milliseconds, after a next() that asked for them.
  void record(double ms);
  std::size_t chosen() const { return chosen_; }

 private:
  long frames_ = -1;  // frames planned that could be tuned
  int pending_ = -1;  // the probe frame awaiting its time: its place in the round
  double sum_[2] = {0.0, 0.0};
  std::size_t chosen_ = kSmall;
};

}  // namespace pv
