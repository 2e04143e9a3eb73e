// libFuzzer target: the scene loader from memory (JSON text plus a --set).
// Any exception other than InputError, any crash, leak or hang is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "base/input_error.hpp"
#include "io/scene_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  // Input after a 0x01 byte, when there is one, is a --set PATH=VALUE.
  std::vector<pv::SceneOverride> overrides;
  if (const auto cut = text.find('\x01'); cut != std::string::npos) {
    const std::string set = text.substr(cut + 1);
    text.resize(cut);
    try {
      overrides.push_back(pv::parse_override(set));
    } catch (const pv::InputError&) {
      return 0;
    }
  }
  try {
    // base_dir that holds no meshes: mesh paths fail as not found, never read.
    const pv::Scene s = pv::load_scene_json(text, "fuzz.json", "/nonexistent-fuzz-dir", overrides);
    // What loads must also write and load back.
    const pv::Scene again = pv::load_scene_json(pv::scene_to_json(s), "again.json", "/nonexistent-fuzz-dir");
    if (again.objects.size() != s.objects.size() || again.lights.size() != s.lights.size()) __builtin_trap();
  } catch (const pv::InputError&) {}
  return 0;
}
