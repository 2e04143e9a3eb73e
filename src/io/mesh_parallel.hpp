// Reading large mesh files on two threads: the size above which a reader
// splits its work in two, and the runner that joins the halves and reports
// the error of the earlier half first (the first error in file order).
#pragma once
#include <cstddef>
#include <exception>
#include <thread>

namespace pv::mesh_detail {

// Elements (vertices, faces, lines or triangles) above which a reader uses two
// threads; below it the serial path runs. The default keeps small files serial.
inline constexpr std::size_t kParallelMinElements = 200'000;

// The threshold in force: kParallelMinElements unless a test lowers it to run
// the two-thread path on small inputs (never changed while a reader runs).
std::size_t parallel_min_elements();
void set_parallel_min_elements(std::size_t n);

// True when a reader of `elements` elements should split them in two: above
// the threshold and with at least two hardware threads.
bool use_two_threads(std::size_t elements);

// Runs part(0) on this thread and part(1) on a helper, then joins. Parts cover
// the input in file order, so part 0's exception, if any, is the one thrown;
// part 1's only when part 0 succeeded.
template <class Part>
void run_two_parts(Part&& part) {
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

}  // namespace pv::mesh_detail
