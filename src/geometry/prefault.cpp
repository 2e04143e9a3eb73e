// Faulting in fresh memory on two threads (see prefault.hpp).
#include "geometry/prefault.hpp"

#include <cstdint>

#include <sys/mman.h>
#include <unistd.h>

#include "base/parallel.hpp"

namespace pv {

void prefault_in_two_parts(void* begin, void* end) {
#ifdef MADV_POPULATE_WRITE
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const auto lo = (reinterpret_cast<std::uintptr_t>(begin) + page - 1) / page * page;
  const auto hi = reinterpret_cast<std::uintptr_t>(end) / page * page;
  if (hi <= lo) return;
  const std::uintptr_t mid = lo + (hi - lo) / 2 / page * page;
  // Failure (an older kernel: EINVAL) leaves the pages to be faulted in when written.
  in_two_parts(hi - lo, [&](int part) {
    const std::uintptr_t a = part ? mid : lo, b = part ? hi : mid;
    if (b > a) (void)::madvise(reinterpret_cast<void*>(a), b - a, MADV_POPULATE_WRITE);
  });
#else
  (void)begin, (void)end;
#endif
}

}  // namespace pv
