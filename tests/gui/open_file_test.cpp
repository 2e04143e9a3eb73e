// Opening a broken file from the viewer shows the message in the UI and keeps
// the current scene; opening a good one replaces it.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "gui_fixture.hpp"

namespace pv::test {
namespace open_file_test {
namespace {

TEST_F(GuiTest, BrokenFileShowsItsErrorAndKeepsTheScene) {
  const std::string bad = write_out_file("bad_shininess.json",
                                         "{\"objects\": [{\"polygons\": [[[0,0,0],[1,0,0],[0,1,0]]],\n"
                                         "  \"material\": {\"shininess\": -3}}]}\n");
  const std::size_t faces_before = scene_face_count(core_->scene());
  const std::array<int, 3> before = pixel(600, 420);
  EXPECT_FALSE(core_->open(bad));
  frame(-1, -1, false);
  const std::string& err = core_->ui().error;
  EXPECT_NE(err.find("bad_shininess.json"), std::string::npos) << err;
  EXPECT_NE(err.find("objects[0].material.shininess"), std::string::npos) << err;
  EXPECT_EQ(scene_face_count(core_->scene()), faces_before);
  EXPECT_EQ(core_->scene().objects[0].name, "quad");
  EXPECT_EQ(pixel(600, 420), before) << "the current scene must stay on screen";

  const std::string missing = (std::filesystem::path(PV_TEST_OUT) / "no_such_file.json").string();
  EXPECT_FALSE(core_->open(missing));
  EXPECT_NE(core_->ui().error.find("no_such_file.json"), std::string::npos) << core_->ui().error;
  EXPECT_EQ(core_->scene().objects[0].name, "quad");
}

TEST_F(GuiTest, GoodFileReplacesTheSceneAndClearsTheError) {
  EXPECT_FALSE(core_->open("/nonexistent/x.json"));
  ASSERT_FALSE(core_->ui().error.empty());
  EXPECT_TRUE(core_->open(std::string(PV_ASSETS) + "/scenes/chain.json"));
  frame(-1, -1, false);
  EXPECT_TRUE(core_->ui().error.empty()) << core_->ui().error;
  EXPECT_EQ(scene_face_count(core_->scene()), 3u);
  EXPECT_EQ(core_->scene().objects[0].name, "chain");
}

// Two opens without a frame between them: the first upload's analysis (on a
// helper thread) must be collected before its scene is freed. The sanitizer
// build turns a read of the freed scene into a failure.
TEST_F(GuiTest, OpeningTwiceWithoutAFrameBetween) {
  std::string obj;
  const int n = 120;  // an n x n grid of quads: the analysis outlives the second open
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) obj += "v " + std::to_string(x) + " " + std::to_string(y) + " 0\n";
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x + 1;
      obj += "f " + std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + n + 2) + " " +
             std::to_string(a + n + 1) + "\n";
    }
  const std::string grid = write_out_file("grid.obj", obj);
  EXPECT_TRUE(core_->open(grid));
  EXPECT_TRUE(core_->open(std::string(PV_ASSETS) + "/scenes/chain.json"));
  frame(-1, -1, false);
  EXPECT_EQ(scene_face_count(core_->scene()), 3u);
  EXPECT_EQ(core_->scene().objects[0].name, "chain");
}

}  // namespace
}  // namespace open_file_test
}  // namespace pv::test
