// Replays the fuzzers' seed corpora and past findings (tests/fuzz/) in the
// unit suite: each input loads or fails with InputError, nothing else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/input_error.hpp"
#include "io/mesh_import.hpp"
#include "io/scene_json.hpp"

namespace pv {
namespace scene_json_fuzz_replay_test {
namespace {

namespace fs = std::filesystem;
const fs::path kFuzz = fs::path(PV_TEST_DATA) / ".." / "fuzz";

std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> out;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = kFuzz / kind / target;
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename().string()[0] != '.') out.push_back(e.path());
  }
  return out;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FuzzReplay, SceneJson) {
  const auto files = inputs("scene_json");
  EXPECT_FALSE(files.empty());
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    std::string text = read(f);
    std::vector<SceneOverride> ov;
    if (auto cut = text.find('\x01'); cut != std::string::npos) {  // as the fuzzer splits it
      try {
        ov.push_back(parse_override(text.substr(cut + 1)));
      } catch (const InputError&) {}
      text.resize(cut);
    }
    try {
      load_scene_json(text, "fuzz.json", "/nonexistent-fuzz-dir", ov);
    } catch (const InputError&) {}
  }
}

TEST(FuzzReplay, MeshReaders) {
  for (const char* fmt : {"obj", "ply", "stl", "off"}) {
    const auto files = inputs(std::string("mesh_") + fmt);
    // A missing or emptied corpus must fail, not pass on nothing; the seeds
    // include valid meshes, so each reader must also accept at least one.
    EXPECT_FALSE(files.empty()) << "no corpus for mesh_" << fmt;
    int loaded = 0;
    for (const auto& f : files) {
      SCOPED_TRACE(f.string());
      try {
        const PolygonMesh m = load_mesh_memory(read(f), fmt, f.filename().string());
        for (auto i : m.face_indices) EXPECT_LT(i, m.positions.size());
        EXPECT_FALSE(m.face_indices.empty());
        ++loaded;
      } catch (const InputError&) {}
    }
    EXPECT_GT(loaded, 0) << "no mesh_" << fmt << " input loaded";
  }
}

}  // namespace
}  // namespace scene_json_fuzz_replay_test
}  // namespace pv
