// The view and term switches in the scene file: render.view, render.view_light
// and render.terms are read, validated naming the key, set by --set and kept
// by saving.
#include <gtest/gtest.h>

#include <string>

#include "render_section.hpp"

namespace pv {
namespace scene_json_view_test {
namespace {

const std::string kBody = R"("objects": [{"polygons": [[[0,0,0],[1,0,0],[0,1,0]]]}], "lights": [{}, {}])";

Scene load(const std::string& render, const std::vector<std::string>& sets = {}) {
  return test::load_render_section(kBody, "view.json", render, sets);
}

std::string error_of(const std::string& render, const std::vector<std::string>& sets = {}) {
  return test::render_section_error(kBody, "view.json", render, sets);
}

TEST(SceneJsonView, DefaultsShowTheLitImageWithEveryTerm) {
  const Scene s = load("");
  EXPECT_EQ(s.render.view, ViewMode::Lit);
  EXPECT_EQ(s.render.view_light, 0);
  EXPECT_TRUE(s.render.term_ambient && s.render.term_diffuse && s.render.term_specular);
}

TEST(SceneJsonView, ReadsEveryViewName) {
  const std::pair<const char*, ViewMode> names[] = {{"lit", ViewMode::Lit},
                                                    {"cos_nl", ViewMode::CosNL},
                                                    {"cos_vr", ViewMode::CosVR},
                                                    {"specular_factor", ViewMode::SpecularFactor},
                                                    {"saturation", ViewMode::Saturation}};
  for (const auto& [name, mode] : names)
    EXPECT_EQ(load(std::string(R"({"view": ")") + name + "\"}").render.view, mode) << name;
  const Scene s =
      load(R"({"view": "cos_vr", "view_light": 1, "terms": {"diffuse": false, "specular": false}})");
  EXPECT_EQ(s.render.view_light, 1);
  EXPECT_TRUE(s.render.term_ambient);
  EXPECT_FALSE(s.render.term_diffuse);
  EXPECT_FALSE(s.render.term_specular);
}

TEST(SceneJsonView, BadValuesNameTheKey) {
  const std::string typo = error_of(R"({"view": "cos_nv"})");
  EXPECT_NE(typo.find("render.view: expected"), std::string::npos) << typo;
  EXPECT_NE(typo.find("did you mean 'cos_nl'?"), std::string::npos) << typo;
  EXPECT_NE(error_of(R"({"view": 1})").find("render.view"), std::string::npos);
  const std::string light = error_of(R"({"view_light": 2})");
  EXPECT_NE(light.find("render.view_light: light 2 does not exist: the scene has 2 lights"),
            std::string::npos)
      << light;
  EXPECT_NE(error_of(R"({"view_light": 1.5})").find("render.view_light: must be a light's index"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"view_light": -1})").find("render.view_light"), std::string::npos);
  const std::string term = error_of(R"({"terms": {"specualr": false}})");
  EXPECT_NE(term.find("render.terms.specualr: unknown key (did you mean 'specular'?)"), std::string::npos)
      << term;
  EXPECT_NE(error_of(R"({"terms": {"ambient": 0}})").find("render.terms.ambient"), std::string::npos);
}

TEST(SceneJsonView, SetOverridesTheView) {
  const Scene s = load("", {"render.view=\"cos_nl\"", "render.terms.ambient=false", "render.view_light=1"});
  EXPECT_EQ(s.render.view, ViewMode::CosNL);
  EXPECT_FALSE(s.render.term_ambient);
  EXPECT_EQ(s.render.view_light, 1);
  EXPECT_NE(error_of("", {"render.view=\"bright\""}).find("render.view"), std::string::npos);
}

TEST(SceneJsonView, SavingKeepsTheViewAndTerms) {
  Scene s = load(R"({"view": "specular_factor", "view_light": 1, "terms": {"ambient": false}})");
  const std::string text = scene_to_json(s);
  EXPECT_NE(text.find("\"view\": \"specular_factor\""), std::string::npos) << text;
  const Scene back = load_scene_json(text, "saved.json", ".", {});
  EXPECT_EQ(back.render.view, ViewMode::SpecularFactor);
  EXPECT_EQ(back.render.view_light, 1);
  EXPECT_FALSE(back.render.term_ambient);
  EXPECT_TRUE(back.render.term_diffuse);
  s.render.view = ViewMode::Saturation;
  EXPECT_EQ(load_scene_json(scene_to_json(s), "saved.json", ".", {}).render.view, ViewMode::Saturation);
}

}  // namespace
}  // namespace scene_json_view_test
}  // namespace pv
