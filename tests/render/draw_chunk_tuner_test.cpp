// The draw chunk's probe round, fed made-up frame times: the first frame is
// left alone, the round draws each candidate for a group of frames, the first
// of each not counted, and keeps the faster for good; small frames are never
// tuned, and two kinds of frame drawn alternately fall alike into both sums.
#include <gtest/gtest.h>

#include <vector>

#include "render/draw_chunk_tuner.hpp"

namespace pv {
namespace draw_chunk_tuner_test {
namespace {

using T = DrawChunkTuner;
constexpr std::size_t kBig = 1'000'000;
const DrawChunkTuning kTuning = DriverProfile::llvmpipe().tuning;
const std::size_t kSmall = kTuning.small, kLarge = kTuning.large;
const int kGroup = kTuning.group, kProbeFrames = kTuning.probe_frames();

// Runs n frames of kBig triangles; time(chunk, frame) is a measured frame's ms.
// Returns each frame's chunk; *measured, when given, the frames measured.
template <class Time>
std::vector<std::size_t> frames(T& t, int n, Time time, std::vector<int>* measured = nullptr) {
  std::vector<std::size_t> chunks;
  for (int f = 0; f < n; ++f) {
    const T::Plan p = t.next(kBig);
    chunks.push_back(p.chunk);
    if (!p.measure) continue;
    t.record(time(p.chunk, f));
    if (measured) measured->push_back(f);
  }
  return chunks;
}

TEST(DrawChunkTuner, KeepsTheFasterCandidateAfterItsRound) {
  T slow_flushes{kTuning};  // large calls faster: the machine whose hand-offs cost
  std::vector<int> measured;
  const auto a = frames(
      slow_flushes, 1 + kProbeFrames + 300, [](std::size_t c, int) { return c == kLarge ? 89.0 : 120.0; },
      &measured);
  EXPECT_EQ(a[0], kSmall) << "the first frame is left alone";
  const std::vector<std::size_t> round = {kSmall, kSmall, kSmall, kLarge, kLarge, kLarge};
  EXPECT_EQ(std::vector<std::size_t>(a.begin() + 1, a.begin() + 1 + kProbeFrames), round);
  EXPECT_EQ(measured, (std::vector<int>{2, 3, 5, 6})) << "each group's first frame is not counted";
  for (std::size_t f = 1 + kProbeFrames; f < a.size(); ++f) ASSERT_EQ(a[f], kLarge) << f;
  EXPECT_EQ(slow_flushes.chosen(), kLarge);

  T fast_flushes{kTuning};  // small calls faster: the default stays
  const auto b = frames(fast_flushes, 1 + kProbeFrames + 5,
                        [](std::size_t c, int) { return c == kLarge ? 225.0 : 88.0; });
  for (std::size_t f = 1 + kProbeFrames; f < b.size(); ++f) EXPECT_EQ(b[f], kSmall) << f;
}

TEST(DrawChunkTuner, TheFirstFrameOfAGroupDoesNotCount) {
  // The first large frame pays once for llvmpipe's binning memory and the next ones do not:
  // counted, that one frame would make the large chunk lose.
  T t{kTuning};
  const auto c = frames(t, 1 + kProbeFrames + 1, [](std::size_t chunk, int f) {
    if (chunk == kSmall) return 120.0;
    return f == 1 + kGroup ? 280.0 : 86.0;
  });
  EXPECT_EQ(c.back(), kLarge);
}

TEST(DrawChunkTuner, SmallFramesAndUnrecordedFramesChangeNothing) {
  T t{kTuning};
  for (int f = 0; f < 50; ++f) {
    const T::Plan p = t.next(kTuning.min_triangles() - 1);
    EXPECT_EQ(p.chunk, kSmall);
    EXPECT_FALSE(p.measure);
  }
  // Plans asked for but never recorded (frames that failed) leave the sums alone.
  T u{kTuning};
  for (int f = 0; f <= kProbeFrames; ++f) (void)u.next(kBig);
  EXPECT_EQ(u.next(kBig).chunk, kSmall) << "no time recorded: the default stays";
}

TEST(DrawChunkTuner, TwoKindsOfFrameDrawnAlternatelyFallAlike) {
  // Even frames are cheap (culled), odd ones dear; the chunk makes no difference
  // but on the cheap kind: each sum holds one frame of each kind, so that
  // decides, beyond the margin (180 against 179 keeps the default, 160 does not).
  for (const double large_extra : {-1.0, -20.0}) {
    T t{kTuning};
    const auto c = frames(t, 1 + kProbeFrames + 2, [&](std::size_t chunk, int f) {
      const bool cheap = f % 2 == 0;
      return (cheap ? 60.0 : 120.0) + (chunk == kLarge && cheap ? large_extra : 0.0);
    });
    EXPECT_EQ(c.back(), large_extra > -10 ? kSmall : kLarge) << large_extra;
  }
}

}  // namespace
}  // namespace draw_chunk_tuner_test
}  // namespace pv
