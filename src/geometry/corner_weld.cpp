// Corner welding: a recent-corner cache in front, a radix sort of what it misses.
#include "geometry/corner_weld.hpp"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <numeric>
#include <span>

#include "geometry/little_endian.hpp"
#include "geometry/radix_sort.hpp"
#include "geometry/two_halves.hpp"

namespace pv {
namespace {

// -0 (sign bit alone) is +0; every other pattern is itself.
std::uint32_t plus_zero(std::uint32_t b) { return b == 0x80000000u ? 0u : b; }

float to_float(std::uint32_t bits) {
  float f;
  static_assert(sizeof f == sizeof bits);
  __builtin_memcpy(&f, &bits, sizeof f);
  return f;
}

constexpr std::size_t kMaxRecent = 1u << 16;  // 1 MiB of cache a part

}  // namespace

// A multiply-xorshift mix of all 96 bits.
std::uint64_t CornerWelder::hash_bits(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  std::uint64_t h = (std::uint64_t(y) << 32 | x) * 0x9e3779b97f4a7c15ull;
  h = ((h ^ (h >> 32)) ^ z) * 0xbf58476d1ce4e5b9ull;
  h = (h ^ (h >> 29)) * 0x94d049bb133111ebull;
  return h ^ (h >> 32);
}

CornerWelder::CornerWelder(std::size_t corners_hint0, std::size_t corners_hint1) {
  const std::size_t hints[2] = {corners_hint0, corners_hint1};
  for (int p = 0; p < 2; ++p) {
    Part& part = parts_[p];
    std::size_t size = 64;
    int bits = 6;
    while (size < kMaxRecent && size < hints[p]) size *= 2, ++bits;
    part.recent.resize(size);
    part.recent_shift = 64 - bits;
    // A closed triangle mesh has about a sixth as many positions as corners;
    // the cache keeps a few more than that.
    part.keys.reserve(hints[p] / 5 + 16);
    part.entries.reserve(hints[p] / 5 + 16);
  }
}

void CornerWelder::add_triangles(int p, const unsigned char* records, std::size_t count, std::size_t stride,
                                 std::uint32_t* ids) {
  Part& part = parts_[p];
  Recent* const recent = part.recent.data();
  const int shift = part.recent_shift;
  for (std::size_t t = 0; t < count; ++t) {
    const unsigned char* c = records + t * stride;
    for (int k = 0; k < 3; ++k, c += 12) {
      const Key key{plus_zero(le32(c)), plus_zero(le32(c + 4)), plus_zero(le32(c + 8))};
      const std::uint64_t h = hash_bits(key.x, key.y, key.z);
      Recent& r = recent[h >> shift];
      if (r.id != ~0u && r.key.x == key.x && r.key.y == key.y && r.key.z == key.z) {
        *ids++ = r.id;
        continue;
      }
      const auto id = static_cast<std::uint32_t>(part.keys.size());
      part.keys.push_back(key);
      part.entries.push_back({static_cast<std::uint32_t>(h), id});
      r = {key, id};
      *ids++ = id;
    }
  }
}

bool CornerWelder::finish(std::vector<glm::dvec3>& positions, std::span<std::uint32_t> ids0,
                          std::span<std::uint32_t> ids1, bool threads, std::size_t max_positions) {
  const std::size_t n0 = parts_[0].keys.size(), n = n0 + parts_[1].keys.size();
  for (Part& part : parts_) std::vector<Recent>().swap(part.recent);
  // Each part's kept corners numbered after the parts before it and sorted by
  // hash on its own thread (stable: ids ascend within a hash), each with its
  // own slice of the merge's array as scratch: no other array is made for it.
  auto merged = std::make_unique_for_overwrite<Entry[]>(n);
  const std::span<Entry> sorted(merged.get(), n);
  in_two_parts(
      n,
      [&](int p) {
        std::vector<Entry>& entries = parts_[p].entries;
        if (p == 1)
          for (Entry& e : entries) e.id += static_cast<std::uint32_t>(n0);
        radix_sort_by_key(std::span<Entry>(entries), sorted.subspan(p == 0 ? 0 : n0, entries.size()),
                          [](const Entry& e) { return e.hash; });
      },
      threads);
  auto key_of = [&](std::uint32_t g) -> const Key& {
    return g < n0 ? parts_[0].keys[g] : parts_[1].keys[g - n0];
  };
  auto same = [](const Key& a, const Key& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };

  // canon[g]: the first kept corner with g's bits. Runs of one hash are
  // welded by comparing bits; a long run (only a crafted file makes one) is
  // sorted by bits first, so no run costs more than n log n. Returns the
  // corners found again in the run-aligned range `range` of the merge.
  std::vector<std::uint32_t> canon(n);
  std::iota(canon.begin(), canon.end(), 0u);
  auto weld_runs = [&](std::span<Entry> range) {
    std::size_t repeats = 0;
    for (std::size_t i = 0, m = range.size(); i < m;) {
      std::size_t j = i + 1;
      while (j < m && range[j].hash == range[i].hash) ++j;
      if (j - i <= 8) {
        for (std::size_t k = i + 1; k < j; ++k)
          for (std::size_t f = i; f < k; ++f)
            if (canon[range[f].id] == range[f].id && same(key_of(range[f].id), key_of(range[k].id))) {
              canon[range[k].id] = range[f].id;
              ++repeats;
              break;
            }
      } else {
        auto run = range.subspan(i, j - i);
        std::stable_sort(run.begin(), run.end(), [&](const Entry& l, const Entry& r) {
          const Key &a = key_of(l.id), &b = key_of(r.id);
          return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
        });
        for (std::size_t k = 1; k < run.size(); ++k)
          if (same(key_of(run[k].id), key_of(run[k - 1].id))) {
            canon[run[k].id] = canon[run[k - 1].id];
            ++repeats;
          }
      }
      i = j;
    }
    return repeats;
  };
  // Merged (std::merge is stable: part 0 first on equal hashes), so one hash's
  // ids ascend in file order, and welded: the hashes below 2^31 on one thread,
  // the others on the other (a run of one hash never crosses that line; the
  // runs' corners are distinct, so the two write apart in canon).
  const std::vector<Entry>* const entries[2] = {&parts_[0].entries, &parts_[1].entries};
  std::size_t below[2];
  for (int p = 0; p < 2; ++p)
    below[p] = std::size_t(std::lower_bound(entries[p]->begin(), entries[p]->end(), 0x80000000u,
                                            [](const Entry& e, std::uint32_t h) { return e.hash < h; }) -
                           entries[p]->begin());
  std::size_t repeats_in[2] = {0, 0};
  in_two_parts(
      n,
      [&](int t) {
        const auto b0 = entries[0]->begin() + (t ? std::ptrdiff_t(below[0]) : 0);
        const auto e0 = t ? entries[0]->end() : entries[0]->begin() + std::ptrdiff_t(below[0]);
        const auto b1 = entries[1]->begin() + (t ? std::ptrdiff_t(below[1]) : 0);
        const auto e1 = t ? entries[1]->end() : entries[1]->begin() + std::ptrdiff_t(below[1]);
        const std::size_t at = t ? below[0] + below[1] : 0;
        std::merge(b0, e0, b1, e1, sorted.begin() + std::ptrdiff_t(at),
                   [](const Entry& l, const Entry& r) { return l.hash < r.hash; });
        repeats_in[t] = weld_runs(sorted.subspan(at, std::size_t((e0 - b0) + (e1 - b1))));
      },
      threads);
  for (Part& part : parts_) std::vector<Entry>().swap(part.entries);
  const std::size_t repeats = repeats_in[0] + repeats_in[1];
  merged.reset();
  if (n - repeats > max_positions) return false;

  // Numbered in file order: a corner's first keeping is its first appearance.
  positions.reserve(positions.size() + (n - repeats));
  auto next = static_cast<std::uint32_t>(positions.size());
  for (std::uint32_t g = 0; g < n; ++g) {
    if (canon[g] != g) {
      canon[g] = canon[canon[g]];  // an earlier corner's, already numbered
      continue;
    }
    const Key& k = key_of(g);
    positions.emplace_back(to_float(k.x), to_float(k.y), to_float(k.z));
    canon[g] = next++;
  }
  for (Part& part : parts_) std::vector<Key>().swap(part.keys);
  in_two_parts(
      ids0.size() + ids1.size(),
      [&](int p) {
        if (p == 0)
          for (std::uint32_t& id : ids0) id = canon[id];
        else
          for (std::uint32_t& id : ids1) id = canon[n0 + id];
      },
      threads);
  return true;
}

}  // namespace pv
