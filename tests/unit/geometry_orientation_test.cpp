// Orientation: a cube (consistent, one face flipped, inverted), a Moebius
// strip (non-orientable), components and boundary edges.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "../render/mesh_builders.hpp"
#include "geometry/orientation.hpp"

namespace pv {
namespace geometry_orientation_test {
namespace {

TEST(GeometryOrientation, CubeIsClosedAndOutward) {
  const PolygonMesh m = test::unit_cube();
  EXPECT_DOUBLE_EQ(signed_volume6(m, {0, 1, 2, 3, 4, 5}), 6.0);  // 6 * unit volume
  const OrientationReport r = analyze_orientation(m);
  EXPECT_EQ(r.edges, 12u);
  EXPECT_EQ(r.inconsistent_edges, 0u);
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_TRUE(r.closed_and_consistent);
  EXPECT_TRUE(r.closed_consistent_outward);
  EXPECT_TRUE(r.inconsistent_faces.empty());
}

// Faces whose corners are all one position have no edges: not closed, so
// not inward either (a zero volume is not positive), and nothing to sort.
TEST(GeometryOrientation, FacesOnOnePointHaveNoEdgesAndAreOpen) {
  PolygonMesh m;
  m.positions.assign(4, glm::dvec3(1, 1, 1));
  m.add_face(std::vector<std::uint32_t>{0, 1, 2});
  m.add_face(std::vector<std::uint32_t>{1, 2, 3});
  const OrientationReport r = analyze_orientation(m);
  EXPECT_EQ(r.edges, 0u);
  EXPECT_FALSE(orientation_closed(r));
  EXPECT_STREQ(orientation_verdict(r), "open");
}

TEST(GeometryOrientation, FlippedFaceIsReportedAndFixed) {
  PolygonMesh m = test::unit_cube();
  test::flip_face(m, 3);
  const OrientationReport r = analyze_orientation(m);
  EXPECT_EQ(r.inconsistent_edges, 4u);  // the flipped quad's four edges
  EXPECT_FALSE(r.closed_and_consistent);
  // The flipped face and its four neighbours (all but the opposite face 2).
  EXPECT_EQ(r.inconsistent_faces, (std::vector<std::uint32_t>{0, 1, 3, 4, 5}));
  const ReorientResult fix = reorient_components(m, OrientPolicy::Majority);
  EXPECT_EQ(fix.flipped_faces, 1u);
  EXPECT_EQ(fix.non_orientable_components, 0u);
  EXPECT_TRUE(analyze_orientation(m).closed_consistent_outward);
  EXPECT_EQ(m.face(3)[0], 2u);  // face 3 reversed back: 3 7 6 2 or a rotation of 2 6 7 3
}

TEST(GeometryOrientation, InvertedCubeTurnsOutward) {
  PolygonMesh m = test::unit_cube();
  for (std::size_t f = 0; f < 6; ++f) test::flip_face(m, f);
  EXPECT_TRUE(analyze_orientation(m).closed_and_consistent);
  EXPECT_FALSE(analyze_orientation(m).closed_consistent_outward);
  EXPECT_EQ(reorient_components(m, OrientPolicy::Majority).flipped_faces, 0u);  // already consistent
  EXPECT_EQ(reorient_components(m, OrientPolicy::Outward).flipped_faces, 6u);
  EXPECT_TRUE(analyze_orientation(m).closed_consistent_outward);
}

TEST(GeometryOrientation, MoebiusStripIsNonOrientable) {
  // Quads (t_i, b_i, b_i+1, t_i+1) around a loop, the last one joined with
  // a half twist: (t_n-1, b_n-1, t_0, b_0). Its edge t0-b0 runs the same way as
  // quad 0's, and no choice of flips can fix every edge.
  constexpr std::uint32_t n = 8;
  PolygonMesh m;
  for (std::uint32_t i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    m.positions.push_back({std::cos(a), std::sin(a), 0.2});   // t_i = 2i
    m.positions.push_back({std::cos(a), std::sin(a), -0.2});  // b_i = 2i+1
  }
  for (std::uint32_t i = 0; i + 1 < n; ++i) {
    const std::uint32_t q[4] = {2 * i, 2 * i + 1, 2 * i + 3, 2 * i + 2};
    m.add_face(q);
  }
  const std::uint32_t last[4] = {2 * n - 2, 2 * n - 1, 0, 1};
  m.add_face(last);
  const OrientationReport r = analyze_orientation(m);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.non_orientable_components, 1u);
  EXPECT_EQ(r.inconsistent_edges, 1u);
  EXPECT_EQ(r.boundary_edges, 2u * n);  // one boundary loop of length 2n
  const ReorientResult fix = reorient_components(m);
  EXPECT_EQ(fix.non_orientable_components, 1u);
  EXPECT_EQ(fix.flipped_faces, 0u);
}

TEST(GeometryOrientation, ComponentsAndOneComponentOnly) {
  PolygonMesh m = test::unit_cube();
  PolygonMesh c2 = test::unit_cube();
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (auto p : c2.positions) m.positions.push_back(p + glm::dvec3(5, 0, 0));
  for (std::size_t f = 0; f < 6; ++f) {
    std::vector<std::uint32_t> idx;
    for (auto i : c2.face(f)) idx.push_back(i + base);
    m.add_face(idx);
  }
  test::flip_face(m, 0);
  test::flip_face(m, 7);
  EXPECT_EQ(analyze_orientation(m).components, 2u);
  EXPECT_EQ(reorient_components(m, OrientPolicy::Outward, 1u).flipped_faces, 1u);  // face 7 only
  const OrientationReport r = analyze_orientation(m);
  EXPECT_EQ(r.inconsistent_edges, 4u);  // face 0 untouched
  EXPECT_EQ(r.face_component[0], 0u);
  EXPECT_EQ(r.face_component[11], 1u);
}

TEST(GeometryOrientation, OpenPatchKeepsMajority) {
  // Two triangles of a square sharing the diagonal, the second one flipped.
  PolygonMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::uint32_t a[3] = {0, 1, 2}, b[3] = {0, 3, 2};
  m.add_face(a);
  m.add_face(b);
  const OrientationReport r = analyze_orientation(m);
  EXPECT_EQ(r.inconsistent_edges, 1u);
  EXPECT_EQ(r.boundary_edges, 4u);
  EXPECT_EQ(reorient_components(m).flipped_faces, 1u);
  EXPECT_EQ(analyze_orientation(m).inconsistent_edges, 0u);
}

// The lecture's chain as inline polygons: every polygon brings its own copies
// of the shared points C, D and E, F, so topology comes from exact positions.
PolygonMesh inline_chain(bool flip_cdef) {
  using P = glm::dvec3;
  std::array<P, 4> abcd{P{-1, -1.5, 0.8}, {1, -1.5, 0.8}, {1, -0.5, 0}, {-1, -0.5, 0}};
  std::array<P, 4> cdef{P{-1, -0.5, 0}, {1, -0.5, 0}, {1, 0.5, 0}, {-1, 0.5, 0}};
  std::array<P, 4> efhg{P{-1, 0.5, 0}, {1, 0.5, 0}, {1, 1.5, 0.8}, {-1, 1.5, 0.8}};
  if (flip_cdef) std::reverse(cdef.begin(), cdef.end());
  PolygonMesh m;
  m.add_polygon(abcd);
  m.add_polygon(cdef);
  m.add_polygon(efhg);
  return m;
}

TEST(GeometryOrientation, InlinePolygonsShareEdgesByPosition) {
  const OrientationReport r = analyze_orientation(inline_chain(false));
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.inconsistent_edges, 0u);
  EXPECT_EQ(r.boundary_edges, 8u);  // 12 polygon edges, two of them (CD, EF) shared
  const OrientationReport flipped = analyze_orientation(inline_chain(true));
  EXPECT_EQ(flipped.components, 1u);
  EXPECT_EQ(flipped.inconsistent_edges, 2u);  // CD and EF, each traversed the same way twice
  PolygonMesh fixed = inline_chain(true);
  EXPECT_EQ(reorient_components(fixed, OrientPolicy::Majority).flipped_faces, 1u);
  EXPECT_EQ(analyze_orientation(fixed).inconsistent_edges, 0u);
}

TEST(GeometryOrientation, NegativeZeroIsTheSamePosition) {
  PolygonMesh m;
  const std::array<glm::dvec3, 3> a{glm::dvec3{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::array<glm::dvec3, 3> b{glm::dvec3{1, 0, -0.0}, {-0.0, 0, 0}, {0, -1, 0}};
  m.add_polygon(a);
  m.add_polygon(b);
  EXPECT_EQ(analyze_orientation(m).components, 1u);
}

// A pyramid over a 40-gon: the apex (vertex 0) is on 40 edges, 80 uses, more
// than a small bucket sorts by insertion. 40 sides and 40 base edges.
PolygonMesh pyramid(std::uint32_t n) {
  PolygonMesh m;
  m.positions.push_back({0, 0, 1});
  for (std::uint32_t i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    m.positions.push_back({std::cos(a), std::sin(a), 0});  // counter-clockwise seen from +z
  }
  for (std::uint32_t i = 0; i < n; ++i) m.add_face(std::array<std::uint32_t, 3>{1 + i, 1 + (i + 1) % n, 0});
  std::vector<std::uint32_t> base;
  for (std::uint32_t i = n; i > 0; --i) base.push_back(i);  // clockwise from +z: facing down
  m.add_face(base);
  return m;
}

TEST(GeometryOrientation, PyramidWithABusyApexIsClosedAndOutward) {
  const OrientationReport r = analyze_orientation(pyramid(40));
  EXPECT_EQ(r.edges, 80u);
  EXPECT_EQ(r.boundary_edges + r.inconsistent_edges + r.non_manifold_edges, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_TRUE(r.closed_consistent_outward);
}

TEST(GeometryOrientation, PyramidWithAFlippedSideIsNotConsistent) {
  PolygonMesh m = pyramid(40);
  test::flip_face(m, 5);
  const OrientationReport r = analyze_orientation(m);
  EXPECT_EQ(r.inconsistent_edges, 3u);  // the flipped triangle's three edges
  EXPECT_FALSE(r.closed_and_consistent);
  EXPECT_FALSE(r.closed_consistent_outward);
  EXPECT_EQ(r.inconsistent_faces, (std::vector<std::uint32_t>{4, 5, 6, 40}));  // it, its sides, the base
}

TEST(GeometryOrientation, OpenBoxIsNotClosed) {
  PolygonMesh m = test::unit_cube();
  m.face_offsets.pop_back();  // the last quad (1 3 7 5) gone: its four edges are boundary edges
  m.face_indices.resize(m.face_offsets.back());
  const OrientationReport r = analyze_orientation(m);
  EXPECT_EQ(r.edges, 12u);
  EXPECT_EQ(r.boundary_edges, 4u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_FALSE(r.closed_and_consistent);
  EXPECT_FALSE(r.closed_consistent_outward);
}

// A unit cube and an inverted half cube beside it: the volumes sum to
// 6 - 0.75 > 0, but each component must be outward on its own.
TEST(GeometryOrientation, EachComponentMustBeOutward) {
  PolygonMesh m = test::unit_cube();
  PolygonMesh small = test::unit_cube();
  for (auto& p : small.positions) p = p * 0.5 + glm::dvec3(3, 0, 0);
  for (std::size_t f = 0; f < small.face_count(); ++f) test::flip_face(small, f);
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), small.positions.begin(), small.positions.end());
  for (std::size_t f = 0; f < small.face_count(); ++f) {
    std::vector<std::uint32_t> idx(small.face(f).begin(), small.face(f).end());
    for (auto& i : idx) i += base;
    m.add_face(idx);
  }
  const OrientationReport r = analyze_orientation(m);
  EXPECT_TRUE(r.closed_and_consistent);
  EXPECT_EQ(r.components, 2u);
  EXPECT_EQ(r.face_component[0], 0u);
  EXPECT_EQ(r.face_component[6], 1u);
  EXPECT_FALSE(r.closed_consistent_outward);
}

}  // namespace
}  // namespace geometry_orientation_test
}  // namespace pv
