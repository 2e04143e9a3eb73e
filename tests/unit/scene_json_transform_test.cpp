// Object transforms: order, exact right angles, and normals under mirroring,
// against normals derived by hand with the inverse transpose.
#include <gtest/gtest.h>

#include <vector>

#include "geometry/face_normals.hpp"
#include "io/scene_json.hpp"
#include "scene/scene_transform.hpp"

namespace pv {
namespace scene_json_transform_test {
namespace {

Scene load(const std::string& text) { return load_scene_json(text, "t.json", "."); }

Scene one_polygon(const std::string& points, const std::string& transform) {
  return load(R"({"objects": [{"polygons": [)" + points + R"(], "transform": )" + transform + "}]}");
}

glm::dvec3 normal_of(const Scene& s, std::size_t face = 0) {
  std::vector<glm::dvec3> pts;
  s.objects[0].mesh.face_points(face, pts);
  return polygon_normal(pts).normal;
}

void expect_vec(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-15) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

const std::string kTriXY = "[[0,0,0],[1,0,0],[0,1,0]]";  // normal +z

TEST(SceneTransform, ScaleThenRotateXThenZThenTranslate) {
  // (1,0,0): scale 2 -> (2,0,0); X by 90 keeps it; Z by 90 -> (0,2,0); + (10,0,0).
  // (0,1,0): -> (0,2,0); X by 90 -> (0,0,2); Z keeps it -> (10,0,2).
  const Scene s = one_polygon(kTriXY, R"({"scale": 2, "rotate_deg": [90, 0, 90], "translate": [10, 0, 0]})");
  const auto& p = s.objects[0].mesh.positions;
  EXPECT_EQ(p[0], glm::dvec3(10, 0, 0));  // right angles are exact
  EXPECT_EQ(p[1], glm::dvec3(10, 2, 0));
  EXPECT_EQ(p[2], glm::dvec3(10, 0, 2));
  EXPECT_EQ(s.objects[0].transform.scale, glm::dvec3(2));
  EXPECT_EQ(s.objects[0].transform.rotate_deg, glm::dvec3(90, 0, 90));
}

TEST(SceneTransform, RotationAboutYByAnArbitraryAngle) {
  // R_y(30) maps (1,0,0) to (cos 30, 0, -sin 30).
  const Scene s = one_polygon(kTriXY, R"({"rotate_deg": [0, 30, 0]})");
  expect_vec(s.objects[0].mesh.positions[1], {std::sqrt(3.0) / 2, 0, -0.5});
}

TEST(SceneTransform, MirrorInXReversesWindingSoTheNormalStaysOutward) {
  // M = diag(-1,1,1); the normal transforms by M^-T = diag(-1,1,1): (0,0,1) -> (0,0,1).
  // Kept in order the mirrored triangle (0,0,0),(-1,0,0),(0,1,0) would have
  // (-1,0,0) x (0,1,0) = (0,0,-1): the loader must reverse it.
  const Scene s = one_polygon(kTriXY, R"({"scale": [-1, 1, 1]})");
  expect_vec(normal_of(s), {0, 0, 1});
  const auto& p = s.objects[0].mesh.positions;  // reversed: (0,1,0), (-1,0,0), (0,0,0)
  EXPECT_EQ(p[0], glm::dvec3(0, 1, 0));
  EXPECT_EQ(p[1], glm::dvec3(-1, 0, 0));
  EXPECT_EQ(p[2], glm::dvec3(0, 0, 0));
}

TEST(SceneTransform, MirrorInZKeepsAnUpFacingNormalUp) {
  // (0,0,0),(0,0,1),(1,0,0): (0,0,1) x (1,0,0) = (0,1,0). diag(1,1,-1)^-T (0,1,0) = (0,1,0).
  const Scene s = one_polygon("[[0,0,0],[0,0,1],[1,0,0]]", R"({"scale": [1, 1, -1]})");
  expect_vec(normal_of(s), {0, 1, 0});
}

TEST(SceneTransform, TwoNegativeScalesKeepTheWinding) {
  // diag(-1,-1,1) is a rotation by 180 about z: (0,0,1) stays, no reversal.
  const Scene s = one_polygon(kTriXY, R"({"scale": [-1, -1, 1]})");
  expect_vec(normal_of(s), {0, 0, 1});
  EXPECT_EQ(s.objects[0].mesh.face(0)[0], 0u);
}

TEST(SceneTransform, NonUniformScaleTransformsTheNormalByTheInverseTranspose) {
  // (1,0,0),(0,1,0),(0,0,1) has normal (1,1,1)/sqrt3; diag(2,1,1)^-T (1,1,1) =
  // (0.5,1,1) -> (1,2,2)/3, not the naively scaled (2,1,1)/sqrt6.
  const Scene s = one_polygon("[[1,0,0],[0,1,0],[0,0,1]]", R"({"scale": [2, 1, 1]})");
  expect_vec(normal_of(s), {1.0 / 3, 2.0 / 3, 2.0 / 3}, 1e-15);
}

TEST(SceneTransform, NegativeUniformScaleOnAClosedBoxKeepsNormalsOutward) {
  // A quad facing +x at x = 1 (outward for a unit box); scale -2 maps it to
  // x = -2, where outward is -x: M^-T (1,0,0) = (-1/2,0,0) -> (-1,0,0).
  const Scene s = one_polygon("[[1,0,0],[1,1,0],[1,1,1],[1,0,1]]", R"({"scale": -2})");
  expect_vec(normal_of(s), {-1, 0, 0});
  EXPECT_EQ(s.objects[0].mesh.positions[1], glm::dvec3(-2, -2, -2));  // (1,1,1), second once reversed
}

TEST(SceneTransform, IdentityIsNoOp) {
  EXPECT_TRUE(is_identity(Transform{}));
  const Scene s = one_polygon(kTriXY, "{}");
  EXPECT_EQ(s.objects[0].mesh.positions[1], glm::dvec3(1, 0, 0));
}

}  // namespace
}  // namespace scene_json_transform_test
}  // namespace pv
