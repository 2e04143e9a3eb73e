// The linear-time paths of mesh import: STL corners welded while reading, binary PLY read element-wide, and
// the general reader's errors where the fast path meets anything it refuses.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../support/files.hpp"
#include "geometry/orientation.hpp"
#include "base/input_error.hpp"
#include "io/mesh_import.hpp"

namespace pv {
namespace mesh_fast_paths_test {
namespace {

std::vector<std::uint32_t> indices(const PolygonMesh& m) { return m.face_indices; }

// Binary STL with the given triangles (little-endian host).
std::string stl_of(const std::vector<std::array<glm::vec3, 3>>& tris) {
  std::string b(80, ' ');
  const auto n = static_cast<std::uint32_t>(tris.size());
  b.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    float rec[12] = {};
    for (int c = 0; c < 3; ++c)
      for (int a = 0; a < 3; ++a) rec[3 + 3 * c + a] = t[std::size_t(c)][a];
    b.append(reinterpret_cast<const char*>(rec), sizeof rec);
    b += std::string(2, '\0');
  }
  return b;
}

TEST(MeshFastPaths, BinaryStlWeldsWhileReading) {
  // The unit square as two triangles sharing the diagonal (0,0,0)-(1,1,0),
  // the second corner written as -0: 4 positions in order of first appearance.
  const PolygonMesh m =
      load_mesh_memory(stl_of({{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}}, {{{-0.0f, 0, 0}, {1, 1, 0}, {0, 1, 0}}}}),
                       "stl", "sq.stl");
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.positions[3], glm::dvec3(0, 1, 0));
  EXPECT_EQ(indices(m), (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(m.face_offsets, (std::vector<std::uint32_t>{0, 3, 6}));
  // The closed tetrahedron (0,0,0),(1,0,0),(0,1,0),(0,0,1), outward: 4 vertices, closed and outward.
  const glm::vec3 o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  const PolygonMesh t =
      load_mesh_memory(stl_of({{{o, y, x}}, {{o, x, z}}, {{o, z, y}}, {{x, y, z}}}), "stl", "t");
  EXPECT_EQ(t.positions.size(), 4u);
  EXPECT_TRUE(analyze_orientation(t).closed_consistent_outward);
}

// A binary PLY: vertices with an extra double before x and a uchar after z
// (a stride of 8+12+1 bytes), faces with a ushort count and uint indices.
std::string mixed_ply(bool big, std::uint32_t bad_index = 0, std::uint16_t count = 3) {
  std::string s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 3\nproperty double w\nproperty float x\nproperty float y\n"
                  "property float z\nproperty uchar c\nelement face 2\n"
                  "property list ushort uint vertex_indices\nend_header\n";
  auto put = [&](const void* p, int n) {
    const char* c = static_cast<const char*>(p);
    for (int i = 0; i < n; ++i) s += c[big ? n - 1 - i : i];
  };
  const float v[3][3] = {{0, 0, 0}, {2.5f, 0, 0}, {0, -1, 0.25f}};
  for (const auto& p : v) {
    const double w = 99;
    put(&w, 8);
    for (float x : p) put(&x, 4);
    s += '\x7f';
  }
  for (int f = 0; f < 2; ++f) {
    const std::uint16_t n = f ? count : 3;
    put(&n, 2);
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t k = f && i == 2 && bad_index ? bad_index : (f ? 2 - i % 3 : i % 3);
      put(&k, 4);
    }
  }
  return s;
}

TEST(MeshFastPaths, BinaryPlyStridesTypesAndEndians) {
  for (bool big : {false, true}) {
    const PolygonMesh m = load_mesh_memory(mixed_ply(big), "ply", "m.ply");
    ASSERT_EQ(m.positions.size(), 3u) << big;
    EXPECT_EQ(m.positions[1], glm::dvec3(2.5, 0, 0));
    EXPECT_EQ(m.positions[2], glm::dvec3(0, -1, 0.25));
    EXPECT_EQ(indices(m), (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 0}));
    EXPECT_EQ(m.face_offsets, (std::vector<std::uint32_t>{0, 3, 6}));
  }
}

void expect_message(const std::string& bytes, const char* needle) {
  try {
    load_mesh_memory(bytes, "ply", "bad.ply");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(MeshFastPaths, BinaryPlyErrorsAreTheGeneralReaders) {
  expect_message(mixed_ply(false, 3), "face vertex index 3 is out of range (3 vertices)");
  expect_message(mixed_ply(true, 0xffffffffu), "is out of range");
  expect_message(mixed_ply(false, 0, 2), "face 1 has fewer than 3 vertices");
  const std::string full = mixed_ply(false);
  // The last face's count says 100 and no index follows it.
  expect_message(full.substr(0, full.size() - 14) + std::string("\x64\0", 2), "truncated");
  expect_message(full.substr(0, full.size() - 3), "truncated");
  expect_message(full.substr(0, full.find("end_header") + 11 + 40), "only");  // 40 of 63 vertex bytes
}

}  // namespace
}  // namespace mesh_fast_paths_test
}  // namespace pv

namespace pv {
namespace mesh_fast_paths_test {
namespace {

// Files large enough that the readers hand back what they have read (8 MiB steps):
// what comes after is still read right, and an error at the end still names its place.
TEST(MeshFastPaths, LargeFilesReadPastReleasedInput) {
  std::string obj;
  const int n = 1'500'000;  // "v 1 2 3\n": 12 MB of vertices
  for (int i = 0; i < n; ++i) obj += "v 1 2 3\n";
  const std::string good = test::write_temp_file("pv_fast_good.obj", obj + "f 1 2 3\nf -1 -2 -3\n");
  const PolygonMesh m = load_mesh_file(good);
  EXPECT_EQ(m.positions.size(), std::size_t(n));
  EXPECT_EQ(indices(m), (std::vector<std::uint32_t>{0, 1, 2, n - 1, n - 2, n - 3}));
  const std::string bad = test::write_temp_file("pv_fast_bad.obj", obj + "f 1 2 3\nf 1 2 99999999\n");
  try {
    load_mesh_file(bad);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":" + std::to_string(n + 2) + ":"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("99999999 is out of range"), std::string::npos) << e.what();
  }
  std::filesystem::remove(good);
  std::filesystem::remove(bad);

  // Binary PLY: 3 vertices, 1.2M faces (15.6 MB), the last one's index 5 out of range.
  const int faces = 1'200'000;
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face " +
      std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  ply.append(reinterpret_cast<const char*>(v), sizeof v);
  for (int f = 0; f < faces; ++f) {
    const std::int32_t k[3] = {f % 3, (f + 1) % 3, f == faces - 1 ? 5 : (f + 2) % 3};
    ply += '\3';
    ply.append(reinterpret_cast<const char*>(k), sizeof k);
  }
  const std::string ply_path = test::write_temp_file("pv_fast_bad.ply", ply);
  try {
    load_mesh_file(ply_path);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("face vertex index 5 is out of range (3 vertices)"),
              std::string::npos)
        << e.what();
  }
  ply[ply.size() - 4] = 2;  // the last index in range
  std::filesystem::remove(ply_path);
  const std::string ok_path = test::write_temp_file("pv_fast_good.ply", ply);
  const PolygonMesh p = load_mesh_file(ok_path);
  ASSERT_EQ(p.face_count(), std::size_t(faces));
  EXPECT_EQ(std::vector<std::uint32_t>(p.face(faces - 1).begin(), p.face(faces - 1).end()),
            (std::vector<std::uint32_t>{(faces - 1) % 3, faces % 3, 2}));
  EXPECT_EQ(std::vector<std::uint32_t>(p.face(7).begin(), p.face(7).end()),
            (std::vector<std::uint32_t>{1, 2, 0}));
  std::filesystem::remove(ok_path);
}

}  // namespace
}  // namespace mesh_fast_paths_test
}  // namespace pv
