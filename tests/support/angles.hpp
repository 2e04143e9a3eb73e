// The angle between two directions, for the tests' error bounds.
#pragma once
#include <cmath>

#include <glm/geometric.hpp>

namespace pv::test {

// Angle between two unit vectors, accurate for small angles: atan2(|a x b|, a.b).
inline double angle(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

}  // namespace pv::test
