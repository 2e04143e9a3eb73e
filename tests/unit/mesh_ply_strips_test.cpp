// PLY triangle strips (element tristrips): the triangles of hand-written
// strips, in ASCII and binary; -1 restarts a strip; degenerate joins are
// dropped; indices out of range are refused naming the line or the strip;
// elements phongview does not read are named in one warning; a file without
// faces names the elements it has.
#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "base/input_error.hpp"
#include "io/mesh_import.hpp"

namespace pv {
namespace mesh_ply_strips_test {
namespace {

using Tri = std::array<std::uint32_t, 3>;

std::vector<Tri> triangles(const PolygonMesh& m) {
  std::vector<Tri> out;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    EXPECT_EQ(m.face_offsets[f + 1] - m.face_offsets[f], 3u);
    out.push_back({m.face_indices[m.face_offsets[f]], m.face_indices[m.face_offsets[f] + 1],
                   m.face_indices[m.face_offsets[f] + 2]});
  }
  return out;
}

// Strip 0: 0 1 2 -1 3 4 5 1 (a restart after an odd number of corners).
// Strip 1: 0 1 2 3 3 4 4 5 1 (two strips joined by repeated corners).
const std::vector<std::vector<int>> kStrips = {{0, 1, 2, -1, 3, 4, 5, 1}, {0, 1, 2, 3, 3, 4, 4, 5, 1}};

// By the rule (k-th triangle (s[k], s[k+1], s[k+2]), first two swapped for odd k):
// strip 0, first part 0 1 2: k=0 (0,1,2); restart, 3 4 5 1: k=0 (3,4,5), k=1 (4,5,1) swapped (5,4,1).
// strip 1: k=0 (0,1,2); k=1 (1,2,3) swapped (2,1,3); k=2 (2,3,3), k=3 (3,3,4), k=4 (3,4,4),
// k=5 (4,4,5) have a repeated corner and are dropped; k=6 (4,5,1), even, kept as it is.
const std::vector<Tri> kExpected = {{0, 1, 2}, {3, 4, 5}, {5, 4, 1}, {0, 1, 2}, {2, 1, 3}, {4, 5, 1}};

const double kVertices[6][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 1}, {1, 2, 1}};

std::string ascii_header(const std::string& extra_elements) {
  return "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n" +
         extra_elements + "element tristrips 2\nproperty list int int vertex_indices\nend_header\n";
}

std::string ascii_body(const std::vector<std::vector<int>>& strips) {
  std::string s;
  for (const auto& v : kVertices)
    s += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
  for (const auto& st : strips) {
    s += std::to_string(st.size());
    for (int i : st) s += " " + std::to_string(i);
    s += "\n";
  }
  return s;
}

std::string binary_ply(bool big, const std::vector<std::vector<int>>& strips) {
  std::string s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
                  "element tristrips 2\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&](const void* p, int n) {
    const char* c = static_cast<const char*>(p);
    for (int i = 0; i < n; ++i) s += c[big ? n - 1 - i : i];
  };
  for (const auto& v : kVertices)
    for (double x : v) {
      const float f = static_cast<float>(x);
      put(&f, 4);
    }
  for (const auto& st : strips) {
    s += static_cast<char>(st.size());
    for (std::int32_t i : st) put(&i, 4);
  }
  return s;
}

std::string refusal(const std::string& bytes, const std::string& name) {
  try {
    load_mesh_memory(bytes, "ply", name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(PlyStrips, AsciiStripsGiveTheHandDerivedTriangles) {
  const PolygonMesh m = load_mesh_memory(ascii_header("") + ascii_body(kStrips), "ply", "s.ply");
  EXPECT_EQ(m.positions.size(), 6u);
  EXPECT_EQ(triangles(m), kExpected);
}

TEST(PlyStrips, BinaryStripsInEitherByteOrderGiveTheSameTriangles) {
  for (bool big : {false, true}) {
    const PolygonMesh m = load_mesh_memory(binary_ply(big, kStrips), "ply", "b.ply");
    EXPECT_EQ(triangles(m), kExpected) << (big ? "big endian" : "little endian");
    EXPECT_EQ(m.positions[4], glm::dvec3(0, 2, 1));
  }
}

TEST(PlyStrips, IndexOutOfRangeIsRefusedNamingTheLineOrTheStrip) {
  const std::vector<std::vector<int>> bad = {{0, 1, 2}, {0, 1, 6}};
  // ASCII: 9 header lines, 6 vertex lines, the first strip on line 16, the second on 17.
  EXPECT_EQ(refusal(ascii_header("") + ascii_body(bad), "a.ply"),
            "a.ply:17: strip 1: vertex index 6 is out of range (6 vertices)");
  const std::string b = refusal(binary_ply(false, bad), "b.ply");
  EXPECT_NE(b.find("strip 1: vertex index 6 is out of range (6 vertices)"), std::string::npos) << b;
  EXPECT_EQ(b.rfind("b.ply: byte ", 0), 0u) << b;
  const std::vector<std::vector<int>> below = {{0, 1, 2}, {0, -2, 1}};
  EXPECT_NE(refusal(ascii_header("") + ascii_body(below), "a.ply").find("vertex index -2 is out of range"),
            std::string::npos);
}

TEST(PlyStrips, StripsBeforeTheVerticesAreRefused) {
  const std::string s =
      "ply\nformat ascii 1.0\nelement tristrips 1\nproperty list int int vertex_indices\n"
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
      "3 0 1 2\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_NE(refusal(s, "o.ply").find("the tristrips element comes before the vertex element"),
            std::string::npos);
}

TEST(PlyStrips, ElementsNotReadAreNamedInOneWarning) {
  const std::string extra =
      "element edge 2\nproperty int vertex1\nproperty int vertex2\n"
      "element material 1\nproperty uchar red\n";
  std::string body;
  for (const auto& v : kVertices)
    body += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
  body += "0 1\n1 2\n255\n";
  for (const auto& st : kStrips) {
    body += std::to_string(st.size());
    for (int i : st) body += " " + std::to_string(i);
    body += "\n";
  }
  std::vector<std::string> warnings;
  const PolygonMesh m = load_mesh_memory(ascii_header(extra) + body, "ply", "w.ply", &warnings);
  EXPECT_EQ(triangles(m), kExpected);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "w.ply: PLY elements \"edge\" (2 items), \"material\" (1 item) are not read");

  // One element alone, through the file reader: one line on stderr.
  const std::string path = testing::TempDir() + "pv_strips_warning.ply";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  const std::string file =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement edge 2\nproperty int a\nproperty int b\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 1\n1 2\n3 0 1 2\n";
  std::fwrite(file.data(), 1, file.size(), f);
  std::fclose(f);
  testing::internal::CaptureStderr();
  const PolygonMesh t = load_mesh_file(path);
  const std::string err = testing::internal::GetCapturedStderr();
  std::remove(path.c_str());
  EXPECT_EQ(t.face_count(), 1u);
  EXPECT_EQ(err, "phongview: warning: " + path + ": PLY element \"edge\" (2 items) is not read\n");
}

TEST(PlyStrips, NoFacesNamesTheElementsFound) {
  const std::string s =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element edge 2\nproperty int vertex1\nproperty int vertex2\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 1\n1 "
      "2\n";
  EXPECT_EQ(refusal(s, "e.ply"), "e.ply: no faces: the file's elements are vertex (3), edge (2)");
  // Strips whose every triangle is degenerate give no faces either.
  const std::string d =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement tristrips 1\nproperty list int int vertex_indices\n"
      "end_header\n0 0 0\n1 0 0\n0 1 0\n4 0 1 1 2\n";
  EXPECT_EQ(refusal(d, "d.ply"), "d.ply: no faces: the file's elements are vertex (3), tristrips (1)");
}

}  // namespace
}  // namespace mesh_ply_strips_test
}  // namespace pv
