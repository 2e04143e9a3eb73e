// Meshes the benchmarks share: a height-field grid of triangles or quads and
// a field of regular octagons.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>

#include "geometry/polygon_mesh.hpp"

namespace pv::bench {

// A height-field grid of (n+1)^2 vertices, 2 n^2 triangles (or n^2 quads).
// An n x n grid 0.001 apart. Twisted: random heights up to 10x the spacing,
// so many quads fold over seen along their normal (ear clipping drops a
// corner). Smooth: heights of a gentle wave, near-planar quads as a modeller
// writes them.
inline PolygonMesh grid(int n, bool quads, bool twisted = true) {
  PolygonMesh m;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> h(0.0, 0.01);
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x)
      m.positions.push_back(
          {x * 0.001 + 100, y * 0.001, twisted ? h(rng) : 0.01 * std::sin(x * 0.02) * std::cos(y * 0.03)});
  auto id = [&](int x, int y) { return static_cast<std::uint32_t>(y * (n + 1) + x); };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const std::uint32_t a = id(x, y), b = id(x + 1, y), c = id(x + 1, y + 1), d = id(x, y + 1);
      if (quads) {
        const std::uint32_t q[4] = {a, b, c, d};
        m.add_face(q);
      } else {
        const std::uint32_t t1[3] = {a, b, c}, t2[3] = {a, c, d};
        m.add_face(t1);
        m.add_face(t2);
      }
    }
  return m;
}

// Regular n-gons (8 sides) on a grid: polygons with more than four corners.
inline PolygonMesh octagons(int count) {
  PolygonMesh m;
  for (int i = 0; i < count; ++i) {
    glm::dvec3 p[8];
    for (int k = 0; k < 8; ++k) {
      const double a = 2 * M_PI * k / 8;
      p[k] = {i % 1000 + std::cos(a) * 0.4, i / 1000 + std::sin(a) * 0.4, 0.0};
    }
    m.add_polygon(p);
  }
  return m;
}

}  // namespace pv::bench
