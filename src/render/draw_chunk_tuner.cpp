// The draw chunk's probe round (see draw_chunk_tuner.hpp).
#include "render/draw_chunk_tuner.hpp"

namespace pv {

DrawChunkTuner::Plan DrawChunkTuner::next(std::size_t triangles) {
  pending_ = -1;
  if (triangles < kMinTriangles || frames_ >= kProbeFrames) return {chosen_, false};  // none, or round over
  if (++frames_ == 0) return {chosen_, false};
  const int at = int(frames_ - 1);
  const std::size_t candidate = at / kGroup ? kLarge : kSmall;
  if (at % kGroup == 0) return {candidate, false};  // the group's first frame: not counted
  pending_ = at;
  return {candidate, true};
}

void DrawChunkTuner::record(double ms) {
  if (pending_ < 0) return;
  sum_[pending_ / kGroup] += ms;
  if (pending_ == kProbeFrames - 1)  // the round's last frame
    chosen_ = sum_[1] < (1.0 - kMargin) * sum_[0] ? kLarge : kSmall;
  pending_ = -1;
}

}  // namespace pv
