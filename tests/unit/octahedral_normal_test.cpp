// The GPU's packed normals: hand-derived encodings, the round trip's angular
// error over the whole sphere, and the marker of the zero normal.
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "geometry/octahedral_normal.hpp"
#include "../support/angles.hpp"

namespace pv {
namespace octahedral_normal_test {
namespace {

using test::angle;

TEST(OctahedralNormal, HandDerivedPoints) {
  // (1, 2, 2) / 3: |n|_1 = 5/3, so (0.2, 0.4) on the upper half.
  const glm::vec2 up = encode_octahedral(glm::dvec3(1, 2, 2) / 3.0);
  EXPECT_FLOAT_EQ(up.x, 0.2f);
  EXPECT_FLOAT_EQ(up.y, 0.4f);
  // (1, 2, -2) / 3 folds to (1 - 0.4, 1 - 0.2) = (0.6, 0.8).
  const glm::vec2 down = encode_octahedral(glm::dvec3(1, 2, -2) / 3.0);
  EXPECT_FLOAT_EQ(down.x, 0.6f);
  EXPECT_FLOAT_EQ(down.y, 0.8f);
  // -z goes to a corner of the square (all four decode to it).
  const glm::vec2 mz = encode_octahedral({0, 0, -1});
  EXPECT_EQ(std::abs(mz.x), 1.0f);
  EXPECT_EQ(std::abs(mz.y), 1.0f);
  EXPECT_EQ(decode_octahedral(mz), glm::dvec3(0, 0, -1));
  EXPECT_EQ(decode_octahedral(encode_octahedral({0, 0, 1})), glm::dvec3(0, 0, 1));
}

TEST(OctahedralNormal, RoundTripWithinFloatPrecisionEverywhere) {
  // A Fibonacci sphere of directions plus the axes and the octants' diagonals,
  // where the fold's edges and corners are.
  double worst = 0.0;
  auto check = [&](const glm::dvec3& d) {
    const glm::dvec3 n = glm::normalize(d);
    const glm::vec2 e = encode_octahedral(n);
    ASSERT_LE(std::abs(e.x), 1.0f);
    ASSERT_LE(std::abs(e.y), 1.0f);
    worst = std::max(worst, angle(n, decode_octahedral(e)));
  };
  const int count = 200000;
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count, r = std::sqrt(1.0 - z * z), phi = 2.399963229728653 * i;
    check({r * std::cos(phi), r * std::sin(phi), z});
  }
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x || y || z) check({x, y, z});
  // Float coordinates in [-1, 1] are within 2^-25 of the exact point and the
  // map stretches that by at most a few times: the order of the error of the
  // three float coordinates it replaces, about 1e-7 rad.
  EXPECT_LT(worst, 3e-7);
}

TEST(OctahedralNormal, ZeroNormalHasItsOwnMarker) {
  const glm::vec2 e = encode_octahedral({0, 0, 0});
  EXPECT_EQ(e, glm::vec2(kOctahedralZero));
  EXPECT_EQ(decode_octahedral(e), glm::dvec3(0.0));
}

}  // namespace
}  // namespace octahedral_normal_test
}  // namespace pv
