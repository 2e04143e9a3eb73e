// Welding by exact bit pattern, phongview's one weld: the STL readers weld
// their corners with it while they read them (ExactWelder), the orientation
// and shadow analyses weld a mesh's positions (weld_exact_positions). Two
// patterns are one position when their bits agree, -0 read as +0 (NaNs
// compare bitwise, so two NaNs are one only with the same bits).
//
// The weld proper costs the same whatever the order of what it welds: each
// pattern's 32-bit hash, with its index, is bucketed by the hash's top bits,
// each bucket sorted by hash in the core's cache (a counting pass over its
// bins, then small sorts), and only patterns of one hash are compared, by
// their bits. Memory: 12 bytes an item beside the patterns, never a table's
// worst case. A welder feeds it only the corners its small cache of recent
// ones misses: a file in any spatially coherent order repeats most corners
// within a few thousand triangles, and those are never kept; a file in
// random order keeps nearly every corner and costs the sort of all of them.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace pv {

// A float corner's bits (the binary STL's), -0 made +0.
struct FloatBits {
  std::uint32_t x, y, z;
  bool operator==(const FloatBits&) const = default;
  auto operator<=>(const FloatBits&) const = default;
};

// A double position's bits (the ASCII STL's corners, a mesh's positions), -0 made +0.
struct DoubleBits {
  std::uint64_t x, y, z;
  bool operator==(const DoubleBits&) const = default;
  auto operator<=>(const DoubleBits&) const = default;
};

// -0 (the sign bit alone) is +0; every other pattern is itself.
inline std::uint32_t plus_zero_bits(std::uint32_t b) { return b == 0x80000000u ? 0u : b; }

inline DoubleBits bits_of(const glm::dvec3& p) {
  const glm::dvec3 q = p + glm::dvec3(0.0);  // -0 + 0 = +0
  DoubleBits b;
  static_assert(sizeof b == sizeof q);
  std::memcpy(&b, &q, sizeof b);
  return b;
}

glm::dvec3 position_of(const FloatBits& b);
glm::dvec3 position_of(const DoubleBits& b);

// A multiply-xorshift mix of every bit of the pattern: its low 32 bits are
// the weld's hash (the top 10 of those its bucket), its top bits pick a
// welder's cache entry. Public for the tests that need patterns of one hash.
inline std::uint64_t weld_hash(const FloatBits& k) {
  std::uint64_t h = (std::uint64_t(k.y) << 32 | k.x) * 0x9e3779b97f4a7c15ull;
  h = ((h ^ (h >> 32)) ^ k.z) * 0xbf58476d1ce4e5b9ull;
  h = (h ^ (h >> 29)) * 0x94d049bb133111ebull;
  return h ^ (h >> 32);
}
inline std::uint64_t weld_hash(const DoubleBits& k) {
  std::uint64_t h = k.x * 0x9e3779b97f4a7c15ull;
  h = (h ^ (h >> 29) ^ k.y) * 0xbf58476d1ce4e5b9ull;
  h = (h ^ (h >> 31) ^ k.z) * 0x94d049bb133111ebull;
  // A double read from a float has 29 zero low bits: one more round spreads them.
  h = (h ^ (h >> 33)) * 0xff51afd7ed558ccdull;
  return h ^ (h >> 33);
}

// Corners come in one or two parts (file order: part 0 before part 1), each
// fed in file order by add(), part p from at most one thread at a time (the
// two parts may be fed on two threads at once). finish() then gives every
// corner the index of its position among the distinct positions numbered in
// order of first appearance, exactly as welding one corner after the other
// with a table would.
template <class Key>
class ExactWelder {
 public:
  // corners_hint[p]: about how many corners part p will bring (for reserving
  // and for the cache's size).
  ExactWelder(std::size_t corners_hint0, std::size_t corners_hint1);

  // Part p's next `count` corners, each next() call the next one's key:
  // writes each one's provisional id to ids[i], which finish() turns into
  // its final index.
  template <class Next>
  void add(int p, std::size_t count, Next&& next, std::uint32_t* ids) {
    Part& part = parts_[p];
    Recent* const recent = part.recent.data();
    const int shift = part.recent_shift;
    std::vector<Key>& keys = part.keys;
    for (std::size_t i = 0; i < count; ++i) {
      const Key key = next();
      Recent& r = recent[weld_hash(key) >> shift];
      if (r.id == kNone || !(r.key == key)) {
        r = {key, static_cast<std::uint32_t>(keys.size())};
        keys.push_back(key);
      }
      ids[i] = r.id;
    }
  }
  // One corner: its provisional id.
  std::uint32_t add(int p, const Key& key) {
    std::uint32_t id;
    add(
        p, 1, [&] { return key; }, &id);
    return id;
  }

  // Distinct corners kept so far, an upper bound of the distinct positions:
  // every position is kept where it first appears, and again only where the
  // cache had lost it.
  std::size_t kept() const { return parts_[0].keys.size() + parts_[1].keys.size(); }

  // Appends the distinct positions, in order of first appearance, to
  // positions and rewrites each part's ids (the ids add returned, in order)
  // into indices of positions; on two threads when `threads` and the work is
  // large. More than max_positions distinct positions: returns false before
  // either is touched.
  bool finish(std::vector<glm::dvec3>& positions, std::span<std::uint32_t> ids0,
              std::span<std::uint32_t> ids1, bool threads, std::size_t max_positions = SIZE_MAX);

 private:
  static constexpr std::uint32_t kNone = ~0u;
  struct Recent {
    Key key{};
    std::uint32_t id = kNone;
  };
  struct Part {
    std::vector<Key> keys;       // kept corners, in file order
    std::vector<Recent> recent;  // direct-mapped, indexed by the hash's top bits
    int recent_shift = 64;
  };
  Part parts_[2];
};

extern template class ExactWelder<FloatBits>;
extern template class ExactWelder<DoubleBits>;

struct VertexWeld {
  // canon[v]: the lowest index whose position has v's bit pattern; empty when
  // every position is distinct, where canon[v] would be v for every v.
  std::vector<std::uint32_t> canon;
  bool identity() const { return canon.empty(); }
  std::uint32_t operator[](std::uint32_t v) const { return canon.empty() ? v : canon[v]; }
};

// The weld of a mesh's positions (bits_of each), on two threads when there are many.
VertexWeld weld_exact_positions(const std::vector<glm::dvec3>& positions);

}  // namespace pv
