// The viewer draws with reverse-Z into a 32-bit float depth and resolves
// coincident faces like the reference: a click's probe names the face the image shows.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "gui_fixture.hpp"

namespace pv::test {
namespace visibility_gui_test {
namespace {

// Red square, then green fan over the same tilted plane z = 0.3 x + 0.2 y (other vertices).
std::string write_coincident_scene() {
  auto at = [](double x, double y) { return nlohmann::json::array({x, y, 0.3 * x + 0.2 * y}); };
  nlohmann::json green = nlohmann::json::array();
  const double ring[5][2] = {{-1.3, -0.7}, {0.9, -1.2}, {1.2, 0.8}, {-0.4, 1.3}, {-1.3, -0.7}};
  for (int k = 0; k < 4; ++k)
    green.push_back({at(0.13, -0.21), at(ring[k][0], ring[k][1]), at(ring[k + 1][0], ring[k + 1][1])});
  const nlohmann::json scene = {
      {"version", 1},
      {"camera",
       {{"eye", {0, 0, 3}}, {"target", {0, 0, 0}}, {"fov_y_deg", 60}, {"near", 0.01}, {"far", 100}}},
      {"lights", {{{"position", {1, 1, 3}}, {"ambient", 0.3}, {"diffuse", 1}, {"specular", 1}}}},
      {"objects",
       {{{"name", "red"},
         {"polygons", {{at(-1, -1), at(1, -1), at(1, 1), at(-1, 1)}}},
         {"material",
          {{"ambient", 0.1}, {"diffuse", {0.9, 0.1, 0.1}}, {"specular", 0.3}, {"shininess", 16}}}},
        {{"name", "green"},
         {"polygons", green},
         {"material",
          {{"ambient", 0.1}, {"diffuse", {0.1, 0.8, 0.2}}, {"specular", 0.3}, {"shininess", 16}}}}}}};
  return write_out_file("coincident_viewer.json", scene.dump());
}

TEST_F(GuiTest, CoincidentFacesShowTheFirstObjectAndTheProbeAgrees) {
  ASSERT_TRUE(core_->open(write_coincident_scene())) << core_->ui().error;
  frame(-1, -1, false);
  const RenderStats& st = core_->renderer().stats();
  EXPECT_EQ(st.depth.setup.format, DepthFormat::Float32);
  EXPECT_EQ(st.depth.setup.mapping, DepthMapping::Reversed);
  EXPECT_TRUE(st.effects.coincident_priority) << st.effects.coincident_reason;
  int checked = 0;
  for (int px : {560, 640, 720}) {
    for (int py : {300, 360, 420}) {
      const auto seen = pixel(px, py);  // before the probe's arrows cover it
      click(px + 0.5f, py + 0.5f);
      const auto& probe = core_->probe();
      ASSERT_TRUE(probe && probe->result.hit);
      EXPECT_EQ(probe->result.hit->object, 0u) << "the object listed first wins at " << px << "," << py;
      for (int c = 0; c < 3; ++c) EXPECT_LE(std::abs(seen[c] - int(probe->result.expected_rgb8[c])), 1);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 9);
}

}  // namespace
}  // namespace visibility_gui_test
}  // namespace pv::test
