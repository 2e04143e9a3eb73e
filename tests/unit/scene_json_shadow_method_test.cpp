// The shadow method's keys: render.shadow_method ("exact", "map", "auto") and
// render.shadow_map {size, pcf} are read, validated naming the key, set by --set
// and kept by saving; "auto" picks by the drawn triangle count.
#include <gtest/gtest.h>

#include <string>

#include "render_section.hpp"
#include "analysis/shadow_analysis.hpp"

namespace pv {
namespace scene_json_shadow_method_test {
namespace {

const std::string kBody = R"("objects": [{"polygons": [[[0,0,0],[1,0,0],[0,1,0]]]}])";

Scene load(const std::string& render, const std::vector<std::string>& sets = {}) {
  return test::load_render_section(kBody, "shadows.json", render, sets);
}

std::string error_of(const std::string& render, const std::vector<std::string>& sets = {}) {
  return test::render_section_error(kBody, "shadows.json", render, sets);
}

TEST(SceneJsonShadowMethod, DefaultsAreAutoA2048MapAndNoFilter) {
  const Scene s = load("");
  EXPECT_EQ(s.render.shadow_method, ShadowMethod::Auto);
  EXPECT_EQ(s.render.shadow_map_size, 2048);
  EXPECT_EQ(s.render.shadow_map_pcf, 1);
}

TEST(SceneJsonShadowMethod, ReadsEveryMethodSizeAndFilter) {
  EXPECT_EQ(load(R"({"shadow_method": "exact"})").render.shadow_method, ShadowMethod::Exact);
  EXPECT_EQ(load(R"({"shadow_method": "map"})").render.shadow_method, ShadowMethod::Map);
  EXPECT_EQ(load(R"({"shadow_method": "auto"})").render.shadow_method, ShadowMethod::Auto);
  for (int size : {256, 512, 1024, 2048, 4096, 8192})
    EXPECT_EQ(load(R"({"shadow_map": {"size": )" + std::to_string(size) + "}}").render.shadow_map_size, size);
  for (int pcf : {1, 3, 5})
    EXPECT_EQ(load(R"({"shadow_map": {"pcf": )" + std::to_string(pcf) + "}}").render.shadow_map_pcf, pcf);
}

TEST(SceneJsonShadowMethod, BadValuesNameTheKey) {
  const std::string typo = error_of(R"({"shadow_method": "mapp"})");
  EXPECT_NE(typo.find("render.shadow_method: expected"), std::string::npos) << typo;
  EXPECT_NE(typo.find("did you mean 'map'?"), std::string::npos) << typo;
  EXPECT_NE(error_of(R"({"shadow_method": 1})").find("render.shadow_method"), std::string::npos);
  for (const char* size : {"300", "128", "16384", "2048.5", "\"2048\""}) {
    const std::string e = error_of(std::string(R"({"shadow_map": {"size": )") + size + "}}");
    EXPECT_NE(e.find("render.shadow_map.size"), std::string::npos) << size << ": " << e;
  }
  EXPECT_NE(error_of(R"({"shadow_map": {"size": 300}})").find("power of two in [256, 8192]"),
            std::string::npos);
  for (const char* pcf : {"2", "0", "7", "true"}) {
    const std::string e = error_of(std::string(R"({"shadow_map": {"pcf": )") + pcf + "}}");
    EXPECT_NE(e.find("render.shadow_map.pcf"), std::string::npos) << pcf << ": " << e;
  }
  const std::string key = error_of(R"({"shadow_map": {"szie": 512}})");
  EXPECT_NE(key.find("render.shadow_map.szie: unknown key (did you mean 'size'?)"), std::string::npos) << key;
  EXPECT_NE(error_of(R"({"shadow_map": 512})").find("render.shadow_map"), std::string::npos);
}

TEST(SceneJsonShadowMethod, SetOverridesAndSavingKeepsThem) {
  const Scene s =
      load("", {"render.shadow_method=\"map\"", "render.shadow_map.size=512", "render.shadow_map.pcf=5"});
  EXPECT_EQ(s.render.shadow_method, ShadowMethod::Map);
  EXPECT_EQ(s.render.shadow_map_size, 512);
  EXPECT_EQ(s.render.shadow_map_pcf, 5);
  EXPECT_NE(error_of("", {"render.shadow_map.size=1000"}).find("render.shadow_map.size"), std::string::npos);
  const Scene back = load_scene_json(scene_to_json(s), "saved.json", ".", {});
  EXPECT_EQ(back.render.shadow_method, ShadowMethod::Map);
  EXPECT_EQ(back.render.shadow_map_size, 512);
  EXPECT_EQ(back.render.shadow_map_pcf, 5);
}

// docs/contract.md, Light casters and shadows: auto takes maps above the threshold or
// without a stencil; exact without a stencil skips the pass; skipped passes stay skipped.
TEST(ShadowMethodChoice, AutoPicksByTriangleCountAndStencil) {
  auto one = [](ShadowMethod m, std::size_t triangles, bool stencil) {
    std::vector<ShadowPassDecision> d{{true, "occluder"}, {false, "convex"}};
    choose_shadow_methods(d, m, triangles, stencil);
    EXPECT_FALSE(d[1].simulate);
    return d[0];
  };
  const ShadowPassDecision small = one(ShadowMethod::Auto, kAutoShadowMapTriangles, true);
  EXPECT_EQ(small.method, ShadowMethod::Exact);
  EXPECT_EQ(describe_shadow_method(small), "exact (auto: " + std::to_string(kAutoShadowMapTriangles) +
                                               " triangles <= " + std::to_string(kAutoShadowMapTriangles) +
                                               ")");
  const ShadowPassDecision large = one(ShadowMethod::Auto, kAutoShadowMapTriangles + 1, true);
  EXPECT_EQ(large.method, ShadowMethod::Map);
  EXPECT_EQ(describe_shadow_method(large), "map (auto: " + std::to_string(kAutoShadowMapTriangles + 1) +
                                               " triangles > " + std::to_string(kAutoShadowMapTriangles) +
                                               ")");
  EXPECT_EQ(one(ShadowMethod::Auto, 10, false).method, ShadowMethod::Map);
  EXPECT_EQ(one(ShadowMethod::Map, 10, true).method_reason, "asked for");
  EXPECT_EQ(one(ShadowMethod::Exact, 10000000, true).method, ShadowMethod::Exact);
  const ShadowPassDecision none = one(ShadowMethod::Exact, 10, false);
  EXPECT_FALSE(none.simulate);
  EXPECT_NE(none.reason.find("stencil"), std::string::npos);
}

}  // namespace
}  // namespace scene_json_shadow_method_test
}  // namespace pv
