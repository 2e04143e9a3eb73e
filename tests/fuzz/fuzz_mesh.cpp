// libFuzzer target for one mesh reader; PV_FUZZ_MESH_EXT (a compile definition)
// picks the format: "obj", "ply", "stl" or "off". Only InputError may escape.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "scene/input_error.hpp"
#include "scene/mesh_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    std::vector<std::string> warnings;
    const pv::PolygonMesh m =
        pv::load_mesh_memory(bytes, PV_FUZZ_MESH_EXT, "fuzz." PV_FUZZ_MESH_EXT, &warnings);
    // Every face index must name a vertex (the reader's promise).
    for (auto i : m.face_indices)
      if (i >= m.positions.size()) __builtin_trap();
    if (m.face_offsets.empty() || m.face_offsets.back() != m.face_indices.size()) __builtin_trap();
  } catch (const pv::InputError&) {}
  return 0;
}
