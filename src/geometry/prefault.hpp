// Faulting in fresh memory on two threads before it is written: the kernel
// maps and zeroes each page of fresh memory the first time it is touched, and
// on a virtual machine that costs more than writing the page; two threads
// share the cost. Used by the mesh readers and the weld.
#pragma once
#include <cstddef>
#include <vector>

namespace pv {

// Faults in [begin, end) (whole pages) on two threads, without touching its
// contents as objects (madvise MADV_POPULATE_WRITE; nothing where the kernel
// lacks it).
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

}  // namespace pv
