// The overlay keys render.normals.at_vertices and render.edges: defaults,
// reading, validation naming the key, --set, and the save round trip.
#include <gtest/gtest.h>

#include <string>

#include "base/input_error.hpp"
#include "io/scene_json.hpp"

namespace pv {
namespace scene_json_overlays_test {
namespace {

const std::string kObjects = R"("objects": [{"polygons": [[[0,0,0],[1,0,0],[1,1,0],[0,1,0]]]}])";

Scene load(const std::string& text, std::vector<std::string> sets = {}) {
  std::vector<SceneOverride> ov;
  for (const auto& s : sets) ov.push_back(parse_override(s));
  return load_scene_json(text, "overlays.json", ".", ov);
}

std::string error_of(const std::string& text, std::vector<std::string> sets = {}) {
  try {
    load(text, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for: " << text;
  return "";
}

TEST(SceneJsonOverlays, DefaultsAreOff) {
  const Scene s = load("{" + kObjects + "}");
  EXPECT_FALSE(s.render.normals_at_vertices);
  EXPECT_FALSE(s.render.show_edges);
  EXPECT_FALSE(s.render.edges_diagonals);
}

TEST(SceneJsonOverlays, ReadsTheKeys) {
  const Scene s = load("{" + kObjects +
                       R"(, "render": {"normals": {"show": true, "at_vertices": true},
                                        "edges": {"show": true, "diagonals": true}}})");
  EXPECT_TRUE(s.render.show_normals);
  EXPECT_TRUE(s.render.normals_at_vertices);
  EXPECT_TRUE(s.render.show_edges);
  EXPECT_TRUE(s.render.edges_diagonals);
}

TEST(SceneJsonOverlays, BadValuesNameTheKey) {
  EXPECT_NE(error_of("{" + kObjects + R"(, "render": {"edges": {"show": 1}}})").find("render.edges.show"),
            std::string::npos);
  EXPECT_NE(error_of("{" + kObjects + R"(, "render": {"edges": {"diagonal": true}}})")
                .find("render.edges.diagonal: unknown key (did you mean 'diagonals'?)"),
            std::string::npos)
      << error_of("{" + kObjects + R"(, "render": {"edges": {"diagonal": true}}})");
  EXPECT_NE(error_of("{" + kObjects + R"(, "render": {"normals": {"at_vertices": "yes"}}})")
                .find("render.normals.at_vertices"),
            std::string::npos);
  EXPECT_NE(error_of("{" + kObjects + R"(, "render": {"edges": true}})").find("render.edges"),
            std::string::npos);
}

TEST(SceneJsonOverlays, SetAndSaveRoundTrip) {
  const Scene s = load("{" + kObjects + "}", {"render.edges.show=true", "render.normals.at_vertices=true"});
  EXPECT_TRUE(s.render.show_edges);
  EXPECT_FALSE(s.render.edges_diagonals);
  EXPECT_TRUE(s.render.normals_at_vertices);
  const Scene back = load(scene_to_json(s));
  EXPECT_TRUE(back.render.show_edges);
  EXPECT_FALSE(back.render.edges_diagonals);
  EXPECT_TRUE(back.render.normals_at_vertices);
  Scene d = s;
  d.render.edges_diagonals = true;
  d.render.show_edges = false;
  const Scene back2 = load(scene_to_json(d));
  EXPECT_FALSE(back2.render.show_edges);
  EXPECT_TRUE(back2.render.edges_diagonals);
}

}  // namespace
}  // namespace scene_json_overlays_test
}  // namespace pv
