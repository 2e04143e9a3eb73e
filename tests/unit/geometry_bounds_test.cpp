// mesh_bounds on two threads (a large mesh) is the serial fold's box, bit for
// bit: the least and greatest finite coordinates, the first of equal values
// kept (-0 against +0), non-finite points left out.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "geometry/polygon_mesh.hpp"

namespace pv {
namespace geometry_bounds_test {
namespace {

// The box folded point by point, as the definition reads.
Bounds serial_bounds(const std::vector<glm::dvec3>& pts) {
  Bounds b;
  for (const glm::dvec3& p : pts) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    for (int k = 0; k < 3; ++k) {
      if (p[k] < b.lo[k]) b.lo[k] = p[k];
      if (b.hi[k] < p[k]) b.hi[k] = p[k];
    }
  }
  return b;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(MeshBounds, TwoHalvesGiveTheSerialBox) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  for (int layout = 0; layout < 4; ++layout) {
    PolygonMesh m;
    m.positions.resize(300'000);
    for (auto& p : m.positions) p = {u(rng), u(rng), u(rng)};
    for (std::size_t i = 0; i < m.positions.size(); i += 997) m.positions[i].y = i % 2 ? inf : nan;
    // An extreme met twice: in both halves, or twice in the second (layout 1).
    const std::size_t early = layout == 1 ? 200'000 : 10, late = layout == 1 ? 250'000 : 160'000;
    m.positions[early].x = -2.0, m.positions[late].x = -2.0;
    // z's least value a zero in each half: -0 then +0 (layout 2), +0 then -0 (layout 3).
    if (layout >= 2) {
      for (auto& p : m.positions) p.z = std::abs(p.z) + 1.0;
      m.positions[early].z = layout == 2 ? -0.0 : 0.0;
      m.positions[late].z = layout == 2 ? 0.0 : -0.0;
    }
    const Bounds got = mesh_bounds(m), want = serial_bounds(m.positions);
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(same_bits(got.lo[k], want.lo[k])) << "layout " << layout << " axis " << k;
      EXPECT_TRUE(same_bits(got.hi[k], want.hi[k])) << "layout " << layout << " axis " << k;
    }
    if (layout >= 2) {
      EXPECT_EQ(std::signbit(got.lo.z), layout == 2) << "the first zero is kept";
    }
  }
}

TEST(MeshBounds, AHalfWithNoFinitePointLeavesTheOther) {
  PolygonMesh m;
  m.positions.assign(400'000, glm::dvec3(std::nan("")));
  m.positions[300'000] = {1, 2, 3};
  const Bounds b = mesh_bounds(m);
  EXPECT_EQ(b.lo, glm::dvec3(1, 2, 3));
  EXPECT_EQ(b.hi, glm::dvec3(1, 2, 3));
  m.positions[300'000] = glm::dvec3(std::nan(""));
  EXPECT_TRUE(mesh_bounds(m).empty());
}

}  // namespace
}  // namespace geometry_bounds_test
}  // namespace pv
