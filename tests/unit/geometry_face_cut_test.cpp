// Cutting a polygon mesh into indexed triangles (geometry/face_cut.hpp):
// hand-derived cases (a square fanned, a dart ear-clipped along its inner
// diagonal, a house fanned from its first corner, a twisted quad's normal the
// diagonals' cross product), the faces refused, and a large mixed mesh cut on
// two threads against triangulate_polygon and polygon_normal face by face.
#include <algorithm>
#include <cmath>
#include <string>
#include <random>
#include <vector>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "geometry/face_cut.hpp"
#include "geometry/flat_vertex_buffer.hpp"
#include "geometry/octahedral_normal.hpp"
#include "geometry/triangulate.hpp"
#include "base/parallel.hpp"
#include "geometry/undrawn_triangles.hpp"
#include "../render/mesh_builders.hpp"

namespace pv {
namespace geometry_face_cut_test {
namespace {

using P = std::vector<glm::dvec3>;

// cut_faces into vectors.
bool cut(const PolygonMesh& m, std::vector<std::uint32_t>& tri, std::vector<glm::vec2>& normals) {
  CutTriangles c;
  if (!cut_faces(m, c)) return false;
  tri.assign(c.corners.get(), c.corners.get() + 3 * c.count);
  normals.assign(c.normals.get(), c.normals.get() + c.count);
  return true;
}

// Twice the signed area of triangle t in the z = 0 plane, from the mesh's positions.
double twice_area(const PolygonMesh& m, const std::vector<std::uint32_t>& tri, std::size_t t) {
  const glm::dvec3 &a = m.positions[tri[3 * t]], &b = m.positions[tri[3 * t + 1]],
                   &c = m.positions[tri[3 * t + 2]];
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool contains_xy(const PolygonMesh& m, const std::vector<std::uint32_t>& tri, std::size_t t, glm::dvec2 q) {
  auto side = [&](int i, int j) {
    const glm::dvec3 &a = m.positions[tri[3 * t + i]], &b = m.positions[tri[3 * t + j]];
    return (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
  };
  return side(0, 1) > 0 && side(1, 2) > 0 && side(2, 0) > 0;
}

TEST(FaceCut, HandCases) {
  PolygonMesh m;
  m.add_polygon(P{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});             // face 0: a triangle, vertices 0-2
  m.add_polygon(P{{2, 0, 0}, {3, 0, 0}, {3, 1, 0}, {2, 1, 0}});  // face 1: the unit square, 3-6
  // Face 2, vertices 7-10: a dart, concave at (4.5, 0.5). Its only inner
  // diagonal is corner 0 to corner 2; the point (4.8, 0.8) lies in its notch.
  m.add_polygon(P{{4, 0, 0}, {6, 0, 0}, {4.5, 0.5, 0}, {4, 2, 0}});
  // Face 3, vertices 11-15: a house, the unit square with a roof to (7.5, 1.5), fanned from corner 0.
  m.add_polygon(P{{7, 0, 0}, {8, 0, 0}, {8, 1, 0}, {7.5, 1.5, 0}, {7, 1, 0}});
  // Face 4, vertices 16-19: a twisted quad; its normal is (c - a) x (d - b) normalised.
  const P twisted = {{0, 3, 0}, {1, 3, 0.5}, {1, 4, 0}, {0, 4, 0.5}};
  m.add_polygon(twisted);
  std::vector<std::uint32_t> tri;
  std::vector<glm::vec2> normals;
  ASSERT_TRUE(cut(m, tri, normals));
  ASSERT_EQ(tri.size(), 3u * (1 + 2 + 2 + 3 + 2));
  ASSERT_EQ(normals.size(), 10u);
  const std::vector<std::uint32_t> fanned = {0, 1, 2, 3, 4, 5, 3, 5, 6};
  EXPECT_EQ(std::vector<std::uint32_t>(tri.begin(), tri.begin() + 9), fanned);
  // The dart: two triangles of area 1/2 each, both on the diagonal 7-9, neither in the notch.
  for (std::size_t t : {3u, 4u}) {
    EXPECT_DOUBLE_EQ(twice_area(m, tri, t), 1.0) << "triangle " << t;
    EXPECT_FALSE(contains_xy(m, tri, t, {4.8, 0.8})) << "triangle " << t;
    int on_diagonal = 0;
    for (int k = 0; k < 3; ++k) on_diagonal += tri[3 * t + k] == 7 || tri[3 * t + k] == 9;
    EXPECT_EQ(on_diagonal, 2) << "triangle " << t;
  }
  const std::vector<std::uint32_t> house = {11, 12, 13, 11, 13, 14, 11, 14, 15};
  EXPECT_EQ(std::vector<std::uint32_t>(tri.begin() + 15, tri.begin() + 24), house);
  // Planar faces in z = 0, counter-clockwise: +z, exactly, through the encoding.
  for (std::size_t t = 0; t < 8; ++t) EXPECT_EQ(decode_octahedral(normals[t]), glm::dvec3(0, 0, 1)) << t;
  const glm::dvec3 n = glm::normalize(glm::cross(twisted[2] - twisted[0], twisted[3] - twisted[1]));
  for (std::size_t t : {8u, 9u}) {
    EXPECT_LT(glm::length(decode_octahedral(normals[t]) - n), 1e-6) << t;
    EXPECT_EQ(normals[t], encode_octahedral(n)) << "both triangles carry the quad's normal";
  }
}

// The triangles of `cut` as float positions relative to origin, corner for corner.
std::vector<glm::vec3> corners_of(const PolygonMesh& m, const std::vector<std::uint32_t>& tri,
                                  const glm::dvec3& origin) {
  std::vector<glm::vec3> out;
  for (const std::uint32_t i : tri) out.push_back(glm::vec3(m.positions[i] - origin));
  return out;
}

std::vector<glm::vec3> corners_of(const FlatVertexBuffer& b) {
  std::vector<glm::vec3> out;
  for (const FlatVertex& v : b.vertices) out.push_back(v.position);
  return out;
}

TEST(FaceCut, FacesTheFastPathRefusesAreCutAsTheGeneralPathDrawsThem) {
  // A square, then faces that cut_face refuses, which send the flat buffer
  // down its general path: a pentagon with a corner listed twice (the ear
  // clipper gives 2 triangles, not 3), a quad with a collapsed edge (one
  // triangle), a quad folded over seen along its normal (corners 1 and 2
  // swapped: its two halves cross), and a triangle closed on its first corner
  // (none). cut_faces gives the buffer's triangles, corner for corner, with
  // each face's normal.
  const P square = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  PolygonMesh m;
  m.add_polygon(square);
  m.add_polygon(P{{2, 0, 0}, {3, 0, 0}, {3, 0, 0}, {3, 1, 0}, {2, 1, 0}});
  m.add_polygon(P{{4, 0, 0}, {5, 0, 0}, {5, 1, 0}, {5, 1, 0}});
  m.add_polygon(P{{6, 0, 0}, {7, 1, 0.2}, {7, 0, 0}, {6, 1, 0.1}});
  m.add_polygon(P{{8, 0, 0}, {9, 0, 0}, {8, 0, 0}});
  FaceCut probe;
  std::vector<std::uint32_t> ears;
  for (std::size_t f = 1; f < m.face_count(); ++f) {
    P pts;
    m.face_points(f, pts);
    EXPECT_FALSE(cut_face(pts, probe, ears)) << "face " << f << " is refused";
  }
  EXPECT_EQ(first_face_drawn_short(m), 1u);
  std::vector<std::uint32_t> tri;
  std::vector<glm::vec2> normals;
  ASSERT_TRUE(cut(m, tri, normals));
  const glm::dvec3 origin(3, 0.5, 0);
  FlatVertexBuffer b;
  build_flat_vertex_buffer(m, origin, b);
  ASSERT_LT(b.triangle_count(), 2u + 3 + 2 + 2 + 1) << "the general path: some faces give fewer";
  EXPECT_EQ(corners_of(m, tri, origin), corners_of(b));
  ASSERT_EQ(normals.size(), b.triangle_count());
  for (std::size_t t = 0; t < b.triangle_count(); ++t)
    EXPECT_EQ(normals[t], encode_octahedral(b.face_normals[b.triangle_face[t]].normal)) << t;
  // A face of two corners is not a face to cut; a corner at infinity gives no triangle (nor does the buffer).
  PolygonMesh two;
  two.add_polygon(square);
  two.add_polygon(P{{2, 0, 0}, {3, 0, 0}});
  EXPECT_FALSE(cut(two, tri, normals));
  PolygonMesh far;
  far.add_polygon(square);
  far.add_polygon(P{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, INFINITY, 0}});
  ASSERT_TRUE(cut(far, tri, normals));
  EXPECT_EQ(tri.size(), 6u);
  // A degenerate square (all corners on a line) is cut, with the zero normal's marker.
  PolygonMesh flat;
  flat.add_polygon(P{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
  ASSERT_TRUE(cut(flat, tri, normals));
  ASSERT_EQ(normals.size(), 2u);
  EXPECT_EQ(decode_octahedral(normals[0]), glm::dvec3(0.0));
  EXPECT_EQ(first_face_drawn_short(flat), 1u) << "drawn whole";
}

TEST(FaceCut, LargeMixedMeshIsEachFacesTriangulation) {
  // Triangles, quads (planar, twisted and concave) and 5- to 9-gons (convex
  // and concave), more faces than kTwoThreadMinItems so that two threads cut
  // them; each face's triangles must be triangulate_polygon's with
  // polygon_normal's normal, at its place in the sequence.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PolygonMesh m;
  const std::size_t faces = kTwoThreadMinItems + 1234;
  for (std::size_t f = 0; f < faces; ++f) {
    const int n = 3 + int(f % 7);
    P pts;
    for (int k = 0; k < n; ++k) {
      const double a = 2 * M_PI * (k + 0.4 * u(rng)) / n;
      const double r = f % 3 == 1 ? 0.3 + 0.7 * u(rng) : 1.0;
      pts.push_back(glm::dvec3(double(f % 500), double(f / 500), 0.0) +
                    r * glm::dvec3(std::cos(a), std::sin(a), 0.1 * u(rng)));  // most not planar
    }
    m.add_polygon(pts);
  }
  std::vector<std::uint32_t> tri;
  std::vector<glm::vec2> normals;
  ASSERT_TRUE(cut(m, tri, normals));
  std::vector<std::uint32_t> expect;
  std::vector<glm::vec2> expect_normals;
  P pts;
  std::vector<std::uint32_t> cut;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    m.face_points(f, pts);
    const FaceNormal fn = polygon_normal(pts);
    cut.clear();
    ASSERT_EQ(triangulate_polygon(pts, fn.normal, cut), pts.size() - 2) << "face " << f;
    for (const std::uint32_t k : cut) expect.push_back(m.face(f)[k]);
    expect_normals.insert(expect_normals.end(), pts.size() - 2, encode_octahedral(fn.normal));
  }
  ASSERT_EQ(tri.size(), expect.size());
  EXPECT_TRUE(tri == expect);
  EXPECT_TRUE(normals == expect_normals);
}

TEST(FaceCut, TestedAsCutLeavesOutWhatTheTrianglesTestWould) {
  // A bumpy sphere of quads (most not planar; triangles at the poles) and
  // scattered concave prisms, more faces than kTwoThreadMinItems, seen in
  // one frame. Cut with the frame's test, the triangles kept (and their
  // normals) must be those of the plain cut after keep_possibly_drawn: a quad
  // goes whole only where each triangle of either cut would go alone.
  PolygonMesh m = test::quad_sphere(300, 700, 0.02);
  for (int k = 0; k < 40; ++k)
    test::append_scaled(m, test::l_prism(0.5), 0.05 + 0.01 * (k % 5),
                        {1.2 * std::cos(0.3 * k), 1.2 * std::sin(0.3 * k), 0.05 * k - 1.0});
  // Darts (concave quads, ear-clipped) from a tenth of a pixel to tens of pixels, facing the eye and away.
  PolygonMesh darts;
  darts.add_polygon(P{{0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}});
  darts.add_polygon(P{{0, 2, 0.1}, {0.5, 0.5, 0.1}, {2, 0, 0.1}, {0, 0, 0.1}});
  for (int k = 0; k < 2000; ++k)
    test::append_scaled(m, darts, 1e-4 * (1 + k % 300),
                        {0.9 * std::cos(0.7 * k), 0.9 * std::sin(1.1 * k), 1.1});
  ASSERT_GT(m.face_count(), kTwoThreadMinItems);
  for (const int tests : {1, 2, 3}) {
    SCOPED_TRACE("tests " + std::to_string(tests));
    WindowMapping w;
    w.clip_from_position = glm::perspective(0.8f, 1280.0f / 720.0f, 0.1f, 20.0f) *
                           glm::lookAt(glm::vec3(0.3f, 0.4f, 3.2f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    w.width = 1280, w.height = 720, w.subpixel_bits = 8;
    w.culls_back_faces = tests & 1;
    w.single_sample = tests & 2;
    CutTriangles all, some;
    ASSERT_TRUE(cut_faces(m, all));
    const UndrawnTest test(m.positions.data(), m.positions.size(), glm::dvec3(0.0), w);
    UndrawnCount dropped;
    ASSERT_TRUE(cut_faces(m, some, &test, &dropped));
    std::vector<std::uint32_t> kept(all.corners.get(), all.corners.get() + 3 * all.count);
    const UndrawnCount expect = keep_possibly_drawn(m.positions.data(), m.positions.size(), glm::dvec3(0.0),
                                                    kept.data(), all.count, w);
    // The kept triangles are a subsequence of the plain cut's, each with its normal there.
    std::vector<glm::vec2> kept_normals;
    for (std::size_t t = 0; t < all.count && kept_normals.size() < expect.kept; ++t)
      if (std::equal(&all.corners[3 * t], &all.corners[3 * t] + 3, &kept[3 * kept_normals.size()]))
        kept_normals.push_back(all.normals[t]);
    ASSERT_EQ(kept_normals.size(), expect.kept);
    EXPECT_GT(expect.back_faces + expect.no_centre, all.count / 20);  // a twentieth at the least (no centre)
    ASSERT_EQ(some.count, expect.kept);
    EXPECT_EQ(dropped.kept, expect.kept);
    EXPECT_EQ(dropped.back_faces + dropped.no_centre, expect.back_faces + expect.no_centre);
    EXPECT_TRUE(std::equal(some.corners.get(), some.corners.get() + 3 * some.count, kept.data()));
    EXPECT_TRUE(std::equal(some.normals.get(), some.normals.get() + some.count, kept_normals.data()));
    // Quads went whole, before their cut, and some were ear-clipped darts that stayed.
    std::size_t whole = 0, concave_kept = 0;
    P pts;
    for (std::size_t f = 0; f < m.face_count(); ++f) {
      if (m.face(f).size() != 4) continue;
      const bool gone = test.quad(m.face(f).data()) != UndrawnTest::Verdict::Kept;
      whole += gone;
      m.face_points(f, pts);
      concave_kept +=
          !gone && !quad_is_convex(std::span<const glm::dvec3, 4>(pts.data(), 4), polygon_normal(pts).normal);
    }
    EXPECT_GT(whole, 1000u) << "quads that went whole";
    EXPECT_GT(concave_kept, 100u) << "ear-clipped quads cut under the test";
  }
}

}  // namespace
}  // namespace geometry_face_cut_test
}  // namespace pv
