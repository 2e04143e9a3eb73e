// The lecture's triangle construction against hand-computed values: the chain
// ABCD, CDEF, EFHG of the default scene and the cases where the method fails.
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "geometry/normal_explain.hpp"
#include "io/scene_json.hpp"

namespace pv {
namespace normal_explain_test {
namespace {

using P = std::vector<glm::dvec3>;
constexpr double kPi = 3.14159265358979323846;

void expect_vec(const glm::dvec3& got, const glm::dvec3& want, double tol, const char* what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], tol) << what << " component " << k;
}

// Hand derivation for the chain (assets/scenes/chain.json): every face has
// BA = (-2, 0, 0); BC = (0, 1, -dz) with dz = 0.8, 0, -0.8 for ABCD, CDEF, EFHG.
// n_x = a_y b_z - b_y a_z = 0;  n_y = b_x a_z - a_x b_z = 0 - (-2)(-dz) = -2 dz;
// n_z = a_x b_y - b_x a_y = -2. So BA x BC = (0, -2dz, -2), pointing away from
// the viewer; the winding (counter-clockwise seen from the viewer) agrees with BC x BA.
TEST(NormalExplain, LectureChainStepByStep) {
  const Scene scene = load_scene_file(std::string(PV_ASSETS) + "/scenes/chain.json");
  ASSERT_EQ(scene.objects.size(), 1u);
  const PolygonMesh& m = scene.objects[0].mesh;
  ASSERT_EQ(m.face_count(), 3u);
  const double dz[3] = {0.8, 0.0, -0.8};
  std::vector<glm::dvec3> pts;
  for (std::size_t f = 0; f < 3; ++f) {
    m.face_points(f, pts);
    const NormalExplanation e = explain_normal(pts);
    const double len = std::sqrt(4.0 * dz[f] * dz[f] + 4.0);  // 2.5612497, 2, 2.5612497
    expect_vec(e.ba, {-2, 0, 0}, 0, "ba");
    expect_vec(e.bc, {0, 1, -dz[f]}, 1e-15, "bc");
    expect_vec(e.p, {0 * -dz[f], 0 * 0, -2 * 1}, 1e-15, "p");  // a_y b_z, b_x a_z, a_x b_y
    expect_vec(e.q, {1 * 0, -2 * -dz[f], 0 * 0}, 1e-15, "q");  // b_y a_z, a_x b_z, b_x a_y
    expect_vec(e.ba_x_bc, {0, -2 * dz[f], -2}, 1e-15, "ba_x_bc");
    expect_vec(e.bc_x_ba, {0, 2 * dz[f], 2}, 1e-15, "bc_x_ba");
    EXPECT_NEAR(e.length, len, 1e-15);
    ASSERT_TRUE(e.triangle_defined && e.newell_defined);
    expect_vec(e.unit, {0, -2 * dz[f] / len, -2 / len}, 1e-15, "unit");
    expect_vec(e.newell, {0, 2 * dz[f] / len, 2 / len}, 1e-15, "newell");
    EXPECT_FALSE(e.agrees_with_winding);
    EXPECT_NEAR(e.angle_rad, 0.0, 1e-15);
    EXPECT_EQ(e.verdict, ExplainVerdict::Ok) << f;
  }
  m.face_points(2, pts);  // EFHG: q_y = a_x b_z = (-2)(0.8)
  const NormalExplanation e = explain_normal(pts);
  EXPECT_EQ(determinant_row(e, 1), "n_y = b_x a_z - a_x b_z = 0 - (-1.6) = 1.6");
  EXPECT_EQ(determinant_row(e, 2), "n_z = a_x b_y - b_x a_y = -2 - 0 = -2");
}

TEST(NormalExplain, CollinearStart) {
  // A, B, C on the x axis; the pentagon itself is the rectangle 2 x 1, normal +z.
  const P pts = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  const NormalExplanation e = explain_normal(pts);
  expect_vec(e.ba, {-1, 0, 0}, 0, "ba");
  expect_vec(e.bc, {1, 0, 0}, 0, "bc");
  expect_vec(e.ba_x_bc, {0, 0, 0}, 0, "ba_x_bc");
  EXPECT_EQ(e.length, 0.0);
  EXPECT_FALSE(e.triangle_defined);
  EXPECT_TRUE(e.newell_defined);
  expect_vec(e.newell, {0, 0, 1}, 1e-15, "newell");
  EXPECT_EQ(e.verdict, ExplainVerdict::Collinear);
  EXPECT_STREQ(explain_verdict_name(e.verdict), "collinear");
}

TEST(NormalExplain, ConcaveWithReflexB) {
  // The square (0,0)-(2,2) with a notch at (1,1), counter-clockwise, starting
  // at (2,2) so that B = (1,1) is the reflex vertex. Area 3, normal +z.
  const P pts = {{2, 2, 0}, {1, 1, 0}, {0, 2, 0}, {0, 0, 0}, {2, 0, 0}};
  const NormalExplanation e = explain_normal(pts);
  expect_vec(e.ba, {1, 1, 0}, 0, "ba");
  expect_vec(e.bc, {-1, 1, 0}, 0, "bc");
  expect_vec(e.ba_x_bc, {0, 0, 2}, 0, "ba_x_bc");  // a_x b_y - b_x a_y = 1 + 1
  expect_vec(e.newell, {0, 0, 1}, 1e-15, "newell");
  EXPECT_TRUE(e.agrees_with_winding);  // here the lecture's order happens to agree
  EXPECT_NEAR(e.angle_rad, kPi, 1e-15);
  EXPECT_EQ(e.verdict, ExplainVerdict::Reflex);
}

TEST(NormalExplain, NonPlanarQuad) {
  // D lifted by 0.5. Newell's vector area sum p_i x p_(i+1): (1,0,0)x(1,1,0) =
  // (0,0,1), (1,1,0)x(0,1,0.5) = (0.5,-0.5,1); total (0.5,-0.5,2), |.| = sqrt(4.5).
  const P pts = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.5}};
  const NormalExplanation e = explain_normal(pts);
  expect_vec(e.ba_x_bc, {0, 0, -1}, 0, "ba_x_bc");
  const double r = std::sqrt(4.5);
  expect_vec(e.newell, {0.5 / r, -0.5 / r, 2 / r}, 1e-15, "newell");
  EXPECT_NEAR(e.angle_rad, std::atan2(std::sqrt(0.5), 2.0), 1e-15);  // 0.3398 rad
  EXPECT_GT(e.non_planarity, 1e-5);
  EXPECT_EQ(e.verdict, ExplainVerdict::NonPlanar);
}

TEST(NormalExplain, DegeneratePolygon) {
  const P line = {{0, 0, 0}, {1, 0, 0}, {3, 0, 0}};
  EXPECT_EQ(explain_normal(line).verdict, ExplainVerdict::Degenerate);
  const P two = {{0, 0, 0}, {1, 1, 1}};
  const NormalExplanation t = explain_normal(two);
  EXPECT_EQ(t.verdict, ExplainVerdict::Degenerate);
  EXPECT_FALSE(t.triangle_defined);
  const P nan = {{0, 0, 0}, {1, 0, 0}, {0, std::nan(""), 0}};
  const NormalExplanation n = explain_normal(nan);
  EXPECT_EQ(n.verdict, ExplainVerdict::Degenerate);
  EXPECT_FALSE(n.triangle_defined);
  EXPECT_EQ(n.unit, glm::dvec3(0.0));
}

TEST(NormalExplain, HugeCoordinatesKeepAFiniteLength) {
  // Components of about 1e300 whose squares overflow a double.
  const P pts = {{0, 0, 0}, {3e150, 4e150, 0}, {3e150, 4e150, 1e150}};
  const NormalExplanation e = explain_normal(pts);
  // BA = (-3e150, -4e150, 0), BC = (0, 0, 1e150): BA x BC = (-4e300, 3e300, 0), |.| = 5e300.
  EXPECT_NEAR(e.length / 5e300, 1.0, 1e-15);
  ASSERT_TRUE(e.triangle_defined);
  expect_vec(e.unit, {-0.8, 0.6, 0}, 1e-15, "unit");
}

TEST(NormalExplain, ClosingPointIgnoredAndClockwiseTriangle) {
  // Clockwise seen from +z: the winding's normal is -z; BC x BA follows it.
  const P pts = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 0}};
  const NormalExplanation e = explain_normal(pts);
  EXPECT_EQ(e.points, 3u);
  // BA = (0,-1,0), BC = (1,-1,0): n_z = a_x b_y - b_x a_y = 0 - (1)(-1) = 1.
  expect_vec(e.ba_x_bc, {0, 0, 1}, 0, "ba_x_bc");
  expect_vec(e.newell, {0, 0, -1}, 0, "newell");
  EXPECT_FALSE(e.agrees_with_winding);
  EXPECT_EQ(e.verdict, ExplainVerdict::Ok);
}

}  // namespace
}  // namespace normal_explain_test
}  // namespace pv
