// Welding by exact position through a radix sort of the positions' hashes:
// the lowest index with each position's bit pattern, found
// with sequential memory traffic, and the common case of a mesh whose
// positions are all distinct reported as such, so that its own indices serve.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace pv {

struct VertexWeld {
  // canon[v]: the lowest index whose position has v's bit pattern (-0 == +0,
  // NaNs compare bitwise); empty when every position is distinct, where
  // canon[v] would be v for every v.
  std::vector<std::uint32_t> canon;
  bool identity() const { return canon.empty(); }
  std::uint32_t operator[](std::uint32_t v) const { return canon.empty() ? v : canon[v]; }
};

VertexWeld weld_exact_positions(const std::vector<glm::dvec3>& positions);

}  // namespace pv
