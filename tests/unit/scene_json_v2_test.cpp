// Scene version 2's lighting keys: read, validated with the key path, set by
// --set and written back by scene_to_json.
#include <gtest/gtest.h>

#include <string>

#include "base/input_error.hpp"
#include "io/scene_json.hpp"

namespace pv {
namespace scene_json_v2_test {
namespace {

const std::string kTri = R"({"polygons": [[[0,0,0],[1,0,0],[0,1,0]]]})";

Scene load(const std::string& text, std::vector<std::string> sets = {}) {
  std::vector<SceneOverride> ov;
  for (const auto& s : sets) ov.push_back(parse_override(s));
  return load_scene_json(text, "v2.json", ".", ov);
}

InputError error_of(const std::string& text, std::vector<std::string> sets = {}) {
  try {
    load(text, sets);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return InputError("", "", "");
}

std::string lights(const std::string& members) { return R"({"lights": [{}, {)" + members + "}]}"; }

TEST(SceneJsonV2, DefaultsAreVersionOnes) {
  const Scene s = load(R"({"version": 1, "lights": [{}], "objects": [)" + kTri + "]}");
  EXPECT_EQ(s.lights[0].type, LightType::Point);
  EXPECT_EQ(s.lights[0].attenuation, glm::dvec3(1, 0, 0));
  EXPECT_EQ(s.objects[0].material.emission, rgb(0.0));
  EXPECT_EQ(s.ambient, rgb(0.0));
  EXPECT_EQ(s.render.specular_model, SpecularModel::Phong);
  EXPECT_FALSE(s.render.shadows);
}

TEST(SceneJsonV2, ReadsEveryKey) {
  const Scene s = load(R"({"version": 2, "ambient": [0.1, 0.2, 0.3],
    "lights": [{"type": "spot", "position": [0, 0, 4], "direction": [0, 0, -1], "cutoff_deg": 20,
                "spot_exponent": 8, "attenuation": [1, 0.1, 0.01]},
               {"type": "directional", "direction": [1, -1, 0]}],
    "objects": [{"polygons": [[[0,0,0],[1,0,0],[0,1,0]]], "material": {"emission": 0.25}}],
    "render": {"specular_model": "blinn", "shadows": true}})");
  EXPECT_EQ(s.ambient, rgb(0.1, 0.2, 0.3));
  EXPECT_EQ(s.lights[0].type, LightType::Spot);
  EXPECT_EQ(s.lights[0].cutoff_deg, 20);
  EXPECT_EQ(s.lights[0].spot_exponent, 8);
  EXPECT_EQ(s.lights[0].attenuation, glm::dvec3(1, 0.1, 0.01));
  EXPECT_EQ(s.lights[1].type, LightType::Directional);
  EXPECT_EQ(s.lights[1].direction, glm::dvec3(1, -1, 0));
  EXPECT_EQ(s.objects[0].material.emission, rgb(0.25));
  EXPECT_EQ(s.render.specular_model, SpecularModel::Blinn);
  EXPECT_TRUE(s.render.shadows);
}

TEST(SceneJsonV2, ErrorsNameTheKeyPath) {
  struct Case {
    std::string text, key, message;
  };
  const Case cases[] = {
      {lights(R"("type": "spot", "direction": [0,0,-1], "cutoff_deg": 120)"), "lights[1].cutoff_deg",
       "must be in (0, 90], got 120"},
      {lights(R"("type": "spot", "direction": [0,0,-1], "cutoff_deg": 0)"), "lights[1].cutoff_deg", "got 0"},
      {lights(R"("type": "spot", "direction": [0,0,-1])"), "lights[1]", "needs \"cutoff_deg\""},
      {lights(R"("type": "directional")"), "lights[1]", "needs \"direction\""},
      {lights(R"("type": "spott")"), "lights[1].type", "did you mean 'spot'"},
      {lights(R"("type": 2)"), "lights[1].type", "expected a string"},
      {lights(R"("direction": [0, 0, 0])"), "lights[1].direction", "nonzero"},
      {lights(R"("spot_exponent": -1)"), "lights[1].spot_exponent", "must be >= 0, got -1"},
      {lights(R"("attenuation": [0, 0, 0])"), "lights[1].attenuation", "would divide by 0"},
      {lights(R"("attenuation": [1, -0.5, 0])"), "lights[1].attenuation[1]", "must be >= 0, got -0.5"},
      {lights(R"("attenuation": [1, 0])"), "lights[1].attenuation", "[k_c, k_l, k_q]"},
      {lights(R"("atenuation": [1, 0, 0])"), "lights[1].atenuation", "attenuation"},
      {R"({"objects": [{"polygons": [], "material": {"emission": -1}}]})", "objects[0].material.emission",
       ">= 0"},
      {R"({"ambient": [0, -2, 0]})", "ambient[1]", ">= 0"},
      {R"({"render": {"specular_model": "blin"}})", "render.specular_model", "did you mean 'blinn'"},
      {R"({"render": {"shadows": 1}})", "render.shadows", "true or false"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const InputError e = error_of(c.text);
    EXPECT_EQ(e.key_path, c.key) << e.what();
    EXPECT_NE(e.what_is_wrong.find(c.message), std::string::npos) << e.what();
  }
}

TEST(SceneJsonV2, SetReachesEveryNewKey) {
  const Scene s = load(
      R"({"lights": [{}], "objects": [)" + kTri + "]}",
      {"lights[0].type=\"spot\"", "lights[0].direction=[0,-1,0]", "lights[0].cutoff_deg=15",
       "lights[0].spot_exponent=3", "lights[0].attenuation=[0,1,0]", "objects[0].material.emission=[0.5,0,0]",
       "ambient=0.3", "render.specular_model=\"blinn\"", "render.shadows=true"});
  EXPECT_EQ(s.lights[0].type, LightType::Spot);
  EXPECT_EQ(s.lights[0].direction, glm::dvec3(0, -1, 0));
  EXPECT_EQ(s.lights[0].cutoff_deg, 15);
  EXPECT_EQ(s.lights[0].spot_exponent, 3);
  EXPECT_EQ(s.lights[0].attenuation, glm::dvec3(0, 1, 0));
  EXPECT_EQ(s.objects[0].material.emission, rgb(0.5, 0, 0));
  EXPECT_EQ(s.ambient, rgb(0.3));
  EXPECT_EQ(s.render.specular_model, SpecularModel::Blinn);
  EXPECT_TRUE(s.render.shadows);
  const InputError t = error_of(R"({"lights": [{}]})", {"lights[0].type=\"spot\""});
  EXPECT_EQ(t.key_path, "--set lights[0].type") << "the command line made it a spot light";
  EXPECT_NE(t.what_is_wrong.find("needs \"direction\""), std::string::npos) << t.what();
  const InputError e = error_of(R"({"lights": [{}]})", {"lights[0].cutoff_deg=91"});
  EXPECT_EQ(e.key_path, "--set lights[0].cutoff_deg");
  EXPECT_NE(e.what_is_wrong.find("must be in (0, 90], got 91"), std::string::npos) << e.what();
}

TEST(SceneJsonV2, SaveAndLoadKeepEveryNewKey) {
  const Scene s = load(R"({"ambient": [0.1, 0.2, 0.30000000000000004],
    "lights": [{"type": "spot", "position": [0, 0, 4], "direction": [0.1, 0, -1], "cutoff_deg": 12.5,
                "spot_exponent": 0.5, "attenuation": [0, 0.1, 1e-7]},
               {"type": "directional", "direction": [1, -1, 0]}, {"attenuation": [2, 0, 0]}],
    "objects": [{"polygons": [[[0,0,0],[1,0,0],[0,1,0]]], "material": {"emission": [0.2, 0, 1e-9]}}],
    "render": {"specular_model": "blinn", "shadows": true}})");
  const Scene r = load_scene_json(scene_to_json(s), "rt.json", ".");
  EXPECT_EQ(r.ambient, s.ambient);
  ASSERT_EQ(r.lights.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(r.lights[i].type, s.lights[i].type);
    if (s.lights[i].type != LightType::Point) {
      EXPECT_EQ(r.lights[i].direction, s.lights[i].direction);
    }
    if (s.lights[i].type != LightType::Directional) {
      EXPECT_EQ(r.lights[i].position, s.lights[i].position);
      EXPECT_EQ(r.lights[i].attenuation, s.lights[i].attenuation);
    }
  }
  EXPECT_EQ(r.lights[0].cutoff_deg, 12.5);
  EXPECT_EQ(r.lights[0].spot_exponent, 0.5);
  EXPECT_EQ(r.objects[0].material.emission, s.objects[0].material.emission);
  EXPECT_EQ(r.render.specular_model, SpecularModel::Blinn);
  EXPECT_TRUE(r.render.shadows);
}

}  // namespace
}  // namespace scene_json_v2_test
}  // namespace pv
