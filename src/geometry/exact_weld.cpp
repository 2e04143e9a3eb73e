// The exact weld: items bucketed by hash, each bucket radix-sorted in cache,
// patterns of one hash compared by their bits.
#include "geometry/exact_weld.hpp"

#include <algorithm>
#include <bit>
#include <memory>
#include <stdexcept>
#include <utility>

#include "base/parallel.hpp"
#include "geometry/prefault.hpp"

namespace pv {
namespace {

float to_float(std::uint32_t bits) {
  float f;
  static_assert(sizeof f == sizeof bits);
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

double to_double(std::uint64_t bits) {
  double d;
  static_assert(sizeof d == sizeof bits);
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

constexpr std::size_t kMaxRecent = 1u << 16;  // a welder's cache entries a part

// Items go to 1024 buckets by the top 10 bits of their 32-bit hash: at the
// sizes the readers meet, a bucket's items and its sort's scratch stay in the
// core's own cache.
constexpr int kBucketBits = 10;
constexpr std::size_t kBuckets = std::size_t(1) << kBucketBits;
constexpr int kBucketShift = 32 - kBucketBits;
// Within a bucket the hash's other 22 bits remain: a bucket is spread by
// their top bits over about as many bins as it has items, at most 2^12
// (one counting pass), and each bin then sorted by comparison.
constexpr int kRestBits = 32 - kBucketBits;
constexpr int kMaxBinBits = 12;
// canon[g] of an item found again: the first item with its bits, so marked.
constexpr std::uint32_t kRepeat = 0x80000000u;

// An item in a bucket: its hash above its index, so that sorting by the
// whole value sorts by hash and, within a hash, by index.
using Item = std::uint64_t;
std::uint32_t hash_of(Item e) { return static_cast<std::uint32_t>(e >> 32); }
std::uint32_t index_of(Item e) { return static_cast<std::uint32_t>(e); }

// The bucket's items (ascending index) sorted by their whole value, so by
// hash and, within a hash, by index: in out, of the bucket's size.
void sort_bucket(std::span<const Item> b, Item* out, std::vector<std::uint32_t>& count) {
  if (b.empty()) return;  // out may then be no array at all
  const int bits = std::min(kMaxBinBits, static_cast<int>(std::bit_width(b.size())));
  const int shift = 32 + kRestBits - bits;
  const std::size_t bins = std::size_t(1) << bits;
  count.assign(2 * bins + 1, 0);  // bin k: [count[k], count[k + 1]); its write cursor at count[bins + 1 + k]
  std::uint32_t* const at = count.data() + bins + 1;
  for (const Item e : b) ++count[((e >> shift) & (bins - 1)) + 1];
  for (std::size_t k = 1; k <= bins; ++k) count[k] += count[k - 1];
  std::copy_n(count.begin(), bins, at);
  for (const Item e : b) out[at[(e >> shift) & (bins - 1)]++] = e;
  for (std::size_t k = 0; k < bins; ++k) {
    Item* lo = out + count[k];
    Item* const hi = out + count[k + 1];
    if (hi - lo > 16) {
      std::sort(lo, hi);
      continue;
    }
    for (Item* i = lo + 1; i < hi; ++i)  // a bin holds a few items: insertion
      for (Item* j = i; j > lo && *j < *(j - 1); --j) std::swap(*j, *(j - 1));
  }
}

// Marks the repeats among the items [0, n): afterwards canon[g] is g for the
// first item of each pattern (lowest index) and (that first | kRepeat) for
// every later one; returns how many are repeats. key_of(g) gives item g's
// pattern (FloatBits or DoubleBits).
template <class KeyOf>
std::size_t mark_repeats(std::uint32_t n, const KeyOf& key_of, std::uint32_t* canon, bool threads) {
  const auto hash = [&](std::uint32_t g) { return static_cast<std::uint32_t>(weld_hash(key_of(g))); };
  const bool two = threads && use_two_threads(n);
  const std::uint32_t mid = n / 2;
  // Each half's thread counts its items per bucket, then scatters them
  // (half 0's before half 1's) into the bucket's slice: a bucket's items
  // ascend by index.
  std::vector<std::size_t> cursor[2] = {std::vector<std::size_t>(kBuckets),
                                        std::vector<std::size_t>(kBuckets)};
  run_two_parts(
      [&](int p) {
        for (std::uint32_t g = p ? mid : 0, end = p ? n : mid; g < end; ++g)
          ++cursor[p][hash(g) >> kBucketShift];
      },
      two);
  std::vector<std::size_t> start(kBuckets + 1, 0);  // bucket b: [start[b], start[b + 1])
  for (std::size_t b = 0; b < kBuckets; ++b) {
    start[b + 1] = start[b] + cursor[0][b] + cursor[1][b];
    cursor[1][b] = start[b] + cursor[0][b];
    cursor[0][b] = start[b];
  }
  const auto items = std::make_unique_for_overwrite<Item[]>(n);
  run_two_parts(
      [&](int p) {
        std::vector<std::size_t>& at = cursor[p];
        for (std::uint32_t g = p ? mid : 0, end = p ? n : mid; g < end; ++g) {
          const std::uint32_t h = hash(g);
          items[at[h >> kBucketShift]++] = Item(h) << 32 | g;
          canon[g] = g;
        }
      },
      two);

  // One hash's items, ascending by index: each takes the first with its bits.
  // All one pattern is the rule; patterns that share a hash (rare, or a
  // crafted file) are sorted by their bits first, stably, so no run costs
  // more than m log m.
  auto weld_run = [&](const Item* b, const Item* e, std::vector<std::uint32_t>& run) -> std::size_t {
    const auto first = index_of(*b);
    std::size_t repeats = 0;
    const Item* i = b + 1;
    for (; i < e && key_of(index_of(*i)) == key_of(first); ++i, ++repeats)
      canon[index_of(*i)] = first | kRepeat;
    if (i == e) return repeats;
    run.clear();
    for (const Item* j = b; j < e; ++j) run.push_back(index_of(*j));
    std::stable_sort(run.begin(), run.end(),
                     [&](std::uint32_t l, std::uint32_t r) { return key_of(l) < key_of(r); });
    repeats = 0;
    for (std::size_t k = 0, f = 0; k < run.size(); ++k) {
      if (!(key_of(run[k]) == key_of(run[f]))) f = k;
      canon[run[k]] = f == k ? run[k] : run[f] | kRepeat;  // stable: the first has the lowest index
      repeats += f != k;
    }
    return repeats;
  };
  // The lower half of the buckets on one thread, the upper on the other: an
  // item is in one bucket, so the two write apart in canon.
  std::size_t repeats[2] = {0, 0};
  run_two_parts(
      [&](int t) {
        std::vector<Item> sorted;
        std::vector<std::uint32_t> count, run;
        for (std::size_t bucket = t ? kBuckets / 2 : 0, end = t ? kBuckets : kBuckets / 2; bucket < end;
             ++bucket) {
          const std::span<const Item> in(items.get() + start[bucket], start[bucket + 1] - start[bucket]);
          if (sorted.size() < in.size()) sorted.resize(in.size());
          sort_bucket(in, sorted.data(), count);
          for (std::size_t i = 0; i < in.size();) {
            std::size_t j = i + 1;
            while (j < in.size() && hash_of(sorted[j]) == hash_of(sorted[i])) ++j;
            if (j - i > 1) repeats[t] += weld_run(sorted.data() + i, sorted.data() + j, run);
            i = j;
          }
        }
      },
      two);
  return repeats[0] + repeats[1];
}

}  // namespace

glm::dvec3 position_of(const FloatBits& b) { return {to_float(b.x), to_float(b.y), to_float(b.z)}; }
glm::dvec3 position_of(const DoubleBits& b) { return {to_double(b.x), to_double(b.y), to_double(b.z)}; }

template <class Key>
ExactWelder<Key>::ExactWelder(std::size_t corners_hint0, std::size_t corners_hint1) {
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
  }
}

template <class Key>
bool ExactWelder<Key>::finish(std::vector<glm::dvec3>& positions, std::span<std::uint32_t> ids0,
                              std::span<std::uint32_t> ids1, bool threads, std::size_t max_positions) {
  const std::size_t n0 = parts_[0].keys.size(), n = n0 + parts_[1].keys.size();
  if (n >= kRepeat) return false;  // more corners than 31-bit indices number (no reader gets here)
  for (Part& part : parts_) std::vector<Recent>().swap(part.recent);
  const Key* keys0 = parts_[0].keys.data();
  const Key* keys1 = parts_[1].keys.data();
  const auto key_of = [&](std::uint32_t g) -> const Key& { return g < n0 ? keys0[g] : keys1[g - n0]; };
  const auto canon = std::make_unique_for_overwrite<std::uint32_t[]>(n);
  const std::size_t repeats = mark_repeats(static_cast<std::uint32_t>(n), key_of, canon.get(), threads);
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
    positions.push_back(position_of(key_of(g)));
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

template class ExactWelder<FloatBits>;
template class ExactWelder<DoubleBits>;

VertexWeld weld_exact_positions(const std::vector<glm::dvec3>& positions) {
  if (positions.size() >= kRepeat) throw std::length_error("too many positions to weld");
  const auto n = static_cast<std::uint32_t>(positions.size());
  VertexWeld w;
  w.canon.resize(n);
  const std::size_t repeats = mark_repeats(
      n, [&](std::uint32_t g) { return bits_of(positions[g]); }, w.canon.data(), true);
  if (repeats == 0) {
    std::vector<std::uint32_t>().swap(w.canon);
    return w;
  }
  for (std::uint32_t& c : w.canon) c &= ~kRepeat;  // the first of a pattern is its own canon
  return w;
}

}  // namespace pv
