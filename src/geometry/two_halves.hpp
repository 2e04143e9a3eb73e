// Running a pass over [0, n) in two halves on two threads when it is large
// enough to pay for the thread (the flat buffer, the GPU upload's normals and
// positions).
#pragma once
#include <cstddef>
#include <thread>

namespace pv {

inline constexpr std::size_t kTwoHalvesMinItems = 200000;

// range(begin, end) -> bool over [0, n): in two halves on two threads from
// kTwoHalvesMinItems items on a machine with two, else at once; true when
// every call returned true.
template <class Range>
bool in_two_halves(std::size_t n, const Range& range) {
  if (n < kTwoHalvesMinItems || std::thread::hardware_concurrency() < 2) return range(std::size_t(0), n);
  const std::size_t mid = n / 2;
  bool upper = false;
  std::thread helper([&] { upper = range(mid, n); });
  const bool lower = range(std::size_t(0), mid);
  helper.join();
  return lower && upper;
}

}  // namespace pv
