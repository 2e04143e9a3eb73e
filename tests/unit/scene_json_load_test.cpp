// Scene JSON v1: every key, the defaults, colours and the mesh-file scene.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "base/input_error.hpp"
#include "io/scene_json.hpp"
#include "scene/scene_limits.hpp"

namespace pv {
namespace scene_json_load_test {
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

// The defaults a file gets for every key it leaves out are the ones the scene
// table of docs/guide/scene-files.md documents: the table is read and each row's default compared
// with what the loader produced (not with the structs the loader also uses).
std::map<std::string, std::string> guide_defaults() {
  std::ifstream in(std::string(PV_ASSETS) + "/../docs/guide/scene-files.md");
  std::map<std::string, std::string> out;
  std::string line;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("## Keys", 0) == 0) in_table = true;
    else if (in_table && line.rfind("#", 0) == 0) break;
    if (!in_table || line.rfind("| `", 0) != 0) continue;
    for (std::size_t at; (at = line.find("\\|")) != std::string::npos;)
      line.replace(at, 2, "/");  // an escaped |
    std::vector<std::string> cells;
    std::stringstream row(line.substr(1));
    for (std::string c; std::getline(row, c, '|');) cells.push_back(c.substr(1, c.size() - 2));
    if (cells.size() < 3) continue;
    std::string key = cells[0], def = cells[2];
    std::erase(key, '`');
    std::erase(def, '`');
    out[key] = def;
  }
  return out;
}

// A table cell as numbers: "0.2" -> {0.2}, "[2,2,5]" -> {2, 2, 5}, "0.01 / 1000" -> {0.01, 1000}.
std::vector<double> numbers(std::string cell) {
  for (char& c : cell)
    if (c == '[' || c == ']' || c == ',' || c == '/') c = ' ';
  std::vector<double> v;
  std::stringstream in(cell);
  for (double x; in >> x;) v.push_back(x);
  return v;
}

void expect_colour(const std::map<std::string, std::string>& table, const std::string& key, const rgb& got) {
  ASSERT_TRUE(table.count(key)) << key << " missing from the guide's scene table";
  const std::vector<double> v = numbers(table.at(key));
  ASSERT_TRUE(v.size() == 1 || v.size() == 3) << key << ": " << table.at(key);
  EXPECT_EQ(got, v.size() == 1 ? rgb(v[0]) : rgb(v[0], v[1], v[2])) << key;
}

void expect_vec(const std::map<std::string, std::string>& table, const std::string& key,
                const glm::dvec3& got) {
  ASSERT_TRUE(table.count(key)) << key << " missing from the guide's scene table";
  const std::vector<double> v = numbers(table.at(key));
  ASSERT_EQ(v.size(), 3u) << key << ": " << table.at(key);
  EXPECT_EQ(got, glm::dvec3(v[0], v[1], v[2])) << key;
}

void expect_text(const std::map<std::string, std::string>& table, const std::string& key,
                 const std::string& got) {
  ASSERT_TRUE(table.count(key)) << key << " missing from the guide's scene table";
  std::string def = table.at(key);
  std::erase(def, '"');
  EXPECT_EQ(got, def) << key;
}

TEST(SceneJson, DefaultsAreTheGuideTable) {
  const auto t = guide_defaults();
  ASSERT_GT(t.size(), 20u) << "docs/guide/scene-files.md's scene table not found";
  const Scene s = load(R"({"camera": {}, "objects": [{"polygons": [[[0,0,0],[1,0,0],[0,1,0]]]}],
                           "lights": [{}]})");
  const auto number = [&](const std::string& key) {
    const std::vector<double> v = numbers(t.count(key) ? t.at(key) : "");
    EXPECT_EQ(v.size(), 1u) << key << " missing or not one number in the guide's scene table";
    return v.empty() ? -1.0 : v[0];
  };
  // version: what a saved scene declares.
  EXPECT_EQ(nlohmann::json::parse(scene_to_json(s, "."))["version"].get<double>(), number("version"));
  expect_vec(t, "camera.eye", s.camera.eye);
  expect_vec(t, "camera.target", s.camera.target);
  expect_vec(t, "camera.up", s.camera.up);
  EXPECT_EQ(s.camera.fov_y_deg, number("camera.fov_y_deg"));
  const std::vector<double> clip =
      numbers(t.count("camera.near / camera.far") ? t.at("camera.near / camera.far") : "");
  ASSERT_EQ(clip.size(), 2u) << "camera.near / camera.far row";
  EXPECT_EQ(s.camera.near_plane, clip[0]);
  EXPECT_EQ(s.camera.far_plane, clip[1]);
  expect_colour(t, "background", s.background);
  expect_vec(t, "lights[i].position", s.lights[0].position);
  expect_colour(t, "lights[i].ambient", s.lights[0].ambient);
  expect_colour(t, "lights[i].diffuse", s.lights[0].diffuse);
  expect_colour(t, "lights[i].specular", s.lights[0].specular);
  expect_text(t, "objects[i].name", s.objects[0].name == "object0" ? "object<i>" : s.objects[0].name);
  expect_colour(t, "objects[i].material.ambient", s.objects[0].material.ambient);
  expect_colour(t, "objects[i].material.diffuse", s.objects[0].material.diffuse);
  expect_colour(t, "objects[i].material.specular", s.objects[0].material.specular);
  EXPECT_EQ(s.objects[0].material.shininess, number("objects[i].material.shininess"));
  expect_text(t, "render.two_sided", s.render.two_sided ? "true" : "false");
  expect_text(t, "render.normals.show", s.render.show_normals ? "true" : "false");
  EXPECT_EQ(s.render.normals_length, number("render.normals.length"));
  expect_text(t, "render.shading",
              s.render.shading == ShadingFrequency::Fragment ? "fragment"
              : s.render.shading == ShadingFrequency::Vertex ? "vertex"
                                                             : "face");
  EXPECT_EQ(s.render.msaa_samples, number("render.msaa"));
  // Version 2's keys.
  expect_colour(t, "ambient", s.ambient);
  expect_text(t, "lights[i].type", s.lights[0].type == LightType::Point ? "point" : "not point");
  EXPECT_EQ(s.lights[0].spot_exponent, number("lights[i].spot_exponent"));
  expect_vec(t, "lights[i].attenuation", s.lights[0].attenuation);
  expect_colour(t, "objects[i].material.emission", s.objects[0].material.emission);
  expect_text(t, "render.specular_model",
              s.render.specular_model == SpecularModel::Phong ? "phong" : "blinn");
  expect_text(t, "render.shadows", s.render.shadows ? "true" : "false");
  EXPECT_FALSE(load(R"({"objects": []})").has_camera) << "no camera key: framed automatically";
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
}  // namespace scene_json_load_test
}  // namespace pv
