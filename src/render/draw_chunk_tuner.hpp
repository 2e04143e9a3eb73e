// Triangles per draw call for frames drawn again and again, chosen from their
// measured times between the two sizes of the driver profile's
// DrawChunkTuning (analysis/driver_profile.hpp says how). Each flushed call
// hands its triangles over to the driver's threads, whose cost differs from
// machine to machine and from moment to moment: no fixed size suits every
// one, so repeated frames measure them. No GL here: the renderer measures,
// this decides.
#pragma once
#include <cstddef>

#include "analysis/driver_profile.hpp"

namespace pv {

class DrawChunkTuner {
 public:
  DrawChunkTuner() = default;
  explicit DrawChunkTuner(const DrawChunkTuning& tuning) : tuning_(tuning), chosen_(tuning.small) {}

  struct Plan {
    std::size_t chunk = 0;
    bool measure = false;  // time this frame's lit pass (glFinish before and after) and record() it
  };
  // The plan for the next frame of this many triangles. The first frame that
  // could be tuned is neither timed nor changed (`render` draws only that
  // one; the renderer does not ask for the bands of a large image).
  Plan next(std::size_t triangles);
  // The measured frame's milliseconds, after a next() that asked for them.
  void record(double ms);
  std::size_t chosen() const { return chosen_; }

 private:
  DrawChunkTuning tuning_;
  long frames_ = -1;  // frames planned that could be tuned
  int pending_ = -1;  // the probe frame awaiting its time: its place in the round
  double sum_[2] = {0.0, 0.0};
  std::size_t chosen_ = tuning_.small;
};

}  // namespace pv
