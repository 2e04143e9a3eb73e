// The File panel's browser: a folder's subfolders and openable files only,
// sorted, hidden entries left out, an unreadable folder reported; an entry
// chosen opens like the path field.
#include <filesystem>
#include <fstream>

#include "gui_fixture.hpp"
#include "ui/file_browser.hpp"

namespace pv::test {
namespace file_browser_test {
namespace {

namespace fs = std::filesystem;

fs::path make_folder() {
  const fs::path dir = fs::path(PV_TEST_OUT) / "browser";
  fs::remove_all(dir);
  fs::create_directories(dir / "sub");
  fs::create_directories(dir / ".git");
  for (const char* f :
       {"b.obj", "C.PLY", "a.json", "notes.txt", ".hidden.obj", "mesh.stl", "x.off", "y.objx"})
    std::ofstream(dir / f) << "x";
  return dir;
}

TEST(FileBrowser, ListsFoldersThenOpenableFilesSorted) {
  const fs::path dir = make_folder();
  std::string error;
  const std::vector<ui::BrowserEntry> e = ui::list_folder(dir.string(), error);
  EXPECT_TRUE(error.empty()) << error;
  std::vector<std::string> names;
  for (const auto& x : e) names.push_back(x.name + (x.folder ? "/" : ""));
  EXPECT_EQ(names,
            (std::vector<std::string>{"../", "sub/", "C.PLY", "a.json", "b.obj", "mesh.stl", "x.off"}));
}

TEST(FileBrowser, OpenableByExtensionInAnyCase) {
  EXPECT_TRUE(ui::openable_file("m.OBJ"));
  EXPECT_TRUE(ui::openable_file("dir.x/s.Json"));
  EXPECT_FALSE(ui::openable_file("m.obj.bak"));
  EXPECT_FALSE(ui::openable_file("obj"));
}

TEST(FileBrowser, AMissingFolderSaysWhy) {
  std::string error;
  const auto e = ui::list_folder((fs::path(PV_TEST_OUT) / "no_such_folder").string(), error);
  EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].name, "..");
}

TEST(FileBrowser, RootHasNoParent) {
  std::string error;
  const auto e = ui::list_folder("/", error);
  for (const auto& x : e) EXPECT_NE(x.name, "..");
}

}  // namespace
}  // namespace file_browser_test
}  // namespace pv::test
