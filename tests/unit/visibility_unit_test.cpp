// The GL-free half of visibility: the reversed projection, depth resolution in
// world units, the coincident-face analysis and the reference's tie-break.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "geometry/uv_sphere.hpp"
#include "reference/reference_renderer.hpp"
#include "analysis/coincident_faces.hpp"
#include "analysis/depth_precision.hpp"

namespace pv {
namespace visibility_unit_test {
namespace {

Camera camera(double n, double f) {
  Camera c;
  c.near_plane = n;
  c.far_plane = f;
  c.fov_y_deg = 50;
  return c;
}

// Window depth of a point at view depth d straight ahead, through the matrix.
double matrix_depth(const Camera& c, DepthMapping m, double d) {
  const glm::dvec4 clip = projection_matrix(c, 1.5, m) * glm::dvec4(0.1, -0.2, -d, 1.0);
  const double ndc = clip.z / clip.w;
  return m == DepthMapping::Reversed ? ndc : 0.5 * ndc + 0.5;  // ZERO_TO_ONE vs NEGATIVE_ONE_TO_ONE
}

TEST(ReversedProjection, NearMapsToOneFarToZero) {
  const Camera c = camera(1e-3, 1e4);
  EXPECT_NEAR(matrix_depth(c, DepthMapping::Reversed, 1e-3), 1.0, 1e-12);
  EXPECT_NEAR(matrix_depth(c, DepthMapping::Reversed, 1e4), 0.0, 1e-12);
  EXPECT_NEAR(matrix_depth(c, DepthMapping::Classic, 1e-3), 0.0, 1e-12);
  EXPECT_NEAR(matrix_depth(c, DepthMapping::Classic, 1e4), 1.0, 1e-12);
  // In between: n (f - d) / (d (f - n)), by hand at d = 50.
  const double n = 1e-3, f = 1e4, d = 50;
  EXPECT_NEAR(matrix_depth(c, DepthMapping::Reversed, d), n * (f - d) / (d * (f - n)), 1e-15);
  EXPECT_NEAR(window_depth(c, DepthMapping::Reversed, d), n * (f - d) / (d * (f - n)), 1e-18);
  EXPECT_NEAR(window_depth(c, DepthMapping::Classic, d), matrix_depth(c, DepthMapping::Classic, d), 1e-12);
}

TEST(ReversedProjection, EqualsGlmZeroToOneWithNearAndFarSwapped) {
  const Camera c = camera(0.01, 1000);
  const glm::dmat4 glm_reversed = glm::perspectiveRH_ZO(glm::radians(50.0), 1.5, 1000.0, 0.01);
  const glm::dmat4 ours = projection_matrix(c, 1.5, DepthMapping::Reversed);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(ours[i][j], glm_reversed[i][j], 1e-12 * (1 + std::abs(ours[i][j])));
  // x and y as the classic matrix: the same pixels, only depth differs.
  const glm::dmat4 classic = projection_matrix(c, 1.5, DepthMapping::Classic);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(ours[i][0], classic[i][0]);
    EXPECT_EQ(ours[i][1], classic[i][1]);
    EXPECT_EQ(ours[i][3], classic[i][3]);
  }
}

TEST(DepthResolution, ThinGapAt24BitClassic) {
  // d^2 (f - n) / (n f (2^24 - 1)) with n = 0.01, f = 1e4, d = 50: about 0.0149.
  const Camera c = camera(0.01, 1e4);
  const double r = depth_resolution(c, {DepthFormat::Fixed24, DepthMapping::Classic}, 50);
  EXPECT_NEAR(r, 2500.0 * (1e4 - 0.01) / (0.01 * 1e4 * 16777215.0), 1e-12);
  EXPECT_GT(r, 0.005);  // quads 0.005 apart cannot be told apart
}

TEST(DepthResolution, ReversedFloatIsRelativeAndFine) {
  const Camera c = camera(1e-3, 1e4);
  for (double d : {1.0, 10.0, 100.0, 1e3, 1e4 * 0.99}) {
    const double w = 1e-3 * (1e4 - d) / (d * (1e4 - 1e-3));
    const double ulp = std::ldexp(1.0, std::ilogb(float(w)) - 23);  // float spacing at w
    const double by_hand = ulp * d * d * (1e4 - 1e-3) / (1e-3 * 1e4);
    const double r = depth_resolution(c, {DepthFormat::Float32, DepthMapping::Reversed}, d);
    EXPECT_NEAR(r, by_hand, 1e-9 * by_hand) << d;
    EXPECT_LT(r / d, 2.5e-7) << "float spacing is 2^-23 relative at most, far below the contract's 1e-5";
  }
  // Classic float near the far plane is no better than fixed point there.
  const double classic = depth_resolution(c, {DepthFormat::Float32, DepthMapping::Classic}, 1e3);
  EXPECT_GT(classic / 1e3, 1e-3);
}

TEST(DepthResolution, VisibleRangeClipsTheBoxToNearAndFar) {
  Camera c = camera(0.5, 8);
  c.eye = {0, 0, 5};
  Bounds b;
  b.add({-1, -1, -1});
  b.add({1, 1, 1});
  const auto [lo, hi] = visible_depth_range(c, b);
  EXPECT_DOUBLE_EQ(lo, 4.0);
  EXPECT_DOUBLE_EQ(hi, 6.0);
  c.far_plane = 5;
  EXPECT_DOUBLE_EQ(visible_depth_range(c, b).second, 5.0);
}

SceneObject polygon_object(const std::string& name, std::initializer_list<glm::dvec3> pts) {
  SceneObject o;
  o.name = name;
  const std::vector<glm::dvec3> p(pts);
  o.mesh.add_polygon(p);
  return o;
}

TEST(CoincidentFaces, FindsOverlapsAcrossObjectsAndWindings) {
  Scene s;
  s.objects.push_back(polygon_object("floor", {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}}));
  s.objects.push_back(
      polygon_object("decal", {{1.5, 1.5, 0}, {1.5, 3, 0}, {3, 3, 0}, {3, 1.5, 0}}));  // reversed
  const CoincidentFaces c = find_coincident_faces(s);
  ASSERT_TRUE(c.any());
  ASSERT_EQ(c.object_pairs.size(), 1u);
  EXPECT_EQ(c.object_pairs[0], std::make_pair(0u, 1u));
  EXPECT_EQ(describe_object_pairs(s, c), "objects 0 (floor) and 1 (decal)");
}

TEST(CoincidentFaces, NeighboursAndParallelPlanesAreNotCoincident) {
  Scene s;
  s.objects.push_back(polygon_object("a", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
  s.objects.push_back(polygon_object("b", {{1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}}));  // shares an edge
  s.objects.push_back(polygon_object("c", {{0, 0, 1e-6}, {1, 0, 1e-6}, {1, 1, 1e-6}}));    // 1e-6 above a
  s.objects.push_back(
      polygon_object("d", {{0, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}}));  // shares a's top edge
  EXPECT_FALSE(find_coincident_faces(s).any());
}

TEST(CoincidentFaces, DifferentTriangulationsFarFromTheOriginWithinOneObject) {
  const glm::dvec3 o{1e6, -1e6, 1e6};
  Scene s;
  SceneObject m;
  m.name = "tiles";
  const std::vector<glm::dvec3> quad{o, o + glm::dvec3(1, 0, 0.5), o + glm::dvec3(1, 1, 0.5),
                                     o + glm::dvec3(0, 1, 0)};
  const std::vector<glm::dvec3> tri{o + glm::dvec3(1, 0, 0.5), o + glm::dvec3(1, 1, 0.5),
                                    o + glm::dvec3(0, 1, 0)};
  m.mesh.add_polygon(quad);
  m.mesh.add_polygon(tri);
  s.objects.push_back(m);
  const CoincidentFaces c = find_coincident_faces(s);
  ASSERT_TRUE(c.any());
  EXPECT_EQ(c.examples[0].first, (FaceRef{0, 0}));
  EXPECT_EQ(c.examples[0].second, (FaceRef{0, 1}));
  EXPECT_EQ(describe_object_pairs(s, c), "object 0 (tiles) with itself");
}

// One object of 20k triangles: its coplanar neighbours share edges only, so
// nothing is coincident until one triangle is repeated (reversed): then exactly
// that pair, however many other triangles share a plane key.
TEST(CoincidentFaces, OneRepeatedTriangleInALargeMeshIsFound) {
  Scene s;
  SceneObject o;
  o.name = "sphere";
  o.mesh = uv_sphere_of_about(20000);
  s.objects.push_back(o);
  EXPECT_FALSE(find_coincident_faces(s).any());
  const std::vector<std::uint32_t> f(s.objects[0].mesh.face(100).begin(), s.objects[0].mesh.face(100).end());
  s.objects[0].mesh.add_face(std::vector<std::uint32_t>(f.rbegin(), f.rend()));
  const auto last = static_cast<std::uint32_t>(s.objects[0].mesh.face_count() - 1);
  const CoincidentFaces c = find_coincident_faces(s);
  EXPECT_EQ(c.pairs, 1u);
  ASSERT_EQ(c.examples.size(), 1u);
  EXPECT_EQ(c.examples[0], std::make_pair(FaceRef{0, 100}, FaceRef{0, last}));
}

// A unit square split along its diagonal from (0,0) to (1,1) into ABC and ACD,
// as a mesh's band quads are: B = (1,0) lies below the diagonal (y < x), D = (0,1)
// above it, so the diagonal separates the halves. Folding D across it to
// (0.9,0.2) (below, since 0.2 < 0.9) puts the second triangle inside the first.
Scene split_square(const glm::dvec3& d) {
  Scene s;
  SceneObject o;
  o.name = "square";
  const glm::dvec3 a{0, 0, 0}, b{1, 0, 0}, c{1, 1, 0};
  o.mesh.add_polygon(std::vector<glm::dvec3>{a, b, c});
  o.mesh.add_polygon(std::vector<glm::dvec3>{a, c, d});
  s.objects.push_back(o);
  return s;
}

TEST(CoincidentFaces, TheHalvesOfAQuadAreRuledOutWithoutPlaneRecords) {
  const CoincidentFaces c = find_coincident_faces(split_square({0, 1, 0}));
  EXPECT_FALSE(c.any());
  EXPECT_EQ(c.plane_records, 0u);  // one plane, two faces, but the shared edge separates them
}

TEST(CoincidentFaces, ATriangleFoldedOntoItsNeighbourOrRepeatedIsAPair) {
  const CoincidentFaces folded = find_coincident_faces(split_square({0.9, 0.2, 0}));
  EXPECT_EQ(folded.pairs, 1u);
  EXPECT_EQ(folded.plane_records, 2u);
  Scene repeated = split_square({0, 1, 0});
  repeated.objects[0].mesh.add_polygon(
      std::vector<glm::dvec3>{{1, 1, 0}, {1, 0, 0}, {0, 0, 0}});  // ABC reversed
  const CoincidentFaces r = find_coincident_faces(repeated);
  EXPECT_EQ(r.pairs, 1u);  // ABC with its reverse; ACD touches both only along AC
  EXPECT_EQ(r.examples.at(0), std::make_pair(FaceRef{0, 0}, FaceRef{0, 2}));
}

TEST(CoincidentFaces, CoplanarSquaresOfOneObjectOverlapOrNot) {
  Scene s;
  SceneObject o;
  o.name = "squares";
  o.mesh.add_polygon(std::vector<glm::dvec3>{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}});
  o.mesh.add_polygon(std::vector<glm::dvec3>{{3, 0, 0}, {5, 0, 0}, {5, 2, 0}, {3, 2, 0}});  // 1 apart
  s.objects.push_back(o);
  EXPECT_FALSE(find_coincident_faces(s).any());
  s.objects[0].mesh.add_polygon(
      std::vector<glm::dvec3>{{1, 1, 0}, {4, 1, 0}, {4, 3, 0}, {1, 3, 0}});  // over both
  const CoincidentFaces c = find_coincident_faces(s);
  ASSERT_TRUE(c.any());
  EXPECT_EQ(c.object_pairs, (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, 0}}));
  EXPECT_EQ(c.examples.front().first, (FaceRef{0, 0}));  // the lowest pair: faces 0 and 2
  EXPECT_EQ(c.examples.front().second, (FaceRef{0, 2}));
  EXPECT_EQ(c.examples.back().first, (FaceRef{0, 1}));  // and 1 with 2; 0 and 1 never
  EXPECT_EQ(c.examples.back().second, (FaceRef{0, 2}));
}

// Two triangulations of one tilted square: every ray through it hits object 0
// in the reference, whichever triangle's rounding is nearer.
TEST(CoincidentFaces, ReferenceGivesEveryTieToTheFirstObject) {
  Scene s;
  s.has_camera = true;
  s.camera.eye = {0.3, 0.2, 4};
  const glm::dvec3 a{-1, -1, -0.7}, b{1, -1, 0.4}, c{1, 1, 0.9}, d{-1, 1, -0.2};  // a + c = b + d: planar
  for (int k = 0; k < 2; ++k) {
    SceneObject o;
    o.name = k ? "second" : "first";
    if (k == 0) {
      o.mesh.add_polygon(std::vector{a, b, c});
      o.mesh.add_polygon(std::vector{a, c, d});
    } else {
      o.mesh.add_polygon(std::vector{b, c, d});
      o.mesh.add_polygon(std::vector{b, d, a});
    }
    s.objects.push_back(o);
  }
  const SceneRaycaster rc(s);
  int hits = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const auto h = rc.intersect(pixel_ray(s.camera, 64, 64, x + 0.5, y + 0.5));
      if (!h) continue;
      ++hits;
      ASSERT_EQ(h->object, 0u) << x << "," << y;
    }
  }
  EXPECT_GT(hits, 1000);
}

}  // namespace
}  // namespace visibility_unit_test
}  // namespace pv
