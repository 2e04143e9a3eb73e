// Splitting a pass in two parts on two threads, the one way phongview does it
// (mesh readers, welding, the flat buffer, the GPU upload's arrays, the
// closed-surface proof): the second part runs on a helper thread, the first
// on the caller's, and an exception from either is passed on to the caller.
#pragma once
#include <cstddef>
#include <exception>
#include <thread>

namespace pv {

// Items of work (vertices, faces, corners, bytes / 2) from which a pass is
// split in two by default: below it a thread's start and join cost more than
// half the pass. Chosen by bench/core_import.cpp's BM_ImportThreads (one
// thread against two on the benchmark spheres); callers and tests may pass
// another minimum.
inline constexpr std::size_t kTwoThreadMinItems = 200'000;

// True when `items` of work should go to two threads: at least min_items of
// them, and a machine with two hardware threads.
inline bool use_two_threads(std::size_t items, std::size_t min_items = kTwoThreadMinItems) {
  return items >= min_items && std::thread::hardware_concurrency() >= 2;
}

// part(0) and part(1): on two threads when `two` (part(1) on a helper), else
// one after the other. The parts are the first and second halves of the work
// in its order, so part 0's exception, if any, is the one thrown; part 1's
// only when part 0 returned (one after the other, part 1 does not run once
// part 0 has thrown).
template <class Part>
void run_two_parts(const Part& part, bool two) {
  if (!two) {
    part(0);
    part(1);
    return;
  }
  std::exception_ptr err[2];
  std::thread helper([&] {
    try {
      part(1);
    } catch (...) {
      err[1] = std::current_exception();
    }
  });
  try {
    part(0);
  } catch (...) {
    err[0] = std::current_exception();
  }
  helper.join();
  for (const auto& e : err)
    if (e) std::rethrow_exception(e);
}

// run_two_parts with two threads when `threads` is set and use_two_threads(work).
template <class Part>
void in_two_parts(std::size_t work, const Part& part, bool threads = true) {
  run_two_parts(part, threads && use_two_threads(work));
}

// range(begin, end) -> bool over [0, n): in two halves on two threads when
// use_two_threads(n), else at once; true when every call returned true.
template <class Range>
bool in_two_halves(std::size_t n, const Range& range) {
  if (!use_two_threads(n)) return range(std::size_t(0), n);
  const std::size_t mid = n / 2;
  bool ok[2] = {false, false};
  run_two_parts([&](int part) { ok[part] = part ? range(mid, n) : range(std::size_t(0), mid); }, true);
  return ok[0] && ok[1];
}

}  // namespace pv
