// Reading large mesh files on two threads: the size above which a reader
// splits its work in two, and the runner that joins the halves and reports
// the error of the earlier half first (the first error in file order).
#pragma once
#include <cstddef>
#include <cstdint>
#include <exception>
#include <thread>
#include <vector>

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

// Faults in [begin, end) (whole pages) on two threads, without touching its
// contents as objects (madvise MADV_POPULATE_WRITE; nothing where the kernel
// lacks it). On a virtual machine a page of fresh memory costs most the first
// time it is touched: this one measured 0.5 GB/s on one thread against 1.3
// on two (README "Speed").
void prefault_in_two_parts(void* begin, void* end);

// v.reserve(n), the storage past v's elements faulted in on two threads when
// it is large (8 MiB or more).
template <class T>
void reserve_prefaulted(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  if (n > v.size() && (n - v.size()) * sizeof(T) >= (std::size_t(8) << 20)) {
    auto* storage = reinterpret_cast<unsigned char*>(v.data());
    prefault_in_two_parts(storage + v.size() * sizeof(T), storage + n * sizeof(T));
  }
}

// v.resize(n) after reserve_prefaulted: the zero-fill of resize() then writes
// pages already there instead of faulting each one in on this thread.
template <class T>
void resize_prefaulted(std::vector<T>& v, std::size_t n) {
  if (n > v.size()) reserve_prefaulted(v, n);
  v.resize(n);
}

}  // namespace pv::mesh_detail
