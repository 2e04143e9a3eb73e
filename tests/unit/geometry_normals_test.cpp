// Face normals: hand-derived cases, hard cases with angular error bounds,
// non-finite input, and scale extremes.
#include <cmath>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <gtest/gtest.h>

#include "geometry/face_normals.hpp"
#include "geometry/flat_vertex_buffer.hpp"
#include "geometry/triangulate.hpp"
#include "../support/angles.hpp"

namespace pv {
namespace geometry_normals_test {
namespace {

using P = std::vector<glm::dvec3>;

using test::angle;

TEST(GeometryNormals, UnitRightTriangleIsExactlyZ) {
  const P t = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (auto m : {NormalMethod::TriangleFloat, NormalMethod::TriangleDouble, NormalMethod::TriangleKahan,
                 NormalMethod::NewellFloat, NormalMethod::NewellDouble}) {
    const FaceNormal n = polygon_normal(t, m);
    EXPECT_FALSE(n.degenerate) << normal_method_name(m);
    EXPECT_EQ(n.normal, glm::dvec3(0, 0, 1)) << normal_method_name(m);
  }
}

TEST(GeometryNormals, QuadWithCollinearFirstPoints) {
  // (0,0),(1,0),(2,0) are collinear: the triangle method has no area there.
  const P q = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}};
  const FaceNormal n = polygon_normal(q);
  EXPECT_FALSE(n.degenerate);
  EXPECT_EQ(n.normal, glm::dvec3(0, 0, 1));  // only z terms in the Newell sum
  EXPECT_TRUE(polygon_normal(q, NormalMethod::TriangleDouble).degenerate);
  EXPECT_TRUE(polygon_normal(q, NormalMethod::TriangleFloat).degenerate);
}

TEST(GeometryNormals, LShapeListedAtItsReflexCorner) {
  // The L (0,0),(2,0),(2,1),(1,1),(1,2),(0,2) is counter-clockwise (+z);
  // listed from (2,1) the second point (1,1) is the reflex corner, where
  // (B-A)x(C-A) = (-1,0,0)x(-1,1,0) = (0,0,-1): the wrong side.
  const P l = {{2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}, {0, 0, 0}, {2, 0, 0}};
  EXPECT_EQ(polygon_normal(l).normal, glm::dvec3(0, 0, 1));
  EXPECT_EQ(polygon_normal(l, NormalMethod::TriangleDouble).normal, glm::dvec3(0, 0, -1));
  EXPECT_FALSE(polygon_is_convex(l, {0, 0, 1}));
  EXPECT_EQ(polygon_non_planarity(l, {0, 0, 1}), 0.0);
}

TEST(GeometryNormals, NonPlanarQuadIndependentOfStart) {
  // For a quad Newell's sum is the cross product of the diagonals:
  // (p2-p0) x (p3-p1) = (1,1,1) x (-1,1,0) = (-1,-1,2), whichever vertex is first.
  const P q = {{0, 0, 0}, {1, 0, 0}, {1, 1, 1}, {0, 1, 0}};
  const glm::dvec3 exact = glm::dvec3(-1, -1, 2) / std::sqrt(6.0);
  for (int r = 0; r < 4; ++r) {
    P rot;
    for (int i = 0; i < 4; ++i) rot.push_back(q[(r + i) % 4]);
    const FaceNormal n = polygon_normal(rot);
    EXPECT_LT(angle(n.normal, exact), 1e-15) << "rotation " << r;
    // Each vertex is 1/(2 sqrt 6) from the plane; the bbox diagonal is sqrt 3.
    EXPECT_NEAR(polygon_non_planarity(rot, n.normal), 1.0 / (2 * std::sqrt(6.0) * std::sqrt(3.0)), 1e-15);
  }
}

TEST(GeometryNormals, BowTieIsDegenerate) {
  // Shoelace: 0 - 1 + 1 + 0 = 0: the two lobes cancel.
  const FaceNormal n = polygon_normal(P{{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}});
  EXPECT_TRUE(n.degenerate);
  EXPECT_EQ(n.normal, glm::dvec3(0.0));
}

TEST(GeometryNormals, RepeatedClosingVertexIsDropped) {
  const P open = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  P closed = open;
  closed.push_back(open[0]);
  EXPECT_EQ(open_point_count(closed), 4u);
  EXPECT_EQ(polygon_normal(closed).normal, polygon_normal(open).normal);
  EXPECT_EQ(polygon_normal(closed).normal, glm::dvec3(0, 0, 1));
  EXPECT_TRUE(polygon_is_convex(closed, {0, 0, 1}));
  // Fewer than three distinct points: degenerate.
  EXPECT_TRUE(polygon_normal(P{{0, 0, 0}, {1, 0, 0}, {0, 0, 0}}).degenerate);
  EXPECT_TRUE(polygon_normal(P{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 0, 0}}).degenerate);
}

TEST(GeometryNormals, MetreTriangleFarFromOrigin) {
  // Edges (1,0,0) and (0,1,1) at 1e7: exact normal (0,-1,1)/sqrt 2; every
  // coordinate (1e7 + 1) is exact in double, and in float too (its spacing in
  // [2^23, 2^24) is 1), so float's edges and cross product are exact as well.
  const double o = 1e7;
  const P t = {{o, o, o}, {o + 1, o, o}, {o, o + 1, o + 1}};
  const glm::dvec3 exact = glm::dvec3(0, -1, 1) / std::sqrt(2.0);
  const double err = angle(polygon_normal(t).normal, exact);
  EXPECT_LT(err, 1e-5);
  const FaceNormal f = polygon_normal(t, NormalMethod::TriangleFloat);
  ASSERT_FALSE(f.degenerate);
  EXPECT_LT(angle(f.normal, exact), 1e-6);
}

TEST(GeometryNormals, SliverFarOut) {
  // Base (1000,1000,1000)-(1001,1000,1000), apex at the midpoint raised by
  // h = 2^-24 in y and z (8.4e-8 off the base); (B-A)x(C-A) = (0,-h,h). Float's
  // spacing at 1000 is 2^-14: the apex rounds onto the base, a degenerate triangle.
  const double h = std::ldexp(1.0, -24), o = 1000.0;
  const P t = {{o, o, o}, {o + 1, o, o}, {o + 0.5, o + h, o + h}};
  const glm::dvec3 exact = glm::dvec3(0, -1, 1) / std::sqrt(2.0);
  const FaceNormal n = polygon_normal(t);
  ASSERT_FALSE(n.degenerate);
  const double err = angle(n.normal, exact);
  EXPECT_LT(err, 1e-5);
  EXPECT_TRUE(polygon_normal(t, NormalMethod::TriangleFloat).degenerate);
}

TEST(GeometryNormals, TinyAndHugeTriangles) {
  for (double s : {1e-20, 1e20, 1e-200, 1e200, 1e-300, 1e300}) {
    const P right = {{0, 0, 0}, {s, 0, 0}, {0, s, 0}};
    const FaceNormal a = polygon_normal(right);
    ASSERT_FALSE(a.degenerate) << s;
    EXPECT_LT(angle(a.normal, {0, 0, 1}), 1e-15) << s;
    // A well-shaped quad through the three axis points: normal (1,1,1)/sqrt 3.
    const P q = {{s, 0, 0}, {0.5 * s, 0.5 * s, 0}, {0, s, 0}, {0, 0, s}};
    const FaceNormal b = polygon_normal(q);
    ASSERT_FALSE(b.degenerate) << s;
    EXPECT_LT(angle(b.normal, glm::dvec3(1, 1, 1) / std::sqrt(3.0)), 1e-15) << s;
  }
}

TEST(GeometryNormals, NonFiniteCoordinatesAreFlagged) {
  const double nan = std::nan(""), inf = INFINITY;
  for (double bad : {nan, inf, -inf}) {
    for (std::size_t n : {3u, 4u}) {
      P p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
      p.resize(n);
      p[1].y = bad;
      const FaceNormal f = polygon_normal(p);
      EXPECT_TRUE(f.degenerate);
      EXPECT_TRUE(f.non_finite);
      EXPECT_EQ(f.normal, glm::dvec3(0.0));
      for (auto m : {NormalMethod::TriangleFloat, NormalMethod::TriangleKahan, NormalMethod::NewellFloat})
        EXPECT_TRUE(polygon_normal(p, m).degenerate);
    }
  }
}

TEST(GeometryNormals, NothingNonFiniteReachesTheVertexBuffer) {
  for (bool quads : {false, true}) {
    PolygonMesh m;
    const double nan = std::nan("");
    const std::vector<glm::dvec3> good = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    std::vector<glm::dvec3> bad = good;
    bad[2].x = nan;
    m.add_polygon(std::span(good).first(quads ? 4 : 3));
    m.add_polygon(std::span(bad).first(quads ? 4 : 3));
    FlatVertexBuffer buf;
    build_flat_vertex_buffer(m, {0, 0, 0}, buf);
    ASSERT_EQ(buf.face_normals.size(), 2u);
    EXPECT_TRUE(buf.face_normals[1].non_finite);
    for (const auto& v : buf.vertices)
      for (int k = 0; k < 3; ++k) {
        EXPECT_TRUE(std::isfinite(v.position[k]));
        EXPECT_TRUE(std::isfinite(v.normal[k]));
      }
    EXPECT_EQ(buf.vertices[0].normal, glm::vec3(0, 0, 1));
  }
}

// Signed area about +z of triangle t of the buffer (positions relative to the origin 0).
double signed_area_z(const FlatVertexBuffer& b, std::size_t t) {
  const glm::dvec3 a(b.vertices[3 * t].position), p(b.vertices[3 * t + 1].position),
      c(b.vertices[3 * t + 2].position);
  return 0.5 * glm::cross(p - a, c - a).z;
}

bool contains_xy(const FlatVertexBuffer& b, std::size_t t, glm::dvec2 x) {
  const auto side = [&](int i, int j) {
    const glm::dvec2 p(b.vertices[3 * t + i].position), q(b.vertices[3 * t + j].position);
    return (q.x - p.x) * (x.y - p.y) - (q.y - p.y) * (x.x - p.x) > 0.0;
  };
  return side(0, 1) && side(1, 2) && side(2, 0);
}

TEST(GeometryNormals, TrianglesAndQuadsInOneMesh) {
  // Each face the way a hand would cut it, whether the mesh takes the path for
  // triangles and quads or (face 3, a quad closed on its first vertex) the
  // general one: 1 + 2 + 2 + 1 triangles, all wound +z about the +z normal.
  for (bool closed_quad : {false, true}) {
    PolygonMesh m;
    const P tri = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const P square = {{2, 0, 0}, {3, 0, 0}, {3, 1, 0}, {2, 1, 0}};
    // A dart listed from B: A(0,0) B(2,0) C(1,0.5) D(0,2), C reflex. The fan
    // from B would cover the notch BCD; the cut along CA does not. Area 1.5.
    const P dart = {{2, 0, 0}, {1, 0.5, 0}, {0, 2, 0}, {0, 0, 0}};
    const P closed = {{5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {5, 0, 0}};
    m.add_polygon(tri);
    m.add_polygon(square);
    m.add_polygon(dart);
    if (closed_quad) m.add_polygon(closed);
    FlatVertexBuffer b;
    build_flat_vertex_buffer(m, {0, 0, 0}, b);
    const std::vector<std::uint32_t> faces = closed_quad ? std::vector<std::uint32_t>{0, 1, 1, 2, 2, 3}
                                                         : std::vector<std::uint32_t>{0, 1, 1, 2, 2};
    ASSERT_EQ(b.triangle_face, faces);
    double dart_area = 0.0, square_area = 0.0;
    for (std::size_t t = 0; t < b.triangle_count(); ++t) {
      EXPECT_GT(signed_area_z(b, t), 0.0) << "triangle " << t;
      for (int k = 0; k < 3; ++k) EXPECT_EQ(b.vertices[3 * t + k].normal, glm::vec3(0, 0, 1));
      if (b.triangle_face[t] == 1) square_area += signed_area_z(b, t);
      if (b.triangle_face[t] == 2) {
        dart_area += signed_area_z(b, t);
        EXPECT_FALSE(contains_xy(b, t, {1.0, 2.5 / 3.0})) << "the notch's centroid is covered";
      }
    }
    EXPECT_DOUBLE_EQ(square_area, 1.0);
    EXPECT_DOUBLE_EQ(dart_area, 1.5);
    if (closed_quad) {
      EXPECT_DOUBLE_EQ(signed_area_z(b, 5), 0.5);
    }
  }
}

TEST(GeometryNormals, QuadNormalIsTheDiagonalsCrossProduct) {
  // (C-A) x (D-B) for A(0,0,0) B(2,0,1) C(2,3,1) D(0,3,0): (2,3,1) x (-2,3,-1)
  // = (3*-1 - 1*3, 1*-2 - 2*-1, 2*3 - 3*-2) = (-6, 0, 12), unit (-1, 0, 2)/sqrt 5.
  const FaceNormal n = quad_normal({0, 0, 0}, {2, 0, 1}, {2, 3, 1}, {0, 3, 0});
  EXPECT_FALSE(n.degenerate);
  EXPECT_LT(angle(n.normal, glm::dvec3(-1, 0, 2) / std::sqrt(5.0)), 1e-15);
  // Four collinear points: no area, degenerate; a NaN: non-finite.
  EXPECT_TRUE(quad_normal({0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}).degenerate);
  EXPECT_TRUE(quad_normal({0, 0, 0}, {1, 0, 0}, {1, std::nan(""), 0}, {0, 1, 0}).non_finite);
  // Far out of the fast path's range the scaled Newell sum takes over.
  const FaceNormal tiny = quad_normal({0, 0, 0}, {1e-80, 0, 0}, {1e-80, 1e-80, 0}, {0, 1e-80, 0});
  EXPECT_FALSE(tiny.degenerate);
  EXPECT_EQ(tiny.normal, glm::dvec3(0, 0, 1));
}

TEST(GeometryNormals, ClassificationByIndex) {
  PolygonMesh m;
  m.add_polygon(P{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});                                   // 0 fine
  m.add_polygon(P{{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}});                        // 1 bow-tie
  m.add_polygon(P{{0, 0, 0}, {1, 0, 0}, {1, 1, 1}, {0, 1, 0}});                        // 2 non-planar
  m.add_polygon(P{{2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}, {0, 0, 0}, {2, 0, 0}});  // 3 concave
  m.add_polygon(P{{0, 0, 0}, {1, 0, 0}, {1, 1, 1e-9}, {0, 1, 0}});                     // 4 planar enough
  const auto normals = face_normals(m);
  const FaceClassification c = classify_faces(m, normals);
  EXPECT_EQ(c.degenerate, std::vector<std::uint32_t>{1});
  EXPECT_EQ(c.non_planar, std::vector<std::uint32_t>{2});
  EXPECT_EQ(c.concave, std::vector<std::uint32_t>{3});
}

TEST(GeometryNormals, StarPentagramIsNotConvex) {
  // Every turn of a pentagram is the same way, but it winds twice.
  P star;
  for (int i = 0; i < 5; ++i) {
    const double a = 2 * M_PI * (2 * i) / 5;
    star.push_back({std::cos(a), std::sin(a), 0});
  }
  const FaceNormal n = polygon_normal(star);
  ASSERT_FALSE(n.degenerate);
  EXPECT_FALSE(polygon_is_convex(star, n.normal));
}

TEST(GeometryNormals, PolygonsOfAnySizeInOneMesh) {
  // Convex polygons are fanned from their first corner and a concave one is
  // ear-clipped, each giving size - 2 triangles in face order, whichever path
  // the mesh takes. With extra = true two more faces come: a pentagon with a
  // collinear corner (still convex: fanned, its first triangle of zero area)
  // and one with a repeated corner, which gives one triangle fewer and so
  // sends the whole mesh to the general path. Areas by hand.
  for (bool extra : {false, true}) {
    PolygonMesh m;
    // A regular hexagon of circumradius 1 about (0, 0): area 3 sqrt(3) / 2.
    P hexagon;
    for (int k = 0; k < 6; ++k) hexagon.push_back({std::cos(k * M_PI / 3.0), std::sin(k * M_PI / 3.0), 0.0});
    // A house: the unit square with a roof to (3.5, 1.5): area 1.25.
    const P house = {{3, 0, 0}, {4, 0, 0}, {4, 1, 0}, {3.5, 1.5, 0}, {3, 1, 0}};
    // An arrow, concave at (6, 0.5): the 2x2 square's upper edge dented to
    // it, area 4 - 0.5 * 2 * 1.5 = 2.5. A fan from (5, 0) would cover the notch.
    const P arrow = {{5, 0, 0}, {7, 0, 0}, {7, 2, 0}, {6, 0.5, 0}, {5, 2, 0}};
    // Unit squares listed with the midpoint of the lower edge, or a corner twice: area 1 each.
    const P collinear = {{9, 0, 0}, {9.5, 0, 0}, {10, 0, 0}, {10, 1, 0}, {9, 1, 0}};
    const P repeated = {{12, 0, 0}, {13, 0, 0}, {13, 0, 0}, {13, 1, 0}, {12, 1, 0}};
    m.add_polygon(hexagon);
    m.add_polygon(house);
    m.add_polygon(arrow);
    if (extra) {
      m.add_polygon(collinear);
      m.add_polygon(repeated);
    }
    FlatVertexBuffer b;
    build_flat_vertex_buffer(m, {0, 0, 0}, b);
    std::vector<std::uint32_t> faces = {0, 0, 0, 0, 1, 1, 1, 2, 2, 2};
    if (extra) faces.insert(faces.end(), {3, 3, 3, 4, 4});
    ASSERT_EQ(b.triangle_face, faces);
    std::vector<double> area(m.face_count(), 0.0);
    for (std::size_t t = 0; t < b.triangle_count(); ++t) {
      if (t == 10) {
        EXPECT_EQ(signed_area_z(b, t), 0.0) << "the collinear corner's triangle";
      } else {
        EXPECT_GT(signed_area_z(b, t), 0.0) << "triangle " << t;
      }
      for (int k = 0; k < 3; ++k) EXPECT_EQ(b.vertices[3 * t + k].normal, glm::vec3(0, 0, 1));
      area[b.triangle_face[t]] += signed_area_z(b, t);
      if (b.triangle_face[t] == 2) {
        EXPECT_FALSE(contains_xy(b, t, {6.0, 1.5})) << "the notch is covered";
      }
    }
    // Float positions: the hexagon's corners are rounded to float.
    EXPECT_NEAR(area[0], 1.5 * std::sqrt(3.0), 1e-6);
    EXPECT_DOUBLE_EQ(area[1], 1.25);
    EXPECT_DOUBLE_EQ(area[2], 2.5);
    if (extra) {
      EXPECT_DOUBLE_EQ(area[3], 1.0);
      EXPECT_DOUBLE_EQ(area[4], 1.0);
    }
    // The hexagon's fan from corner 0: triangle k is (0, k + 1, k + 2).
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(b.vertices[3 * k].position, glm::vec3(hexagon[0]));
      EXPECT_EQ(b.vertices[3 * k + 1].position, glm::vec3(hexagon[k + 1]));
      EXPECT_EQ(b.vertices[3 * k + 2].position, glm::vec3(hexagon[k + 2]));
    }
  }
}
TEST(GeometryNormals, PolygonFastPathIsTheTriangulation) {
  // Random 5- to 12-gons on a tilted plane: convex ones (points on an ellipse
  // in angle order), concave ones (radii varying), and some with a repeated
  // or closing corner (with them the mesh takes the general path, without
  // them the in-place one). Each face's triangles must be those
  // triangulate_polygon gives with polygon_normal's normal, in face order, at
  // float positions relative to the origin.
  for (const bool repeats : {false, true}) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    PolygonMesh m;
    const glm::dvec3 ex = glm::normalize(glm::dvec3(1, 0.3, 0.2)),
                     ey = glm::normalize(glm::cross(glm::dvec3(0.1, 0.2, 1), ex));
    for (int f = 0; f < 400; ++f) {
      const int n = 5 + f % 8;
      P pts;
      for (int k = 0; k < n; ++k) {
        const double a = 2 * M_PI * (k + 0.4 * u(rng)) / n;
        const double r = f % 3 == 1 ? 0.3 + 0.7 * u(rng) : 1.0;
        pts.push_back(glm::dvec3(f, 2 * f, 0) + r * (std::cos(a) * ex + 0.6 * std::sin(a) * ey));
      }
      if (repeats && f % 11 == 5) pts[3] = pts[2];
      if (repeats && f % 13 == 7) pts.back() = pts.front();
      m.add_polygon(pts);
    }
    const glm::dvec3 origin(100, 200, 0);
    FlatVertexBuffer b;
    build_flat_vertex_buffer(m, origin, b);
    std::vector<std::uint32_t> faces;
    std::vector<glm::vec3> corners, normals;
    P pts;
    for (std::size_t f = 0; f < m.face_count(); ++f) {
      m.face_points(f, pts);
      const FaceNormal fn = polygon_normal(pts);
      std::vector<std::uint32_t> cut;
      triangulate_polygon(pts, fn.normal, cut);
      for (std::size_t k = 0; k < cut.size(); ++k) {
        if (k % 3 == 0) faces.push_back(static_cast<std::uint32_t>(f));
        corners.push_back(glm::vec3(pts[cut[k]] - origin));
        normals.push_back(glm::vec3(fn.normal));
      }
    }
    ASSERT_EQ(b.triangle_face, faces);
    ASSERT_EQ(b.vertices.size(), corners.size());
    for (std::size_t i = 0; i < corners.size(); ++i) {
      EXPECT_EQ(b.vertices[i].position, corners[i]) << "corner " << i;
      EXPECT_EQ(b.vertices[i].normal, normals[i]) << "corner " << i;
    }
  }
}
}  // namespace
}  // namespace geometry_normals_test
}  // namespace pv
