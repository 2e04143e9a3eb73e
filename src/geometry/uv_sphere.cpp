#include "geometry/uv_sphere.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace pv {

PolygonMesh uv_sphere(std::size_t rings, std::size_t slices) {
  rings = std::max<std::size_t>(1, rings);
  slices = std::max<std::size_t>(3, slices);
  PolygonMesh m;
  m.positions.push_back({0, 1, 0});
  for (std::size_t i = 1; i <= rings; ++i) {
    const double th = std::numbers::pi * double(i) / double(rings + 1);
    for (std::size_t j = 0; j < slices; ++j) {
      const double ph = 2 * std::numbers::pi * double(j) / double(slices);
      m.positions.push_back({std::sin(th) * std::cos(ph), std::cos(th), -std::sin(th) * std::sin(ph)});
    }
  }
  m.positions.push_back({0, -1, 0});
  const auto south = std::uint32_t(m.positions.size() - 1);
  auto v = [&](std::size_t i, std::size_t j) { return std::uint32_t(1 + (i - 1) * slices + j % slices); };
  auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const std::uint32_t f[3] = {a, b, c};
    m.add_face(f);
  };
  for (std::size_t j = 0; j < slices; ++j) tri(0, v(1, j), v(1, j + 1));
  for (std::size_t i = 1; i < rings; ++i)
    for (std::size_t j = 0; j < slices; ++j) {
      tri(v(i, j), v(i + 1, j), v(i + 1, j + 1));
      tri(v(i, j), v(i + 1, j + 1), v(i, j + 1));
    }
  for (std::size_t j = 0; j < slices; ++j) tri(v(rings, j), south, v(rings, j + 1));
  return m;
}

PolygonMesh uv_sphere_of_about(std::size_t triangles) {
  const auto rings = std::max<std::size_t>(2, std::size_t(std::lround(std::sqrt(double(triangles) / 4))));
  return uv_sphere(rings, std::max<std::size_t>(3, triangles / (2 * rings)));
}

}  // namespace pv
