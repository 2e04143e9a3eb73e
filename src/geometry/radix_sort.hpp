// A stable LSD radix sort on a 32-bit key: linear time and sequential memory
// traffic, where a comparison sort or a hash table would jump about a large array.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

namespace pv {

// Sorts v by key(element) (a std::uint32_t), stably: four passes of 8 bits
// (256 write streams, few enough that each stream's next line stays in the
// cache; 11-bit digits would need 2048), each a scatter; the
// four counts are taken in one first pass. tmp: scratch of v's size, whose contents
// are left undefined (an even number of passes ends in v).
template <class T, class Key>
void radix_sort_by_key(std::span<T> v, std::span<T> tmp, Key key) {
  constexpr int kBits = 8, kPasses = 4;
  static_assert(kPasses % 2 == 0, "the sorted elements end in v");
  constexpr std::uint32_t kMask = (1u << kBits) - 1;
  std::vector<std::array<std::size_t, kPasses>> count(std::size_t(1) << kBits);
  for (const T& x : v) {
    const std::uint32_t k = key(x);
    for (int p = 0; p < kPasses; ++p) ++count[(k >> (p * kBits)) & kMask][p];
  }
  T* from = v.data();
  T* to = tmp.data();
  for (int p = 0; p < kPasses; ++p) {
    std::size_t sum = 0;
    for (auto& c : count) sum += std::exchange(c[p], sum);
    for (std::size_t i = 0; i < v.size(); ++i)
      to[count[(key(from[i]) >> (p * kBits)) & kMask][p]++] = from[i];
    std::swap(from, to);
  }
}

// The same with scratch of its own, never initialised (it is written before it is read).
template <class T, class Key>
void radix_sort_by_key(std::vector<T>& v, Key key) {
  const auto tmp = std::make_unique_for_overwrite<T[]>(v.size());
  radix_sort_by_key(std::span<T>(v), std::span<T>(tmp.get(), v.size()), key);
}

}  // namespace pv
