// Running a pass over [0, n) in two halves on two threads when it is large
// enough to pay for the thread (the flat buffer, the GPU upload's normals and
// positions, the quick closed-surface proof).
#pragma once
#include <cstddef>
#include <thread>

namespace pv {

inline constexpr std::size_t kTwoHalvesMinItems = 200000;

// part(0) and part(1): on two threads when `threads` is set, there are at
// least kTwoHalvesMinItems items of work and the machine has two cores; else
// one after the other.
template <class Part>
void in_two_parts(std::size_t work, const Part& part, bool threads = true) {
  if (!threads || work < kTwoHalvesMinItems || std::thread::hardware_concurrency() < 2) {
    part(0), part(1);
    return;
  }
  std::thread helper([&] { part(1); });
  part(0);
  helper.join();
}

// range(begin, end) -> bool over [0, n): in two halves on two threads from
// kTwoHalvesMinItems items on a machine with two, else at once; true when
// every call returned true.
template <class Range>
bool in_two_halves(std::size_t n, const Range& range) {
  if (n < kTwoHalvesMinItems || std::thread::hardware_concurrency() < 2) return range(std::size_t(0), n);
  const std::size_t mid = n / 2;
  bool ok[2] = {false, false};
  in_two_parts(n, [&](int part) { ok[part] = part ? range(mid, n) : range(std::size_t(0), mid); });
  return ok[0] && ok[1];
}

}  // namespace pv
