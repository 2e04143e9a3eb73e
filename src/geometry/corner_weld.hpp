// Welding float corners by exact bit pattern with mostly sequential memory
// traffic (the binary STL reader's): a small cache of recent corners catches
// the repeats a mesh file makes within a few thousand triangles; only the
// corners it misses are kept, and those are welded in buckets by hash.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace pv {

// Corners come in one or two parts (file order: part 0 before part 1), each
// fed in file order from its own thread by add_triangles. finish() then gives
// every corner the index of its position among the distinct positions
// numbered in order of first appearance, exactly as welding one corner after
// the other with a table would: -0 and +0 are one position, any other two
// positions are one only with the same bits.
class CornerWelder {
 public:
  // corners_hint[p]: about how many corners part p will bring (for reserving).
  CornerWelder(std::size_t corners_hint0, std::size_t corners_hint1);

  // Part p's next triangles: `count` records `stride` bytes apart, each
  // starting with three corners of three little-endian IEEE floats. Writes one
  // provisional id per corner to ids (3 * count of them), which finish() turns
  // into the corner's final index.
  void add_triangles(int part, const unsigned char* records, std::size_t count, std::size_t stride,
                     std::uint32_t* ids);

  // Distinct corners kept so far, an upper bound of the distinct positions:
  // every position is kept where it first appears, and again only where the
  // cache had lost it.
  std::size_t kept() const { return parts_[0].keys.size() + parts_[1].keys.size(); }

  // Buckets the last finish() welded by sorting their bits, not through their
  // table: only where patterns crowd one stretch of it (a crafted file).
  std::size_t sorted_buckets() const { return sorted_buckets_; }

  // Appends the distinct positions, in order of first appearance, to
  // positions and rewrites each part's ids (the spans add_triangles wrote, in
  // order) into indices of positions; rewrites on two threads when `threads`.
  // More than max_positions distinct positions: returns false before either
  // is touched.
  bool finish(std::vector<glm::dvec3>& positions, std::span<std::uint32_t> ids0,
              std::span<std::uint32_t> ids1, bool threads, std::size_t max_positions = SIZE_MAX);

  // The hash of a pattern (bits with -0 made +0): its top bits pick the cache
  // entry, its low 32 bits are the weld's key (finish: their top 10 bits the
  // bucket, their low bits the place in the bucket's table). Public for the
  // tests that need two patterns of one key.
  static std::uint64_t hash_bits(std::uint32_t x, std::uint32_t y, std::uint32_t z);

 private:
  struct Key {
    std::uint32_t x, y, z;  // float bits, -0 made +0
  };
  struct Entry {
    std::uint32_t hash, id;  // id: the kept corner's place in its part (in finish, among all)
  };
  struct Recent {
    Key key{0, 0, 0};
    std::uint32_t id = ~0u;
  };
  struct Part {
    std::vector<Key> keys;       // kept corners, in file order
    std::vector<Entry> entries;  // their hashes, bucketed in finish
    std::vector<Recent> recent;  // direct-mapped, indexed by the hash's top bits
    int recent_shift = 64;
  };
  Part parts_[2];
  std::size_t sorted_buckets_ = 0;
};

}  // namespace pv
