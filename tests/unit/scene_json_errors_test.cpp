// Malformed scenes: every error names the key path (or line:column) and the fault.
#include <gtest/gtest.h>

#include <string>

#include "base/input_error.hpp"
#include "io/scene_json.hpp"
#include "scene/scene_limits.hpp"

namespace pv {
namespace scene_json_errors_test {
namespace {

struct BadCase {
  const char* what;
  std::string text;
  std::string key;      // expected InputError::key_path
  std::string message;  // a substring of the message
  int line = 0;         // expected line, 0: not checked
  int column = 0;       // expected column, 0: not checked
};

InputError error_of(const std::string& text) {
  try {
    load_scene_json(text, "bad.json", ".");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text.substr(0, 200);
  return InputError("", "", "");
}

const std::string kTri = R"([[0,0,0],[1,0,0],[0,1,0]])";
std::string obj(const std::string& members) {
  return R"({"objects": [{"polygons": [)" + kTri + "]}, {" + members + "}]}";
}

std::vector<BadCase> bad_cases() {
  return {
      {"shininess < 0", obj(R"("polygons": [)" + kTri + R"(], "material": {"shininess": -3})"),
       "objects[1].material.shininess", "must be >= 0, got -3"},
      {"typo", obj(R"("polygons": [)" + kTri + R"(], "material": {"shinyness": 3})"),
       "objects[1].material.shinyness", "did you mean 'shininess'?"},
      {"top typo", R"({"lihgts": []})", "lihgts", "did you mean 'lights'?", 1, 2},
      {"unknown far", R"({"zzzzzzzz": 1})", "zzzzzzzz", "expected 'version', 'camera'"},
      {"wrong type", R"({"background": "grey"})", "background", "got a string \"grey\""},
      {"negative colour", R"({"lights": [{"diffuse": [1, -0.5, 1]}]})", "lights[0].diffuse[1]",
       "must be >= 0, got -0.5"},
      {"colour of 2", R"({"background": [1, 1]})", "background", "a list of 2"},
      {"bool as number", R"({"lights": [{"ambient": true}]})", "lights[0].ambient", "got true"},
      {"1e999", R"({"background":
   1e999})",
       "background", "not finite", 2, 0},
      {"NaN literal", R"({"background": NaN})", "", "syntax error", 1, 16},
      {"polygon of 2", obj(R"("polygons": [[[0,0,0],[1,0,0]]])"), "objects[1].polygons[0]",
       "at least 3 points, got 2"},
      {"point of 2", obj(R"("polygons": [[[0,0,0],[1,0],[0,1,0]]])"), "objects[1].polygons[0][1]",
       "3 numbers"},
      {"point string", obj(R"("polygons": [[[0,0,0],[1,"a",0],[0,1,0]]])"), "objects[1].polygons[0][1][1]",
       "expected a number"},
      {"polygons not list", obj(R"("polygons": 3)"), "objects[1].polygons", "list of polygons"},
      {"both kinds", obj(R"("polygons": [], "mesh": "a.obj")"), "objects[1]", "both"},
      {"neither kind", obj(R"("name": "x")"), "objects[1]", "needs 'polygons'"},
      {"eye == target", R"({"camera": {"eye": [1,1,1], "target": [1,1,1]}})", "camera.target",
       "no view direction"},
      {"up parallel", R"({"camera": {"eye": [0,0,5], "up": [0,0,2]}})", "camera.up", "parallel"},
      {"fov 180", R"({"camera": {"fov_y_deg": 180}})", "camera.fov_y_deg", "(0, 180)"},
      {"fov 0", R"({"camera": {"fov_y_deg": 0}})", "camera.fov_y_deg", "got 0"},
      {"near 0", R"({"camera": {"near": 0}})", "camera.near", "must be > 0, got 0"},
      {"far < near", R"({"camera": {"near": 2, "far": 1}})", "camera.far", "must be > camera.near"},
      {"lights object", R"({"lights": {"position": [0,0,0]}})", "lights", "list of lights"},
      {"too many lights", R"({"lights": [{},{},{},{},{},{},{},{},{}]})", "lights", "at most 8"},
      {"missing mesh", obj(R"("mesh": "no/such/file.obj")"), "objects[1].mesh", "not found"},
      {"mesh dir", obj(R"("mesh": "/tmp")"), "objects[1].mesh", "not a mesh file"},
      {"mesh dir obj", obj(R"("mesh": "/")"), "objects[1].mesh", "not a mesh file"},
      {"version 3", R"({"version": 3})", "version", "newer than this phongview reads (2)"},
      {"version 0.5", R"({"version": 0.5})", "version", "must be 1 or 2, got 0.5"},
      {"scale 0", obj(R"("polygons": [], "transform": {"scale": [1, 0, 1]})"),
       "objects[1].transform.scale[1]", "nonzero"},
      {"rotate of 2", obj(R"("polygons": [], "transform": {"rotate_deg": [1, 0]})"),
       "objects[1].transform.rotate_deg", "3 numbers"},
      {"shading", R"({"render": {"shading": "phong"}})", "render.shading", "'fragment'"},
      {"shading typo", R"({"render": {"shading": "vertx"}})", "render.shading", "did you mean 'vertex'"},
      {"msaa 3", R"({"render": {"msaa": 3}})", "render.msaa", "got 3"},
      {"normals length", R"({"render": {"normals": {"length": -1}}})", "render.normals.length", "> 0"},
      {"two_sided 1", R"({"render": {"two_sided": 1}})", "render.two_sided", "true or false"},
      {"name number", obj(R"("name": 5, "polygons": [])"), "objects[1].name", "expected a string"},
      {"duplicate key", "{\"background\": 1,\n \"background\": 2}", "background", "duplicate key", 2, 2},
      {"truncated", "{\"objects\": [\n{\"polygons\": [[", "", "unexpected end of input", 2, 0},
      {"empty", "", "", "unexpected end of input", 1, 1},
      {"garbage", std::string("\x00\xff\xfe{", 4), "", "a NUL byte in the scene text", 1, 1},
      {"top-level array", "[1, 2]", "", "must be a JSON object"},
      {"top-level number", "3", "", "must be a JSON object"},
      {"trailing text", "{} x", "", "syntax error", 1, 4},
      {"deep nesting", std::string(100000, '['), "", "deeper than the limit of 64"},
      {"long string", R"({"objects": [{"name": ")" + std::string(10 << 20, 'a') + "\"}]}", "objects[0].name",
       "longer than the limit"},
      {"bad utf8", "{\"objects\": [{\"name\": \"\xc3\x28\"}]}", "", "UTF-8"},
      {"object in objects", R"({"objects": {"name": "x"}})", "objects", "list of objects"},
      {"material list", obj(R"("polygons": [], "material": [1])"), "objects[1].material",
       "expected an object"},
      {"big polygon",
       obj(R"("polygons": [[)" +
           [] {
             std::string s;
             for (std::size_t i = 0; i <= kMaxPolygonVertices; ++i) s += i ? ",[0,0,0]" : "[0,0,0]";
             return s;
           }() +
           "]]"),
       "objects[1].polygons[0]", "exceeds the limit of 4096"},
  };
}

TEST(SceneJsonErrors, EachMalformedSceneNamesItsFault) {
  const auto cases = bad_cases();
  EXPECT_GE(cases.size(), 30u);
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    const InputError e = error_of(c.text);
    EXPECT_EQ(e.file, "bad.json");
    EXPECT_EQ(e.key_path, c.key);
    EXPECT_NE(e.what_is_wrong.find(c.message), std::string::npos) << e.what();
    if (c.line) {
      EXPECT_EQ(e.line, c.line) << e.what();
    }
    if (c.column) {
      EXPECT_EQ(e.column, c.column) << e.what();
    }
    const std::string w = e.what();
    EXPECT_EQ(w.find('\n'), std::string::npos) << "one line";
    EXPECT_LT(w.size(), 600u);
  }
}

TEST(SceneJsonErrors, ValidationErrorsCarryTheKeysLine) {
  const InputError e =
      error_of("{\n  \"objects\": [\n    {\"polygons\": [],\n     \"material\": {\"shininess\": -3}}]}");
  EXPECT_EQ(e.key_path, "objects[0].material.shininess");
  EXPECT_EQ(e.line, 4);
  EXPECT_EQ(e.column, 19);  // 5 spaces, "material": { is 13 bytes, then the quote of "shininess"
  EXPECT_EQ(std::string(e.what()), "bad.json:4:19: objects[0].material.shininess: must be >= 0, got -3");
}

TEST(SceneJsonErrors, FileLevelErrors) {
  try {
    load_scene_file("/no/such/scene.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, "/no/such/scene.json");
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
  }
  EXPECT_THROW(load_scene_file("/tmp"), InputError);  // unknown type, not a .json
  EXPECT_THROW(load_scene_file("scene.gltf"), InputError);
}

}  // namespace
}  // namespace scene_json_errors_test
}  // namespace pv
