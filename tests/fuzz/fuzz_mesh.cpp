// libFuzzer target for one mesh reader; PV_FUZZ_MESH_EXT (a compile definition)
// picks the format: "obj", "ply", "stl" or "off". Only InputError may escape.
// Each input is read twice, serially and with the two-thread path forced on:
// the two reads must give the same mesh or the same error.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "base/input_error.hpp"
#include "io/mesh_import.hpp"

namespace {

// The mesh, checked, or the error's message; two_thread_min as load_mesh_memory takes it.
std::string read(std::string_view bytes, pv::PolygonMesh& m, std::size_t two_thread_min) {
  try {
    std::vector<std::string> warnings;
    m = pv::load_mesh_memory(bytes, PV_FUZZ_MESH_EXT, "fuzz." PV_FUZZ_MESH_EXT, &warnings, two_thread_min);
    // Every face index must name a vertex (the reader's promise).
    for (auto i : m.face_indices)
      if (i >= m.positions.size()) __builtin_trap();
    if (m.face_offsets.empty() || m.face_offsets.back() != m.face_indices.size()) __builtin_trap();
  } catch (const pv::InputError& e) {
    return e.what();
  }
  return "";
}

// Bit for bit (NaN coordinates included).
bool same_positions(const pv::PolygonMesh& a, const pv::PolygonMesh& b) {
  return a.positions.size() == b.positions.size() &&
         (a.positions.empty() || std::memcmp(a.positions.data(), b.positions.data(),
                                             a.positions.size() * sizeof a.positions[0]) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  pv::PolygonMesh serial, two;
  const std::string serial_error = read(bytes, serial, SIZE_MAX);
  const std::string two_error = read(bytes, two, 1);
  if (serial_error != two_error || !same_positions(serial, two) || serial.face_offsets != two.face_offsets ||
      serial.face_indices != two.face_indices)
    __builtin_trap();
  return 0;
}
