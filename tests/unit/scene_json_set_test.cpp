// --set PATH=VALUE: each form, applied before validation, and each bad form.
#include <gtest/gtest.h>

#include "base/input_error.hpp"
#include "io/scene_json.hpp"

namespace pv {
namespace scene_json_set_test {
namespace {

const char* kScene = R"({
  "lights": [{"position": [1,2,3]}, {"position": [4,5,6]}],
  "objects": [{"name": "tri", "polygons": [[[0,0,0],[1,0,0],[0,1,0]]],
               "material": {"shininess": 8}}]
})";

Scene with(std::vector<std::string> sets, const std::string& text = kScene) {
  std::vector<SceneOverride> ov;
  for (const auto& s : sets) ov.push_back(parse_override(s));
  return load_scene_json(text, "s.json", ".", ov);
}

InputError error_of(std::vector<std::string> sets, const std::string& text = kScene) {
  try {
    with(sets, text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for --set " << sets.back();
  return InputError("", "", "");
}

TEST(SceneSet, ParseOverrideSplitsAtTheFirstEquals) {
  const SceneOverride o = parse_override("objects[0].name=\"a=b\"");
  EXPECT_EQ(o.path, "objects[0].name");
  EXPECT_EQ(o.value, "\"a=b\"");
  EXPECT_THROW(parse_override("objects[0].name"), InputError);
}

TEST(SceneSet, EachForm) {
  EXPECT_EQ(with({"objects[0].material.shininess=64"}).objects[0].material.shininess, 64);
  EXPECT_EQ(with({"lights[1].diffuse=[1,0,0]"}).lights[1].diffuse, rgb(1, 0, 0));
  EXPECT_EQ(with({"lights[1].diffuse=0.5"}).lights[1].diffuse, rgb(0.5));
  EXPECT_EQ(with({"lights[0].position[2]=9"}).lights[0].position, glm::dvec3(1, 2, 9));
  EXPECT_TRUE(with({"render.two_sided=true"}).render.two_sided);  // creates "render"
  const Scene n = with({"render.normals.show=true", "render.normals.length=0.5"});
  EXPECT_TRUE(n.render.show_normals);
  EXPECT_EQ(n.render.normals_length, 0.5);
  EXPECT_EQ(with({"objects[0].name=\"renamed\""}).objects[0].name, "renamed");
  EXPECT_EQ(with({"background=[0,0,1]"}).background, rgb(0, 0, 1));
  EXPECT_EQ(with({"lights=[]"}).lights.size(), 0u);
  EXPECT_EQ(
      with({"objects[0].polygons=[[[0,0,0],[2,0,0],[2,2,0],[0,2,0]]]"}).objects[0].mesh.positions.size(), 4u);
  EXPECT_EQ(with({"objects[0].transform.translate=[1,0,0]"}).objects[0].mesh.positions[0],
            glm::dvec3(1, 0, 0));
}

TEST(SceneSet, CameraEyeCreatesACameraWithDefaultsForTheRest) {
  const Scene s = with({"camera.eye=[0,0,9]"});
  const Camera c;
  EXPECT_TRUE(s.has_camera);
  EXPECT_EQ(s.camera.eye, glm::dvec3(0, 0, 9));
  EXPECT_EQ(s.camera.target, c.target);
  EXPECT_EQ(s.camera.up, c.up);
  EXPECT_EQ(s.camera.fov_y_deg, c.fov_y_deg);
}

TEST(SceneSet, LaterSetsWin) { EXPECT_EQ(with({"background=1", "background=0.25"}).background, rgb(0.25)); }

TEST(SceneSet, OnTheBuiltInScene) {
  const Scene d = default_scene();
  const Scene s = apply_overrides(
      d, {parse_override("objects[0].material.shininess=64"), parse_override("camera.fov_y_deg=30")});
  EXPECT_EQ(s.objects[0].material.shininess, 64);
  EXPECT_EQ(s.camera.fov_y_deg, 30);
  EXPECT_EQ(s.objects[0].mesh.positions, d.objects[0].mesh.positions);
  EXPECT_EQ(s.objects[0].mesh.face_indices, d.objects[0].mesh.face_indices);
  EXPECT_EQ(s.lights[0].position, d.lights[0].position);
  const InputError e = [&] {
    try {
      apply_overrides(d, {parse_override("objects[0].material.shininess=-1")});
    } catch (const InputError& x) {
      return x;
    }
    return InputError("x", "", "");
  }();
  EXPECT_EQ(std::string(e.what()),
            "<command line>: --set objects[0].material.shininess: must be >= 0, got -1");
}

struct BadSet {
  std::string set, key, message;
};

TEST(SceneSet, EachBadFormNamesTheSet) {
  const std::vector<BadSet> cases = {
      {"objects[0].name=bunny", "--set objects[0].name", "is not JSON"},
      {"render.two_sided=", "--set render.two_sided", "is not JSON"},
      {"objects[0].material.shininess=-3", "--set objects[0].material.shininess", "must be >= 0, got -3"},
      {"objects[0].material.shinyness=3", "--set objects[0].material.shinyness",
       "did you mean objects[0].material.shininess?"},
      {"ligths[0].diffuse=1", "--set ligths[0].diffuse", "did you mean lights?"},
      {"lights[2].diffuse=1", "--set lights[2].diffuse", "'lights' has 2 entries (valid: 0..1)"},
      {"objects[5].name=\"x\"", "--set objects[5].name", "has 1 entries (valid: 0..0)"},
      {"objects.name=\"x\"", "--set objects.name", "is a list: index it, e.g. objects[0]"},
      {"camera[0]=1", "--set camera[0]", "is an object, not a list"},
      {"background.red=1", "--set background.red", "has no key 'red'"},
      {"objects[x].name=1", "--set objects[x].name", "bad path at character 9"},
      {"=1", "--set ", "the path is empty"},
      {"render.msaa=3", "--set render.msaa", "got 3"},
      {"camera.eye=[0,0,0]", "--set camera.eye", "no view direction"},
      {"camera={\"near\": -1}", "--set camera.near", "must be > 0"},
      {"lights=[{},{},{},{},{},{},{},{},{}]", "--set lights", "at most 8"},
      {"objects[0].polygons=[[[0,0,0],[1,0,0]]]", "--set objects[0].polygons[0]", "at least 3 points"},
      {"background=1e999", "--set background", "not JSON"},
  };
  for (const BadSet& c : cases) {
    SCOPED_TRACE(c.set);
    const InputError e = error_of({c.set});
    EXPECT_EQ(e.file, "");
    EXPECT_EQ(e.key_path, c.key);
    EXPECT_NE(e.what_is_wrong.find(c.message), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("<command line>: --set ", 0), 0u) << e.what();
  }
}

TEST(SceneSet, ListMissingFromTheFileSaysToSetItWhole) {
  const InputError e = error_of({"lights[0].diffuse=1"}, "{}");
  EXPECT_NE(e.what_is_wrong.find("--set lights=[...]"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace scene_json_set_test
}  // namespace pv
