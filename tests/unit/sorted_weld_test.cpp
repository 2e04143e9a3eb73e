// The exact-position weld by sorting (geometry/sorted_weld.hpp): the distinct
// case reported as the identity, duplicates mapped to their lowest index, and
// the same map as the weld's definition (tests/support/canonical_weld.hpp) on
// random positions; the radix sort it uses against std::stable_sort.
#include <algorithm>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "../support/canonical_weld.hpp"
#include "geometry/radix_sort.hpp"
#include "geometry/sorted_weld.hpp"

namespace pv {
namespace sorted_weld_test {
namespace {

TEST(SortedWeld, DistinctPositionsAreTheIdentity) {
  // Differ in one coordinate each, including by one ulp and by sign.
  const std::vector<glm::dvec3> p{{0, 0, 0}, {1, 0, 0},  {0, 1, 0},
                                  {0, 0, 1}, {-1, 0, 0}, {std::nextafter(1.0, 2.0), 0, 0}};
  const VertexWeld w = weld_exact_positions(p);
  EXPECT_TRUE(w.identity());
  for (std::uint32_t v = 0; v < p.size(); ++v) EXPECT_EQ(w[v], v);
}

TEST(SortedWeld, DuplicatesTakeTheLowestIndex) {
  // 2 repeats 0, 3 is 0 with a negative zero, 5 repeats 1; 4 is new.
  const std::vector<glm::dvec3> p{{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {-0.0, 0, -0.0}, {0, 1, 0}, {1, 0, 0}};
  const VertexWeld w = weld_exact_positions(p);
  ASSERT_FALSE(w.identity());
  EXPECT_EQ(w.canon, (std::vector<std::uint32_t>{0, 1, 0, 0, 4, 1}));
}

TEST(SortedWeld, ManyCopiesOfOnePosition) {
  std::vector<glm::dvec3> p(10000, glm::dvec3(0.5, -2, 3));
  p.push_back({0.5, -2, 4});
  const VertexWeld w = weld_exact_positions(p);
  ASSERT_FALSE(w.identity());
  for (std::uint32_t v = 0; v + 1 < p.size(); ++v) ASSERT_EQ(w[v], 0u) << v;
  EXPECT_EQ(w[10000], 10000u);
}

TEST(SortedWeld, MatchesTheDefinitionOnRandomPositions) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-3, 3);  // few values: many repeats
  const double y[] = {-0.0, 0.0, 1.0};              // zeros of both signs
  for (const std::size_t n : {std::size_t(50), std::size_t(5000)}) {
    std::vector<glm::dvec3> p(n);
    for (auto& q : p) q = {coord(rng) * 0.25, y[rng() % 3], coord(rng) * 0.5};
    const VertexWeld w = weld_exact_positions(p);
    const std::vector<std::uint32_t> expected = test::canonical_vertices(p);
    for (std::uint32_t v = 0; v < n; ++v) ASSERT_EQ(w[v], expected[v]) << v;
  }
}

TEST(RadixSort, SortsByKeyStablyLikeStdStableSort) {
  std::mt19937 rng(3);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> v(20000);
  for (std::uint32_t i = 0; i < v.size(); ++i) v[i] = {static_cast<std::uint32_t>(rng()) % 500 * 8654321u, i};
  auto expected = v;
  std::stable_sort(expected.begin(), expected.end(),
                   [](const auto& l, const auto& r) { return l.first < r.first; });
  radix_sort_by_key(v, [](const auto& x) { return x.first; });
  EXPECT_EQ(v, expected);
}

}  // namespace
}  // namespace sorted_weld_test
}  // namespace pv
