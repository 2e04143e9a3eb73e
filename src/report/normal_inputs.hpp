// Generated polygons for the normals bench, one set per input class.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace pv {

struct FaceSet {
  std::string name;  // input class, e.g. "sliver-1e4"
  bool planar = true;
  std::vector<glm::dvec3> points;
  std::vector<std::uint32_t> offsets{0};  // face f is points[offsets[f] .. offsets[f+1])
  std::size_t size() const { return offsets.size() - 1; }
  std::span<const glm::dvec3> face(std::size_t f) const {
    return {points.data() + offsets[f], offsets[f + 1] - offsets[f]};
  }
};

// Every input class with faces_per_class faces each, from a fixed seed.
std::vector<FaceSet> normal_bench_inputs(int faces_per_class);

}  // namespace pv
