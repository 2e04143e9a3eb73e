// Meshes the render tests build from others.
#pragma once
#include <cstdint>
#include <vector>

#include "geometry/polygon_mesh.hpp"

namespace pv::test {

// Appends b to m as one mesh, b's faces last, its positions scaled about the origin and then moved.
inline void append_scaled(PolygonMesh& m, const PolygonMesh& b, double scale, const glm::dvec3& offset) {
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (const glm::dvec3& p : b.positions) m.positions.push_back(p * scale + offset);
  for (std::size_t f = 0; f < b.face_count(); ++f) {
    std::vector<std::uint32_t> idx;
    for (const std::uint32_t i : b.face(f)) idx.push_back(base + i);
    m.add_face(idx);
  }
}

// Opens a closed triangle mesh by dropping its last triangle.
inline void drop_last_triangle(PolygonMesh& m) {
  m.face_indices.resize(m.face_indices.size() - 3);
  m.face_offsets.pop_back();
}

}  // namespace pv::test
