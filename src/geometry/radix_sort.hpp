// A stable LSD radix sort on a 32-bit key: linear time and sequential memory
// traffic, where a comparison sort or a hash table would jump about a large array.
#pragma once
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace pv {

// Sorts v by key(element) (a std::uint32_t), stably: four passes of 8 bits
// (256 write streams: faster here than three passes of 11 bits), each a scatter; the
// four counts are taken in one first pass.
template <class T, class Key>
void radix_sort_by_key(std::vector<T>& v, Key key) {
  constexpr int kBits = 8, kPasses = 4;
  constexpr std::uint32_t kMask = (1u << kBits) - 1;
  std::vector<std::array<std::size_t, kPasses>> count(std::size_t(1) << kBits);
  for (const T& x : v) {
    const std::uint32_t k = key(x);
    for (int p = 0; p < kPasses; ++p) ++count[(k >> (p * kBits)) & kMask][p];
  }
  std::vector<T> tmp(v.size());
  for (int p = 0; p < kPasses; ++p) {
    std::size_t sum = 0;
    for (auto& c : count) sum += std::exchange(c[p], sum);
    for (const T& x : v) tmp[count[(key(x) >> (p * kBits)) & kMask][p]++] = x;
    v.swap(tmp);
  }
}

}  // namespace pv
