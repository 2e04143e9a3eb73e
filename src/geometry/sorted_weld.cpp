// Exact-position welding by sorting: a 32-bit hash of each position's bit
// pattern, radix-sorted with its index; only positions of one hash are compared.
#include "geometry/sorted_weld.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <numeric>
#include <span>
#include <stdexcept>

#include "geometry/radix_sort.hpp"

namespace pv {
namespace {

using Bits = std::array<std::uint64_t, 3>;

Bits bits_of(const glm::dvec3& p) {
  const glm::dvec3 q = p + glm::dvec3(0.0);  // -0 + 0 = +0
  Bits b;
  std::memcpy(b.data(), &q, sizeof b);
  return b;
}

// The high half of a multiply-xorshift mix: every bit of the pattern reaches it.
std::uint32_t bits_hash(const Bits& b) {
  std::uint64_t h = b[0] * 0x9e3779b97f4a7c15ull;
  h = (h ^ (h >> 29) ^ b[1]) * 0xbf58476d1ce4e5b9ull;
  h = (h ^ (h >> 31) ^ b[2]) * 0x94d049bb133111ebull;
  return static_cast<std::uint32_t>((h ^ (h >> 29)) >> 32);
}

struct Entry {
  std::uint32_t hash, v;
};

// One hash's entries, in ascending index: sorted stably by bit pattern, each
// index of a pattern then takes the first (lowest) one's canon.
void weld_run(const std::vector<glm::dvec3>& positions, std::span<Entry> run, VertexWeld& w) {
  std::stable_sort(run.begin(), run.end(), [&](const Entry& l, const Entry& r) {
    return bits_of(positions[l.v]) < bits_of(positions[r.v]);
  });
  for (std::size_t k = 1; k < run.size(); ++k) {
    if (bits_of(positions[run[k].v]) != bits_of(positions[run[k - 1].v])) continue;
    if (w.canon.empty()) {
      w.canon.resize(positions.size());
      std::iota(w.canon.begin(), w.canon.end(), 0u);
    }
    w.canon[run[k].v] = w.canon[run[k - 1].v];
  }
}

}  // namespace

VertexWeld weld_exact_positions(const std::vector<glm::dvec3>& positions) {
  if (positions.size() > UINT32_MAX) throw std::length_error("too many positions to weld");
  std::vector<Entry> e(positions.size());
  for (std::uint32_t v = 0; v < e.size(); ++v) e[v] = {bits_hash(bits_of(positions[v])), v};
  radix_sort_by_key(e, [](const Entry& x) { return x.hash; });  // stable: indices ascend within a hash
  VertexWeld w;
  for (std::size_t i = 0; i < e.size();) {
    std::size_t j = i + 1;
    while (j < e.size() && e[j].hash == e[i].hash) ++j;
    if (j - i > 1) weld_run(positions, std::span(e).subspan(i, j - i), w);
    i = j;
  }
  return w;
}

}  // namespace pv
