// scene_to_json: what it writes loads back to the same scene.
#include <gtest/gtest.h>

#include "io/scene_json.hpp"

namespace pv {
namespace scene_json_roundtrip_test {
namespace {

void expect_same(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.has_camera, b.has_camera);
  if (a.has_camera) {
    EXPECT_EQ(a.camera.eye, b.camera.eye);
    EXPECT_EQ(a.camera.target, b.camera.target);
    EXPECT_EQ(a.camera.up, b.camera.up);
    EXPECT_EQ(a.camera.fov_y_deg, b.camera.fov_y_deg);
    EXPECT_EQ(a.camera.near_plane, b.camera.near_plane);
    EXPECT_EQ(a.camera.far_plane, b.camera.far_plane);
  }
  EXPECT_EQ(a.background, b.background);
  ASSERT_EQ(a.lights.size(), b.lights.size());
  for (std::size_t i = 0; i < a.lights.size(); ++i) {
    EXPECT_EQ(a.lights[i].position, b.lights[i].position);
    EXPECT_EQ(a.lights[i].ambient, b.lights[i].ambient);
    EXPECT_EQ(a.lights[i].diffuse, b.lights[i].diffuse);
    EXPECT_EQ(a.lights[i].specular, b.lights[i].specular);
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const SceneObject &x = a.objects[i], &y = b.objects[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.mesh.positions, y.mesh.positions);  // bit-exact: 17 significant digits
    EXPECT_EQ(x.mesh.face_offsets, y.mesh.face_offsets);
    EXPECT_EQ(x.mesh.face_indices, y.mesh.face_indices);
    EXPECT_EQ(x.material.ambient, y.material.ambient);
    EXPECT_EQ(x.material.diffuse, y.material.diffuse);
    EXPECT_EQ(x.material.specular, y.material.specular);
    EXPECT_EQ(x.material.shininess, y.material.shininess);
    EXPECT_EQ(x.mesh_path, y.mesh_path);
  }
  EXPECT_EQ(a.render.two_sided, b.render.two_sided);
  EXPECT_EQ(a.render.show_normals, b.render.show_normals);
  EXPECT_EQ(a.render.normals_length, b.render.normals_length);
  EXPECT_EQ(a.render.shading, b.render.shading);
  EXPECT_EQ(a.render.msaa_samples, b.render.msaa_samples);
}

Scene reload(const Scene& s) { return load_scene_json(scene_to_json(s), "rt.json", "."); }

TEST(SceneRoundTrip, DefaultScene) { expect_same(default_scene(), reload(default_scene())); }

TEST(SceneRoundTrip, EveryKeyWithAwkwardNumbers) {
  const Scene s = load_scene_json(R"({
    "camera": {"eye": [0.1, 0.2, 0.30000000000000004], "target": [1e-300, 0, 0], "up": [0, 1, 0],
               "fov_y_deg": 33.3, "near": 0.001, "far": 1e6},
    "background": [0.7, 0.11, 0],
    "lights": [{"position": [1, 2, 3], "ambient": 0.05}, {"diffuse": [0, 0, 1]}],
    "objects": [{"name": "p", "polygons": [[[0,0,0],[1,0,0],[1,1,0],[0,1,0]], [[0,0,1],[1,0,1],[0,1,1]]],
                 "transform": {"scale": [-1, 2, 3], "rotate_deg": [10, 20, 30], "translate": [0.1, 0, 0]},
                 "material": {"ambient": 0, "diffuse": [0.1, 0.2, 0.3], "specular": 1.5, "shininess": 0}}],
    "render": {"two_sided": true, "normals": {"show": true, "length": 0.3}, "shading": "face", "msaa": 2}
  })",
                                  "a.json", ".");
  expect_same(s, reload(s));
}

TEST(SceneRoundTrip, NoCameraStaysAutoFramedAndNoLightsStaysDark) {
  const Scene s = load_scene_json(R"({"lights": []})", "a.json", ".");
  const Scene r = reload(s);
  EXPECT_FALSE(r.has_camera);
  EXPECT_TRUE(r.lights.empty());
}

}  // namespace
}  // namespace scene_json_roundtrip_test
}  // namespace pv
