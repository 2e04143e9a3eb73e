// The exact weld by its definition, for the tests of the product's welds:
// an ordered map from bit patterns to the first index, no hashing, no sorting.
#pragma once
#include <array>
#include <cstdint>
#include <cstring>
#include <map>
#include <vector>

#include <glm/vec3.hpp>

namespace pv::test {

// canon[v]: the lowest index whose position has v's bit pattern; -0 and +0 are
// one position, NaNs compare bitwise.
inline std::vector<std::uint32_t> canonical_vertices(const std::vector<glm::dvec3>& positions) {
  std::map<std::array<std::uint64_t, 3>, std::uint32_t> first;
  std::vector<std::uint32_t> canon(positions.size());
  for (std::uint32_t v = 0; v < positions.size(); ++v) {
    const glm::dvec3 p = positions[v] + glm::dvec3(0.0);  // -0 + 0 = +0
    std::array<std::uint64_t, 3> bits;
    std::memcpy(bits.data(), &p, sizeof bits);
    canon[v] = first.emplace(bits, v).first->second;
  }
  return canon;
}

}  // namespace pv::test
