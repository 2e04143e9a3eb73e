// The two-thread threshold of the mesh readers.
#include "io/mesh_parallel.hpp"

#include <atomic>

namespace pv::mesh_detail {
namespace {

std::atomic<std::size_t> g_min_elements{kParallelMinElements};

}  // namespace

std::size_t parallel_min_elements() { return g_min_elements.load(std::memory_order_relaxed); }

void set_parallel_min_elements(std::size_t n) { g_min_elements.store(n, std::memory_order_relaxed); }

bool use_two_threads(std::size_t elements) {
  return elements > parallel_min_elements() && std::thread::hardware_concurrency() >= 2;
}

}  // namespace pv::mesh_detail
