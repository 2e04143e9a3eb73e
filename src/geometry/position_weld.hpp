// Welding positions by exact bit pattern in linear time: a flat open-addressing
// table of indices (no node per position), used by the ASCII STL reader (the
// binary one welds its float corners with geometry/corner_weld.hpp).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace pv {

// add(p) returns the index of p's bit pattern in positions, appending p the
// first time it is seen; -0 and +0 are one position, NaNs compare bitwise.
// The table holds 4 bytes per slot, 25 bits of index and 7 of the hash (so a
// probe reads a position only when the hashes agree), and stays at most half
// full. In front of it sits a direct-mapped cache of recently added positions
// (8192 entries, 256 KiB): a mesh written in any spatial order reuses most
// corners within a few thousand triangles, and a corner found there costs no
// miss in the table or in positions. The cache holds only pairs the table
// holds, so both give the same answer.
class PositionWelder {
 public:
  // expected: about how many distinct positions will come (the table grows past it).
  PositionWelder(std::vector<glm::dvec3>& positions, std::size_t expected);
  std::uint32_t add(glm::dvec3 p);

 private:
  static constexpr std::uint32_t kEmpty = ~0u;
  static constexpr int kIndexBits = 25;  // up to 33,554,431 positions: above the scene's vertex limit
  static constexpr std::uint32_t kIndexMask = (1u << kIndexBits) - 1;
  static constexpr std::size_t kRecent = 8192;
  struct Recent {
    glm::dvec3 p{0.0};
    std::uint32_t index = kEmpty;
  };
  void grow();
  // The cache entry of a position with this hash (bits the table's slot does not start from).
  static std::size_t recent_slot(std::uint64_t hash) { return (hash >> 40) & (kRecent - 1); }
  std::uint32_t add_to_table(const glm::dvec3& p, std::uint64_t hash);
  std::vector<glm::dvec3>& positions_;
  std::vector<std::uint32_t> slots_;  // tag << kIndexBits | index, or kEmpty
  std::vector<Recent> recent_;
};

}  // namespace pv
