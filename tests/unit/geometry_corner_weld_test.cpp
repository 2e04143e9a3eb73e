// The corner weld (the binary STL reader's): for any stream of float corners,
// fed in one part or two and in chunks of any size, every corner's index and
// the positions must be those of a serial weld computed here independently
// (a std::map from bit patterns, numbered at first appearance), with -0 and
// +0 one position and every other bit pattern, NaNs included, its own.
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <span>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "geometry/corner_weld.hpp"

namespace pv {
namespace geometry_corner_weld_test {
namespace {

using Bits = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>;

std::uint32_t bits_of(float f) {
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

// Records of `stride` bytes, each three corners of three little-endian floats
// followed by filler that must not be read as a corner.
std::vector<unsigned char> records(const Corners& c, std::size_t stride) {
  std::vector<unsigned char> out(c.triangles() * stride, 0xab);
  for (std::size_t t = 0; t < c.triangles(); ++t)
    for (int k = 0; k < 9; ++k) {
      const std::uint32_t b = c.bits[9 * t + std::size_t(k)];
      for (int byte = 0; byte < 4; ++byte)
        out[t * stride + 4 * std::size_t(k) + std::size_t(byte)] = (b >> (8 * byte)) & 0xff;
    }
  return out;
}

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

// Welds with CornerWelder: part 0 is triangles [0, split), part 1 the rest,
// each fed in chunks of `chunk` triangles; hint is the corners hint per part.
Welded corner_weld(const Corners& c, std::size_t split, std::size_t chunk, std::size_t hint, bool threads,
                   std::size_t stride = 44) {
  const std::vector<unsigned char> bytes = records(c, stride);
  const std::size_t n = c.triangles();
  Welded w;
  w.ids.assign(3 * n, 0);
  CornerWelder welder(hint, hint);
  for (int part = 0; part < 2; ++part) {
    const std::size_t t0 = part == 0 ? 0 : split, t1 = part == 0 ? split : n;
    for (std::size_t t = t0; t < t1; t += chunk)
      welder.add_triangles(part, bytes.data() + t * stride, std::min(chunk, t1 - t), stride, &w.ids[3 * t]);
  }
  const std::span<std::uint32_t> ids(w.ids);
  welder.finish(w.positions, ids.first(3 * split), ids.subspan(3 * split), threads);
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

TEST(CornerWeld, MatchesTheSerialWeldInOnePartAndTwo) {
  std::mt19937 rng(7);
  for (int round = 0; round < 40; ++round) {
    const std::size_t triangles = 1 + rng() % 3000, pool = 1 + rng() % 2000;
    const Corners c = random_corners(rng, triangles, pool);
    const Welded want = serial_weld(c);
    const std::size_t split = rng() % (triangles + 1), chunk = 1 + rng() % 700;
    // A small hint gives a small cache: corners fall out of it and are kept again.
    const std::size_t hint = rng() % 2 ? 64 : 1u << 20;
    expect_same(corner_weld(c, triangles, chunk, hint, false), want, "one part");
    expect_same(corner_weld(c, split, chunk, hint, round % 2 == 0), want, "two parts");
  }
}

TEST(CornerWeld, TwoLargePartsWeldSideBySide) {
  // Large enough that the two parts are bucketed and the buckets welded on
  // two threads (about 200k kept corners a part, a small cache keeping nearly
  // every corner).
  std::mt19937 rng(23);
  const Corners c = random_corners(rng, 140000, 60000);
  expect_same(corner_weld(c, c.triangles() / 2, 4096, 64, true), serial_weld(c), "two large parts");
}

TEST(CornerWeld, MinusZeroIsPlusZeroAndNaNsKeepTheirBits) {
  Corners c;
  const std::uint32_t neg0 = 0x80000000u, qnan = 0x7fc00000u, snan = 0x7fa00000u, one = bits_of(1.0f);
  c.bits = {0,    0,   0,   neg0, neg0, neg0, 0,    neg0, one,    // (+0,+0,+0) twice, then (0,0,1)
            qnan, 0,   0,   snan, 0,    0,    qnan, neg0, 0,      // two NaN patterns: two positions
            one,  one, one, one,  one,  one,  0,    0,    neg0};  // (1,1,1) twice, (+0,+0,+0) again
  const Welded w = corner_weld(c, 1, 1, 64, false);
  const std::vector<std::uint32_t> want_ids = {0, 0, 1, 2, 3, 2, 4, 4, 0};
  EXPECT_EQ(w.ids, want_ids);
  ASSERT_EQ(w.positions.size(), 5u);
  EXPECT_FALSE(std::signbit(w.positions[0].x));
  expect_same(w, serial_weld(c), "specials");
}

TEST(CornerWeld, PatternsKeptManyTimesAreOnePosition) {
  // A one-pattern-per-slot cache of 64 entries and 40 patterns that keep
  // evicting each other: each is kept many times, so one hash has long runs
  // (the sorted path) as well as short ones.
  std::mt19937 rng(11);
  Corners c = random_corners(rng, 20000, 40);
  CornerWelder probe(64, 64);
  const std::vector<unsigned char> bytes = records(c, 36);
  std::vector<std::uint32_t> ids(3 * c.triangles());
  probe.add_triangles(0, bytes.data(), c.triangles(), 36, ids.data());
  EXPECT_GT(probe.kept(), 40u * 9);  // some pattern was kept more than 8 times
  expect_same(corner_weld(c, c.triangles() / 3, 97, 64, true), serial_weld(c), "long runs");
}

TEST(CornerWeld, TwoPatternsOfOneSortKeyStayApartAndEachWelds) {
  // Two patterns whose hashes share the low 32 bits (the sort key), found by
  // a birthday search, each kept many times through a small cache: their run
  // of one key interleaves them, and each must still weld to its own position.
  std::mt19937 rng(5);
  std::map<std::uint32_t, Bits> by_key;
  Bits a{}, b{};
  for (;;) {
    const Bits p{rng(), rng(), rng()};
    const auto h =
        static_cast<std::uint32_t>(CornerWelder::hash_bits(std::get<0>(p), std::get<1>(p), std::get<2>(p)));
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
  expect_same(corner_weld(c, 0, 50, 64, false), serial_weld(c), "one sort key, two patterns");
}

TEST(CornerWeld, PatternsCrowdingOneStretchOfABucketsTableAreSortedInstead) {
  // 64 patterns whose hashes share the top 10 bits (one bucket) and the low 9
  // (one start in any table of up to 512 slots), found by search: each probes
  // past every one before it, more than the bucket's probe budget, so the
  // bucket is welded by sorting. Through a 64-entry cache the patterns evict
  // each other and are kept many times; each must still weld to one position.
  std::mt19937 rng(13);
  const auto hash32 = [](const Bits& p) {
    return static_cast<std::uint32_t>(
        CornerWelder::hash_bits(std::get<0>(p), std::get<1>(p), std::get<2>(p)));
  };
  std::vector<Bits> crowd;
  std::uint32_t want = 0;
  while (crowd.size() < 64) {
    const Bits p{rng(), rng(), rng()};
    const std::uint32_t h = hash32(p);
    if (crowd.empty()) want = h;
    if ((h >> 22) == (want >> 22) && (h & 511u) == (want & 511u) &&
        std::find(crowd.begin(), crowd.end(), p) == crowd.end())
      crowd.push_back(p);
  }
  Corners c;
  std::uniform_int_distribution<std::size_t> pick(0, crowd.size() - 1);
  for (int i = 0; i < 3 * 100; ++i) {
    const Bits& p = crowd[pick(rng)];
    c.bits.insert(c.bits.end(), {std::get<0>(p), std::get<1>(p), std::get<2>(p)});
  }
  const Welded want_weld = serial_weld(c);
  const std::vector<unsigned char> bytes = records(c, 36);
  Welded got;
  got.ids.assign(3 * c.triangles(), 0);
  CornerWelder welder(64, 0);
  welder.add_triangles(0, bytes.data(), c.triangles(), 36, got.ids.data());
  EXPECT_GT(welder.kept(), 2 * want_weld.positions.size());  // patterns kept again and again
  const std::span<std::uint32_t> ids(got.ids);
  ASSERT_TRUE(welder.finish(got.positions, ids, {}, false));
  EXPECT_EQ(welder.sorted_buckets(), 1u);
  expect_same(got, want_weld, "one crowded bucket");
  // Random patterns never crowd a table so.
  const Corners r = random_corners(rng, 3000, 2000);
  CornerWelder plain(64, 64);
  const std::vector<unsigned char> rbytes = records(r, 36);
  std::vector<std::uint32_t> rids(3 * r.triangles());
  plain.add_triangles(0, rbytes.data(), r.triangles(), 36, rids.data());
  std::vector<glm::dvec3> rpositions;
  ASSERT_TRUE(plain.finish(rpositions, rids, {}, false));
  EXPECT_EQ(plain.sorted_buckets(), 0u);
}

TEST(CornerWeld, RefusesMorePositionsThanTheLimitBeforeWritingAny) {
  std::mt19937 rng(9);
  const Corners c = random_corners(rng, 50, 1000);
  const std::size_t distinct = serial_weld(c).positions.size();
  for (const std::size_t limit : {distinct - 1, distinct}) {
    const std::vector<unsigned char> bytes = records(c, 36);
    std::vector<std::uint32_t> ids(3 * c.triangles()), before;
    CornerWelder welder(150, 0);
    welder.add_triangles(0, bytes.data(), c.triangles(), 36, ids.data());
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

TEST(CornerWeld, AppendsAfterPositionsAlreadyThere) {
  std::mt19937 rng(3);
  const Corners c = random_corners(rng, 100, 30);
  const std::vector<unsigned char> bytes = records(c, 36);
  std::vector<std::uint32_t> ids(3 * c.triangles());
  CornerWelder welder(300, 0);
  welder.add_triangles(0, bytes.data(), c.triangles(), 36, ids.data());
  std::vector<glm::dvec3> positions(5, glm::dvec3(9.0));
  welder.finish(positions, ids, {}, false);
  const Welded want = serial_weld(c);
  ASSERT_EQ(positions.size(), 5 + want.positions.size());
  for (std::size_t i = 0; i < ids.size(); ++i) EXPECT_EQ(ids[i], 5 + want.ids[i]);
}

}  // namespace
}  // namespace geometry_corner_weld_test
}  // namespace pv
