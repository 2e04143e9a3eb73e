// The exact weld (geometry/exact_weld.hpp): for any stream of float or
// double corners, fed in one part or two, every corner's index and the
// positions must be those of a serial weld computed here independently (a
// std::map from bit patterns, numbered at first appearance), with -0 and +0
// one position and every other bit pattern, NaNs included, its own; a mesh's
// positions weld to the lowest index of their pattern.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <span>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "base/parallel.hpp"
#include "geometry/exact_weld.hpp"
#include "geometry/radix_sort.hpp"

namespace pv {
namespace geometry_exact_weld_test {
namespace {

using Bits = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>;

std::uint32_t float_bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

float from_bits(std::uint32_t b) {
  float f;
  std::memcpy(&f, &b, 4);
  return f;
}

struct Corners {
  std::vector<std::uint32_t> bits;  // 3 per corner, 9 per triangle
  std::size_t triangles() const { return bits.size() / 9; }
};

struct Welded {
  std::vector<glm::dvec3> positions;
  std::vector<std::uint32_t> ids;
};

// The independent serial weld: first appearance numbers a pattern (-0 read as +0).
Welded serial_weld(const Corners& c) {
  Welded w;
  std::map<Bits, std::uint32_t> seen;
  auto canon = [](std::uint32_t b) { return b == 0x80000000u ? 0u : b; };
  for (std::size_t i = 0; i < c.bits.size(); i += 3) {
    const Bits key{canon(c.bits[i]), canon(c.bits[i + 1]), canon(c.bits[i + 2])};
    auto [it, fresh] = seen.try_emplace(key, static_cast<std::uint32_t>(w.positions.size()));
    if (fresh)
      w.positions.emplace_back(from_bits(std::get<0>(key)), from_bits(std::get<1>(key)),
                               from_bits(std::get<2>(key)));
    w.ids.push_back(it->second);
  }
  return w;
}

FloatBits key_at(const Corners& c, std::size_t corner) {
  const auto plus0 = [](std::uint32_t b) { return b == 0x80000000u ? 0u : b; };
  return {plus0(c.bits[3 * corner]), plus0(c.bits[3 * corner + 1]), plus0(c.bits[3 * corner + 2])};
}

// Feeds corners [c0, c1) to part p of the welder, writing their ids.
template <class Welder>
void feed(Welder& welder, int p, const Corners& c, std::size_t c0, std::size_t c1, std::uint32_t* ids) {
  for (std::size_t k = c0; k < c1; ++k) ids[k - c0] = welder.add(p, key_at(c, k));
}

// Welds with ExactWelder<FloatBits>: part 0 is triangles [0, split), part 1
// the rest, the two fed on two threads at once when threads; hint is the
// corners hint per part.
Welded corner_weld(const Corners& c, std::size_t split, std::size_t hint, bool threads) {
  const std::size_t n = c.triangles();
  Welded w;
  w.ids.assign(3 * n, 0);
  ExactWelder<FloatBits> welder(hint, hint);
  run_two_parts(
      [&](int part) {
        const std::size_t t0 = part == 0 ? 0 : split, t1 = part == 0 ? split : n;
        feed(welder, part, c, 3 * t0, 3 * t1, &w.ids[3 * t0]);
      },
      threads);
  const std::span<std::uint32_t> ids(w.ids);
  EXPECT_TRUE(welder.finish(w.positions, ids.first(3 * split), ids.subspan(3 * split), threads));
  return w;
}

void expect_same(const Welded& got, const Welded& want, const char* what) {
  ASSERT_EQ(got.ids.size(), want.ids.size()) << what;
  for (std::size_t i = 0; i < want.ids.size(); ++i)
    ASSERT_EQ(got.ids[i], want.ids[i]) << what << ", corner " << i;
  ASSERT_EQ(got.positions.size(), want.positions.size()) << what;
  for (std::size_t i = 0; i < want.positions.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const double a = got.positions[i][k], b = want.positions[i][k];
      ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << what << ", position " << i;
    }
}

// Corners drawn from a pool of `pool` patterns, a fraction of them fresh draws
// from a far wider range (so repeats come both soon and long after).
Corners random_corners(std::mt19937& rng, std::size_t triangles, std::size_t pool) {
  std::vector<std::uint32_t> patterns;
  std::uniform_int_distribution<std::uint32_t> any;
  for (std::size_t i = 0; i < 3 * pool; ++i) patterns.push_back(any(rng));
  // The awkward patterns: +0, -0, a quiet and a signalling NaN, infinities.
  const std::uint32_t special[] = {0u, 0x80000000u, 0x7fc00000u, 0x7fa00000u, 0x7f800000u, 0xff800000u};
  for (std::size_t i = 0; i < patterns.size(); i += 7) patterns[i] = special[(i / 7) % 6];
  Corners c;
  std::uniform_int_distribution<std::size_t> pick(0, pool - 1);
  for (std::size_t i = 0; i < 3 * triangles; ++i) {
    const std::size_t p = pick(rng);
    for (int k = 0; k < 3; ++k) c.bits.push_back(patterns[3 * p + std::size_t(k)]);
  }
  return c;
}

TEST(ExactWeld, MatchesTheSerialWeldInOnePartAndTwo) {
  std::mt19937 rng(7);
  for (int round = 0; round < 40; ++round) {
    const std::size_t triangles = 1 + rng() % 3000, pool = 1 + rng() % 2000;
    const Corners c = random_corners(rng, triangles, pool);
    const Welded want = serial_weld(c);
    const std::size_t split = rng() % (triangles + 1);
    // A small hint gives a small cache: corners fall out of it and are kept again.
    const std::size_t hint = rng() % 2 ? 64 : 1u << 20;
    expect_same(corner_weld(c, triangles, hint, false), want, "one part");
    expect_same(corner_weld(c, split, hint, round % 2 == 0), want, "two parts");
  }
}

TEST(ExactWeld, TwoLargePartsWeldSideBySide) {
  // Large enough that the kept corners are bucketed and the buckets sorted
  // on two threads (about 400k kept corners, a small cache keeping nearly
  // every one, so that buckets pass the comparison sort's size).
  std::mt19937 rng(23);
  const Corners c = random_corners(rng, 140000, 60000);
  expect_same(corner_weld(c, c.triangles() / 2, 64, true), serial_weld(c), "two large parts");
}

TEST(ExactWeld, MinusZeroIsPlusZeroAndNaNsKeepTheirBits) {
  Corners c;
  const std::uint32_t neg0 = 0x80000000u, qnan = 0x7fc00000u, snan = 0x7fa00000u, one = float_bits(1.0f);
  c.bits = {0,    0,   0,   neg0, neg0, neg0, 0,    neg0, one,    // (+0,+0,+0) twice, then (0,0,1)
            qnan, 0,   0,   snan, 0,    0,    qnan, neg0, 0,      // two NaN patterns: two positions
            one,  one, one, one,  one,  one,  0,    0,    neg0};  // (1,1,1) twice, (+0,+0,+0) again
  const Welded w = corner_weld(c, 1, 64, false);
  const std::vector<std::uint32_t> want_ids = {0, 0, 1, 2, 3, 2, 4, 4, 0};
  EXPECT_EQ(w.ids, want_ids);
  ASSERT_EQ(w.positions.size(), 5u);
  EXPECT_FALSE(std::signbit(w.positions[0].x));
  expect_same(w, serial_weld(c), "specials");
}

TEST(ExactWeld, PatternsKeptManyTimesAreOnePosition) {
  // A one-pattern-per-slot cache of 64 entries and 40 patterns that keep
  // evicting each other: each is kept many times, so one hash has long runs
  // as well as short ones.
  std::mt19937 rng(11);
  Corners c = random_corners(rng, 20000, 40);
  ExactWelder<FloatBits> probe(64, 64);
  std::vector<std::uint32_t> ids(3 * c.triangles());
  feed(probe, 0, c, 0, ids.size(), ids.data());
  EXPECT_GT(probe.kept(), 40u * 9);  // some pattern was kept more than 8 times
  expect_same(corner_weld(c, c.triangles() / 3, 64, true), serial_weld(c), "long runs");
}

TEST(ExactWeld, TwoPatternsOfOneSortKeyStayApartAndEachWelds) {
  // Two patterns whose hashes share the low 32 bits (the sort key), found by
  // a birthday search, each kept many times through a small cache: their run
  // of one key interleaves them, and each must still weld to its own position.
  std::mt19937 rng(5);
  std::map<std::uint32_t, Bits> by_key;
  Bits a{}, b{};
  for (;;) {
    const Bits p{rng(), rng(), rng()};
    const auto h =
        static_cast<std::uint32_t>(weld_hash(FloatBits{std::get<0>(p), std::get<1>(p), std::get<2>(p)}));
    auto [it, fresh] = by_key.try_emplace(h, p);
    if (!fresh && it->second != p) {
      a = it->second, b = p;
      break;
    }
  }
  Corners c;
  std::vector<Bits> fillers;
  for (int i = 0; i < 200; ++i) fillers.push_back({rng(), rng(), rng()});
  for (int i = 0; i < 3000; ++i) {
    const Bits& p = i % 3 == 0 ? (i % 2 ? a : b) : fillers[rng() % fillers.size()];
    c.bits.insert(c.bits.end(), {std::get<0>(p), std::get<1>(p), std::get<2>(p)});
  }
  expect_same(corner_weld(c, 0, 64, false), serial_weld(c), "one sort key, two patterns");
}

TEST(ExactWeld, PatternsCrowdingOneBucketWeldThroughItsSort) {
  // 300 patterns whose hashes share the top 10 bits (one bucket of the
  // 1024), found by search, fed through a 64-entry cache so that each is
  // kept many times: the one bucket holds every kept corner, more than a
  // comparison sort is used for, and each pattern must still weld to one
  // position.
  std::mt19937 rng(13);
  const auto hash32 = [](const Bits& p) {
    return static_cast<std::uint32_t>(weld_hash(FloatBits{std::get<0>(p), std::get<1>(p), std::get<2>(p)}));
  };
  std::vector<Bits> crowd;
  std::uint32_t want = 0;
  while (crowd.size() < 300) {
    const Bits p{rng(), rng(), rng()};
    const std::uint32_t h = hash32(p);
    if (crowd.empty()) want = h;
    if ((h >> 22) == (want >> 22) && std::find(crowd.begin(), crowd.end(), p) == crowd.end())
      crowd.push_back(p);
  }
  Corners c;
  std::uniform_int_distribution<std::size_t> pick(0, crowd.size() - 1);
  for (int i = 0; i < 3 * 1000; ++i) {
    const Bits& p = crowd[pick(rng)];
    c.bits.insert(c.bits.end(), {std::get<0>(p), std::get<1>(p), std::get<2>(p)});
  }
  const Welded want_weld = serial_weld(c);
  ExactWelder<FloatBits> probe(64, 0);
  std::vector<std::uint32_t> ids(3 * c.triangles());
  feed(probe, 0, c, 0, ids.size(), ids.data());
  EXPECT_GT(probe.kept(), 2 * want_weld.positions.size());  // patterns kept again and again
  expect_same(corner_weld(c, c.triangles(), 64, false), want_weld, "one crowded bucket");
}

TEST(ExactWeld, RefusesMorePositionsThanTheLimitBeforeWritingAny) {
  std::mt19937 rng(9);
  const Corners c = random_corners(rng, 50, 1000);
  const std::size_t distinct = serial_weld(c).positions.size();
  for (const std::size_t limit : {distinct - 1, distinct}) {
    std::vector<std::uint32_t> ids(3 * c.triangles()), before;
    ExactWelder<FloatBits> welder(150, 0);
    feed(welder, 0, c, 0, ids.size(), ids.data());
    before = ids;
    std::vector<glm::dvec3> positions;
    const bool ok = welder.finish(positions, ids, {}, false, limit);
    EXPECT_EQ(ok, limit == distinct);
    EXPECT_EQ(positions.size(), ok ? distinct : 0u);
    if (!ok) {
      EXPECT_EQ(ids, before);
    }
  }
}

TEST(ExactWeld, AppendsAfterPositionsAlreadyThere) {
  std::mt19937 rng(3);
  const Corners c = random_corners(rng, 100, 30);
  std::vector<std::uint32_t> ids(3 * c.triangles());
  ExactWelder<FloatBits> welder(300, 0);
  feed(welder, 0, c, 0, ids.size(), ids.data());
  std::vector<glm::dvec3> positions(5, glm::dvec3(9.0));
  welder.finish(positions, ids, {}, false);
  const Welded want = serial_weld(c);
  ASSERT_EQ(positions.size(), 5 + want.positions.size());
  for (std::size_t i = 0; i < ids.size(); ++i) EXPECT_EQ(ids[i], 5 + want.ids[i]);
}

// The independent weld of positions: canon[v] the lowest index of v's
// pattern, through a std::map of bit patterns (-0 read as +0).
std::vector<std::uint32_t> lowest_index_of_each(const std::vector<glm::dvec3>& p) {
  std::map<std::tuple<std::uint64_t, std::uint64_t, std::uint64_t>, std::uint32_t> first;
  std::vector<std::uint32_t> canon;
  for (std::uint32_t v = 0; v < p.size(); ++v) {
    std::uint64_t b[3];
    for (int k = 0; k < 3; ++k) {
      const double d = p[v][k] == 0.0 ? 0.0 : p[v][k];  // NaN != 0: its bits stay
      std::memcpy(&b[k], &d, 8);
    }
    canon.push_back(first.try_emplace({b[0], b[1], b[2]}, v).first->second);
  }
  return canon;
}

TEST(ExactWeld, DoubleCornersWeldAsTheSerialWeld) {
  // The ASCII STL reader's welder: double corners, one part; few coordinate
  // values (many repeats, zeros of both signs, a NaN) and ones no float holds.
  std::mt19937 rng(17);
  const double values[] = {-0.0, 0.0, 0.1, 1.0 / 3.0, -2.5, std::nan("")};
  for (const std::size_t corners : {std::size_t(1), std::size_t(5000), std::size_t(300000)}) {
    std::vector<glm::dvec3> p(corners);
    for (auto& q : p) q = {values[rng() % 6], values[rng() % 6], double(rng() % 50)};
    const std::vector<std::uint32_t> canon = lowest_index_of_each(p);
    ExactWelder<DoubleBits> welder(64, 0);
    std::vector<std::uint32_t> ids;
    for (const auto& q : p) ids.push_back(welder.add(0, bits_of(q)));
    std::vector<glm::dvec3> positions;
    ASSERT_TRUE(welder.finish(positions, ids, {}, true));
    // Numbered at first appearance: the first corners of each pattern, in order.
    std::vector<std::uint32_t> number(corners);
    std::uint32_t next = 0;
    for (std::size_t v = 0; v < corners; ++v) number[v] = canon[v] == v ? next++ : number[canon[v]];
    ASSERT_EQ(positions.size(), next);
    for (std::size_t v = 0; v < corners; ++v) {
      ASSERT_EQ(ids[v], number[v]) << v;
      const DoubleBits want = bits_of(p[v]), got = bits_of(positions[ids[v]]);
      ASSERT_TRUE(want == got) << v;
    }
  }
}

TEST(ExactWeld, DistinctPositionsAreTheIdentity) {
  // Differ in one coordinate each, including by one ulp and by sign.
  const std::vector<glm::dvec3> p{{0, 0, 0}, {1, 0, 0},  {0, 1, 0},
                                  {0, 0, 1}, {-1, 0, 0}, {std::nextafter(1.0, 2.0), 0, 0}};
  const VertexWeld w = weld_exact_positions(p);
  EXPECT_TRUE(w.identity());
  for (std::uint32_t v = 0; v < p.size(); ++v) EXPECT_EQ(w[v], v);
}

TEST(ExactWeld, DuplicatePositionsTakeTheLowestIndex) {
  // 2 repeats 0, 3 is 0 with a negative zero, 5 repeats 1; 4 is new.
  const std::vector<glm::dvec3> p{{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {-0.0, 0, -0.0}, {0, 1, 0}, {1, 0, 0}};
  const VertexWeld w = weld_exact_positions(p);
  ASSERT_FALSE(w.identity());
  EXPECT_EQ(w.canon, (std::vector<std::uint32_t>{0, 1, 0, 0, 4, 1}));
}

TEST(ExactWeld, ManyCopiesOfOnePosition) {
  std::vector<glm::dvec3> p(10000, glm::dvec3(0.5, -2, 3));
  p.push_back({0.5, -2, 4});
  const VertexWeld w = weld_exact_positions(p);
  ASSERT_FALSE(w.identity());
  for (std::uint32_t v = 0; v + 1 < p.size(); ++v) ASSERT_EQ(w[v], 0u) << v;
  EXPECT_EQ(w[10000], 10000u);
}

TEST(ExactWeld, PositionsMatchTheMapWeldInAnyOrder) {
  // The same positions in file order and shuffled: each weld is the map's.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-3, 3);  // few values: many repeats
  const double y[] = {-0.0, 0.0, 1.0};              // zeros of both signs
  for (const std::size_t n : {std::size_t(50), std::size_t(5000), std::size_t(450000)}) {
    std::vector<glm::dvec3> p(n);
    for (auto& q : p) q = {coord(rng) * 0.25, y[rng() % 3], coord(rng) * 0.5 + double(rng() % 64)};
    for (int order = 0; order < 2; ++order) {
      if (order == 1) std::shuffle(p.begin(), p.end(), rng);
      const VertexWeld w = weld_exact_positions(p);
      const std::vector<std::uint32_t> expected = lowest_index_of_each(p);
      for (std::uint32_t v = 0; v < n; ++v) ASSERT_EQ(w[v], expected[v]) << v;
    }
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
}  // namespace geometry_exact_weld_test
}  // namespace pv
