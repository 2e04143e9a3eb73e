// Meshes the render tests build from others.
#pragma once
#include <algorithm>
#include <cmath>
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

// The unit cube [0, 1]^3 of six quads, counter-clockwise seen from outside.
inline PolygonMesh unit_cube() {
  PolygonMesh m;
  for (int k = 0; k < 8; ++k) m.positions.push_back({double(k & 1), double((k >> 1) & 1), double(k >> 2)});
  const std::uint32_t f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                 {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : f) m.add_face(q);
  return m;
}

// Reverses face f's corners: its normal turns round.
inline void flip_face(PolygonMesh& m, std::size_t f) {
  std::reverse(m.face_indices.begin() + m.face_offsets[f], m.face_indices.begin() + m.face_offsets[f + 1]);
}

// Opens a closed triangle mesh by dropping its last triangle.
inline void drop_last_triangle(PolygonMesh& m) {
  m.face_indices.resize(m.face_indices.size() - 3);
  m.face_offsets.pop_back();
}

// A unit sphere of quads between its rings and triangles at its poles,
// counter-clockwise seen from outside; bumpy (radius 1 + bump sin 7 phi sin 5 theta)
// makes most quads not planar.
inline PolygonMesh quad_sphere(int rings, int slices, double bump = 0.0) {
  PolygonMesh m;
  auto at = [&](double theta, double phi) {
    const double r = 1.0 + bump * std::sin(7 * phi) * std::sin(5 * theta);
    return r * glm::dvec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  m.positions.push_back({0, 0, 1});  // north pole: 0
  for (int i = 1; i < rings; ++i)    // ring i, slice j: 1 + (i - 1) slices + j
    for (int j = 0; j < slices; ++j) m.positions.push_back(at(M_PI * i / rings, 2 * M_PI * j / slices));
  m.positions.push_back({0, 0, -1});  // south pole
  const auto south = static_cast<std::uint32_t>(m.positions.size() - 1);
  auto v = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * slices + (j % slices)); };
  for (int j = 0; j < slices; ++j) m.add_face(std::vector<std::uint32_t>{0, v(1, j), v(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < slices; ++j)
      m.add_face(std::vector<std::uint32_t>{v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)});
  for (int j = 0; j < slices; ++j)
    m.add_face(std::vector<std::uint32_t>{south, v(rings - 1, j + 1), v(rings - 1, j)});
  return m;
}

// A closed prism of height h over the L-shaped hexagon (0,0) (2,0) (2,1) (1,1)
// (1,2) (0,2): two concave hexagonal caps and six quad sides, outward.
inline PolygonMesh l_prism(double h) {
  PolygonMesh m;
  const double xy[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  for (double z : {0.0, h})
    for (const auto& p : xy) m.positions.push_back({p[0], p[1], z});
  m.add_face(std::vector<std::uint32_t>{6, 7, 8, 9, 10, 11});  // top, seen from +z counter-clockwise
  m.add_face(std::vector<std::uint32_t>{5, 4, 3, 2, 1, 0});    // bottom
  for (std::uint32_t k = 0; k < 6; ++k) {
    const std::uint32_t n = (k + 1) % 6;
    m.add_face(std::vector<std::uint32_t>{k, n, n + 6, k + 6});
  }
  return m;
}

}  // namespace pv::test
