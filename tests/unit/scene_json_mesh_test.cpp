// Scenes with mesh files: paths relative to the scene, transforms, mesh files as scenes.
#include <gtest/gtest.h>

#include <filesystem>

#include "geometry/face_normals.hpp"
#include "base/input_error.hpp"
#include "io/scene_json.hpp"

namespace pv {
namespace scene_json_mesh_test {
namespace {

const std::string kScenes = std::string(PV_TEST_DATA) + "/scenes";

TEST(SceneMesh, MeshPathRelativeToTheSceneWithMirroringTransform) {
  const Scene s = load_scene_file(kScenes + "/mixed.json");
  ASSERT_EQ(s.objects.size(), 2u);
  const SceneObject& o = s.objects[1];
  EXPECT_EQ(o.mesh_path, "meshes/quad.obj");
  EXPECT_EQ(o.transform.scale, glm::dvec3(-2, 1, 1));
  ASSERT_EQ(o.mesh.face_count(), 1u);
  // (1,1,0) -> (-2,1,0) + (3,0,0) = (1,1,0).
  EXPECT_EQ(o.mesh.positions[2], glm::dvec3(1, 1, 0));
  // diag(-2,1,1)^-T (0,0,1) = (0,0,1): the mirrored quad still faces +z.
  std::vector<glm::dvec3> pts;
  o.mesh.face_points(0, pts);
  const glm::dvec3 n = polygon_normal(pts).normal;
  EXPECT_NEAR(n.z, 1, 1e-15);
}

TEST(SceneMesh, MeshFileAsAScene) {
  const Scene s = load_scene_file(kScenes + "/meshes/quad.obj");
  EXPECT_FALSE(s.has_camera);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].name, "quad");
  EXPECT_EQ(s.objects[0].material.diffuse, PhongMaterial{}.diffuse);
  ASSERT_EQ(s.lights.size(), 1u);
  // Above-right-front of the quad's centre (0.5, 0.5, 0) as the framing camera sees it.
  EXPECT_GT(s.lights[0].position.x, 0.5);
  EXPECT_GT(s.lights[0].position.y, 0.5);
  EXPECT_GT(s.lights[0].position.z, 0.0);
}

TEST(SceneMesh, SetOnAMeshFileScene) {
  const Scene s = load_scene_file(
      kScenes + "/meshes/quad.obj",
      {parse_override("lights[0].diffuse=[1,0,0]"), parse_override("objects[0].material.shininess=2")});
  EXPECT_EQ(s.lights[0].diffuse, rgb(1, 0, 0));
  EXPECT_EQ(s.objects[0].material.shininess, 2);
  EXPECT_EQ(s.objects[0].mesh.face_count(), 1u);
}

TEST(SceneMesh, RoundTripKeepsMeshPathAndTransform) {
  const Scene s = load_scene_file(kScenes + "/mixed.json");
  const Scene r = load_scene_json(scene_to_json(s), "rt.json", kScenes);
  ASSERT_EQ(r.objects.size(), 2u);
  EXPECT_EQ(r.objects[1].mesh_path, "meshes/quad.obj");
  EXPECT_EQ(r.objects[1].transform.scale, s.objects[1].transform.scale);
  EXPECT_EQ(r.objects[1].mesh.positions, s.objects[1].mesh.positions);
  EXPECT_EQ(r.objects[1].mesh.face_indices, s.objects[1].mesh.face_indices);
}

TEST(SceneMesh, SaveAsElsewhereRewritesMeshPaths) {
  const Scene s = load_scene_file(kScenes + "/mixed.json");
  const std::string text = scene_to_json(s, kScenes + "/meshes");
  const Scene r = load_scene_json(text, "moved.json", kScenes + "/meshes");
  EXPECT_EQ(r.objects[1].mesh_path, "quad.obj");
  EXPECT_EQ(r.objects[1].mesh.positions, s.objects[1].mesh.positions);
}

TEST(SceneMesh, MissingMeshNamesTheKey) {
  try {
    load_scene_json(R"({"objects": [{"mesh": "meshes/none.obj"}]})", "s.json", kScenes);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key_path, "objects[0].mesh");
    EXPECT_NE(e.what_is_wrong.find("not found"), std::string::npos);
  }
  try {
    load_scene_json(R"({"objects": [{"mesh": "meshes"}]})", "s.json", kScenes);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key_path, "objects[0].mesh");
  }
}

}  // namespace
}  // namespace scene_json_mesh_test
}  // namespace pv
