// Corner welding: a recent-corner cache in front, buckets of what it misses.
#include "geometry/corner_weld.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <span>

#include "geometry/little_endian.hpp"
#include "geometry/prefault.hpp"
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

// finish() welds the kept corners in 1024 buckets by the hash's top 10 bits
// (a few thousand corners each at 4M triangles: the table of one stays in the
// core's own cache).
constexpr int kBucketBits = 10;
constexpr std::size_t kBuckets = std::size_t(1) << kBucketBits;
constexpr int kBucketShift = 32 - kBucketBits;
// canon[g] of a corner found again: the first corner with its bits, so marked.
constexpr std::uint32_t kRepeat = 0x80000000u;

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
  if (n >= kRepeat) return false;  // more corners than 32-bit indices number (no reader gets here)
  sorted_buckets_ = 0;
  for (Part& part : parts_) std::vector<Recent>().swap(part.recent);
  auto key_of = [&](std::uint32_t g) -> const Key& {
    return g < n0 ? parts_[0].keys[g] : parts_[1].keys[g - n0];
  };
  auto same = [](const Key& a, const Key& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };

  // The kept corners go to buckets by the hash's top bits: each part's thread
  // counts its own, then scatters them (numbered after the parts before it)
  // into the bucket's slice, part 0's before part 1's, so a bucket's ids
  // ascend in file order. canon[g] is g or, for a corner found again, the
  // first kept corner with its bits, marked kRepeat; each thread starts its
  // part's run of canon as its own ids.
  std::vector<std::size_t> cursor[2] = {std::vector<std::size_t>(kBuckets),
                                        std::vector<std::size_t>(kBuckets)};
  in_two_parts(
      n,
      [&](int p) {
        for (const Entry& e : parts_[p].entries) ++cursor[p][e.hash >> kBucketShift];
      },
      threads);
  std::vector<std::size_t> start(kBuckets + 1, 0);  // bucket b: [start[b], start[b + 1])
  for (std::size_t b = 0; b < kBuckets; ++b) {
    start[b + 1] = start[b] + cursor[0][b] + cursor[1][b];
    cursor[1][b] = start[b] + cursor[0][b];
    cursor[0][b] = start[b];
  }
  auto bucketed = std::make_unique_for_overwrite<Entry[]>(n);
  const auto canon = std::make_unique_for_overwrite<std::uint32_t[]>(n);
  in_two_parts(
      n,
      [&](int p) {
        const auto first = static_cast<std::uint32_t>(p == 0 ? 0 : n0);
        std::vector<std::size_t>& at = cursor[p];
        for (const Entry& e : parts_[p].entries) {
          bucketed[at[e.hash >> kBucketShift]++] = {e.hash, e.id + first};
          canon[e.id + first] = e.id + first;
        }
        std::vector<Entry>().swap(parts_[p].entries);
      },
      threads);

  // A bucket a crafted file fills with patterns of one hash (or of hashes that
  // crowd one stretch of the table) is welded by sorting its bits instead, so
  // no bucket costs more than m log m.
  std::atomic<std::size_t> sorted_buckets{0};
  auto weld_sorted = [&](std::span<Entry> bucket) {
    ++sorted_buckets;
    for (const Entry& e : bucket) canon[e.id] = e.id;
    std::stable_sort(bucket.begin(), bucket.end(), [&](const Entry& l, const Entry& r) {
      const Key &a = key_of(l.id), &b = key_of(r.id);
      return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
    });
    std::size_t repeats = 0;
    for (std::size_t k = 1, first = 0; k < bucket.size(); ++k) {
      if (!same(key_of(bucket[k].id), key_of(bucket[first].id))) {
        first = k;
        continue;
      }
      canon[bucket[k].id] = bucket[first].id | kRepeat;  // stable: the first has the lowest id
      ++repeats;
    }
    return repeats;
  };
  // Each bucket is welded through an open-addressed table of its own, at most
  // half full, indexed by the hash's low bits: a corner whose hash and bits
  // are in the table is found again, any other goes in. In ascending id order
  // the table holds each pattern's first corner.
  struct Slot {
    std::uint32_t hash, id_plus_one;  // id_plus_one 0: empty
  };
  auto weld_bucket = [&](std::span<Entry> bucket, std::vector<Slot>& table) -> std::size_t {
    std::size_t size = 16;
    while (size < 2 * bucket.size()) size *= 2;
    if (table.size() < size) table.resize(size);
    std::fill_n(table.begin(), size, Slot{0, 0});
    const auto mask = static_cast<std::uint32_t>(size - 1);
    std::size_t repeats = 0, probes = 0;
    const std::size_t budget = 8 * bucket.size() + 64;
    for (const Entry& e : bucket)
      for (std::uint32_t i = e.hash & mask;; i = (i + 1) & mask) {
        Slot& slot = table[i];
        if (slot.id_plus_one == 0) {
          slot = {e.hash, e.id + 1};
          break;
        }
        if (slot.hash == e.hash && same(key_of(slot.id_plus_one - 1), key_of(e.id))) {
          canon[e.id] = (slot.id_plus_one - 1) | kRepeat;
          ++repeats;
          break;
        }
        if (++probes > budget) return weld_sorted(bucket);
      }
    return repeats;
  };
  // The lower half of the buckets on one thread, the upper on the other: a
  // corner is in one bucket, so the two write apart in canon.
  std::size_t repeats_in[2] = {0, 0};
  in_two_parts(
      n,
      [&](int t) {
        std::vector<Slot> table;
        for (std::size_t b = t ? kBuckets / 2 : 0, end = t ? kBuckets : kBuckets / 2; b < end; ++b)
          repeats_in[t] +=
              weld_bucket(std::span<Entry>(bucketed.get() + start[b], start[b + 1] - start[b]), table);
      },
      threads);
  sorted_buckets_ = sorted_buckets;
  const std::size_t repeats = repeats_in[0] + repeats_in[1];
  bucketed.reset();
  if (n - repeats > max_positions) return false;

  // Numbered in file order: a corner's first keeping is its first appearance,
  // and the corner a repeat names comes before it, so is numbered already.
  reserve_prefaulted(positions, positions.size() + (n - repeats));
  auto next = static_cast<std::uint32_t>(positions.size());
  for (std::uint32_t g = 0; g < n; ++g) {
    if (canon[g] & kRepeat) {
      canon[g] = canon[canon[g] & ~kRepeat];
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
