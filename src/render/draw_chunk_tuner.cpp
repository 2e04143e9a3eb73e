// The draw chunk's probe round (see draw_chunk_tuner.hpp).
#include "render/draw_chunk_tuner.hpp"

namespace pv {

DrawChunkTuner::Plan DrawChunkTuner::next(std::size_t triangles) {
  pending_ = -1;
  const int group = tuning_.group, probes = tuning_.probe_frames();
  if (triangles < tuning_.min_triangles() || frames_ >= probes)
    return {chosen_, false};  // none, or round over
  if (++frames_ == 0) return {chosen_, false};
  const int at = int(frames_ - 1);
  const std::size_t candidate = at / group ? tuning_.large : tuning_.small;
  if (at % group == 0) return {candidate, false};  // the group's first frame: not counted
  pending_ = at;
  return {candidate, true};
}

void DrawChunkTuner::record(double ms) {
  if (pending_ < 0) return;
  sum_[pending_ / tuning_.group] += ms;
  if (pending_ == tuning_.probe_frames() - 1)  // the round's last frame
    chosen_ = sum_[1] < (1.0 - tuning_.margin) * sum_[0] ? tuning_.large : tuning_.small;
  pending_ = -1;
}

}  // namespace pv
