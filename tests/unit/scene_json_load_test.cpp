// Scene JSON v1: every key, the defaults, colours and the mesh-file scene.
#include <gtest/gtest.h>

#include "scene/input_error.hpp"
#include "scene/scene_json.hpp"
#include "scene/scene_limits.hpp"

namespace pv {
namespace {

Scene load(const std::string& text) { return load_scene_json(text, "t.json", "."); }

TEST(SceneJson, EveryKeyOfTheFormat) {
  const Scene s = load(R"({
    "version": 1,
    "camera": {"eye": [1,2,3], "target": [0,1,0], "up": [0,0,1], "fov_y_deg": 60,
               "near": 0.5, "far": 50},
    "background": [0.3, 0.2, 0.1],
    "lights": [{"position": [4,5,6], "ambient": 0.3, "diffuse": [1,0.5,0.25], "specular": 2}],
    "objects": [{"name": "quad", "polygons": [[[0,0,0],[1,0,0],[1,1,0],[0,1,0]]],
                 "transform": {"translate": [0,0,0], "rotate_deg": [0,0,0], "scale": 1},
                 "material": {"ambient": [0.1,0.2,0.3], "diffuse": 0.7, "specular": [0,0,1],
                              "shininess": 8}}],
    "render": {"two_sided": true, "normals": {"show": true, "length": 0.25},
               "shading": "vertex", "msaa": 4}
  })");
  EXPECT_TRUE(s.has_camera);
  EXPECT_EQ(s.camera.eye, glm::dvec3(1, 2, 3));
  EXPECT_EQ(s.camera.target, glm::dvec3(0, 1, 0));
  EXPECT_EQ(s.camera.up, glm::dvec3(0, 0, 1));
  EXPECT_EQ(s.camera.fov_y_deg, 60);
  EXPECT_EQ(s.camera.near_plane, 0.5);
  EXPECT_EQ(s.camera.far_plane, 50);
  EXPECT_EQ(s.background, rgb(0.3, 0.2, 0.1));
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].position, glm::dvec3(4, 5, 6));
  EXPECT_EQ(s.lights[0].ambient, rgb(0.3));
  EXPECT_EQ(s.lights[0].diffuse, rgb(1, 0.5, 0.25));
  EXPECT_EQ(s.lights[0].specular, rgb(2));  // above 1 is allowed (saturates at output)
  ASSERT_EQ(s.objects.size(), 1u);
  const SceneObject& o = s.objects[0];
  EXPECT_EQ(o.name, "quad");
  EXPECT_EQ(o.mesh.face_count(), 1u);
  EXPECT_EQ(o.mesh.positions.size(), 4u);
  EXPECT_EQ(o.mesh.positions[2], glm::dvec3(1, 1, 0));
  EXPECT_EQ(o.material.ambient, rgb(0.1, 0.2, 0.3));
  EXPECT_EQ(o.material.diffuse, rgb(0.7));
  EXPECT_EQ(o.material.specular, rgb(0, 0, 1));
  EXPECT_EQ(o.material.shininess, 8);
  EXPECT_TRUE(o.mesh_path.empty());
  EXPECT_TRUE(s.render.two_sided);
  EXPECT_TRUE(s.render.show_normals);
  EXPECT_EQ(s.render.normals_length, 0.25);
  EXPECT_EQ(s.render.shading, ShadingFrequency::Vertex);
  EXPECT_EQ(s.render.msaa_samples, 4);
  EXPECT_EQ(s.file, "t.json");
}

TEST(SceneJson, DefaultsAreTheStructsDefaults) {
  const Scene s = load(R"({"objects": [{"polygons": [[[0,0,0],[1,0,0],[0,1,0]]]}],
                           "lights": [{}]})");
  const PhongMaterial m;
  const PhongLight l;
  const RenderSettings r;
  EXPECT_FALSE(s.has_camera);
  EXPECT_EQ(s.background, rgb(0.1));
  EXPECT_EQ(s.objects[0].name, "object0");
  EXPECT_EQ(s.objects[0].material.ambient, m.ambient);
  EXPECT_EQ(s.objects[0].material.diffuse, m.diffuse);
  EXPECT_EQ(s.objects[0].material.specular, m.specular);
  EXPECT_EQ(s.objects[0].material.shininess, m.shininess);
  EXPECT_EQ(s.lights[0].position, l.position);
  EXPECT_EQ(s.lights[0].ambient, l.ambient);
  EXPECT_EQ(s.lights[0].diffuse, l.diffuse);
  EXPECT_EQ(s.lights[0].specular, l.specular);
  EXPECT_EQ(s.render.two_sided, r.two_sided);
  EXPECT_EQ(s.render.show_normals, r.show_normals);
  EXPECT_EQ(s.render.normals_length, r.normals_length);
  EXPECT_EQ(s.render.shading, ShadingFrequency::Fragment);
  EXPECT_EQ(s.render.msaa_samples, 0);
}

TEST(SceneJson, PartialCameraTakesCameraDefaults) {
  const Scene s = load(R"({"camera": {"fov_y_deg": 30}})");
  const Camera c;
  EXPECT_TRUE(s.has_camera);
  EXPECT_EQ(s.camera.fov_y_deg, 30);
  EXPECT_EQ(s.camera.eye, c.eye);
  EXPECT_EQ(s.camera.target, c.target);
  EXPECT_EQ(s.camera.near_plane, c.near_plane);
}

TEST(SceneJson, EmptySceneIsValid) {
  const Scene s = load("{}");
  EXPECT_TRUE(s.objects.empty());
  ASSERT_EQ(s.lights.size(), 1u);  // omitted lights: one default light
  EXPECT_EQ(load(R"({"objects": [], "lights": []})").lights.size(), 0u);
}

TEST(SceneJson, OmittedLightsPlaceOneAboveRightFrontOfTheFramedBox) {
  // Unit square at z = 0 centred on (0.5, 0.5, 0): the framing camera looks
  // down -Z, so above = +y, right = +x, front = +z of the centre.
  const Scene s = load(R"({"objects": [{"polygons": [[[0,0,0],[1,0,0],[1,1,0],[0,1,0]]]}]})");
  ASSERT_EQ(s.lights.size(), 1u);
  const glm::dvec3 p = s.lights[0].position;
  EXPECT_GT(p.x, 1.0);
  EXPECT_GT(p.y, 1.0);
  EXPECT_GT(p.z, 0.0);
  EXPECT_EQ(s.lights[0].diffuse, PhongLight{}.diffuse);
}

TEST(SceneJson, ColoursAsGreyOrTriple) {
  const Scene s = load(R"({"background": 0.5, "lights": [{"diffuse": [0, 0.25, 3]}]})");
  EXPECT_EQ(s.background, rgb(0.5));
  EXPECT_EQ(s.lights[0].diffuse, rgb(0, 0.25, 3));
  EXPECT_EQ(load(R"({"background": 0})").background, rgb(0.0));
}

TEST(SceneJson, IntegersAndShadingNames) {
  EXPECT_EQ(load(R"({"render": {"shading": "face"}})").render.shading, ShadingFrequency::Face);
  EXPECT_EQ(load(R"({"render": {"shading": "fragment"}})").render.shading, ShadingFrequency::Fragment);
  EXPECT_EQ(load(R"({"render": {"msaa": 8}})").render.msaa_samples, 8);
  EXPECT_EQ(load(R"({"render": {"msaa": 1}})").render.msaa_samples, 1);
}

TEST(SceneJson, TwoObjectsMixAndKeepOrder) {
  const Scene s = load(R"({"objects": [
      {"name": "a", "polygons": [[[0,0,0],[1,0,0],[0,1,0]], [[0,0,1],[1,0,1],[1,1,1],[0,1,1]]]},
      {"name": "b", "polygons": [[[5,5,5],[6,5,5],[5,6,5]]]}]})");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].mesh.face_count(), 2u);
  EXPECT_EQ(s.objects[0].mesh.face(1).size(), 4u);
  EXPECT_EQ(s.objects[1].name, "b");
  EXPECT_EQ(scene_face_count(s), 3u);
}

TEST(SceneJson, MaxLightsAccepted) {
  std::string lights = "[";
  for (std::size_t i = 0; i < kMaxLights; ++i) lights += i ? ",{}" : "{}";
  EXPECT_EQ(load(R"({"lights": )" + lights + "]}").lights.size(), kMaxLights);
}

}  // namespace
}  // namespace pv
