// Mesh import: each format reads the cube and the concave L; binary and
// ASCII STL/PLY agree; malformed, truncated and lying files are refused.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "geometry/face_normals.hpp"
#include "geometry/orientation.hpp"
#include "base/input_error.hpp"
#include "io/mesh_import.hpp"

namespace pv {
namespace mesh_import_test {
namespace {

const std::string kData = std::string(PV_TEST_DATA) + "/meshes/";

// Faces as lists of points, for comparison independent of vertex numbering.
std::vector<std::vector<glm::dvec3>> polygons(const PolygonMesh& m) {
  std::vector<std::vector<glm::dvec3>> out(m.face_count());
  for (std::size_t f = 0; f < m.face_count(); ++f) m.face_points(f, out[f]);
  return out;
}

void expect_unit_cube(const PolygonMesh& m, std::size_t faces) {
  EXPECT_EQ(m.positions.size(), 8u);
  EXPECT_EQ(m.face_count(), faces);
  const OrientationReport r = analyze_orientation(m);
  EXPECT_TRUE(r.closed_consistent_outward);
  std::vector<std::uint32_t> all(m.face_count());
  for (std::uint32_t f = 0; f < all.size(); ++f) all[f] = f;
  EXPECT_DOUBLE_EQ(signed_volume6(m, all), 6.0);  // 6 x the unit volume
}

TEST(MeshImport, CubeInEveryFormat) {
  expect_unit_cube(load_mesh_file(kData + "cube.obj"), 6);
  expect_unit_cube(load_mesh_file(kData + "cube.off"), 6);
  expect_unit_cube(load_mesh_file(kData + "cube.ply"), 6);
  expect_unit_cube(load_mesh_file(kData + "cube_ascii.stl"), 12);
  EXPECT_EQ(polygons(load_mesh_file(kData + "cube.obj")), polygons(load_mesh_file(kData + "cube.off")));
  EXPECT_EQ(polygons(load_mesh_file(kData + "cube.ply")), polygons(load_mesh_file(kData + "cube.off")));
}

TEST(MeshImport, ConcaveLKeptAsOnePolygon) {
  for (const char* f : {"concave_l.obj", "concave_l.off", "concave_l.ply"}) {
    const PolygonMesh m = load_mesh_file(kData + f);
    ASSERT_EQ(m.face_count(), 1u) << f;
    EXPECT_EQ(m.face(0).size(), 6u) << f;
    const auto n = face_normals(m);
    EXPECT_EQ(n[0].normal, glm::dvec3(0, 0, 1)) << f;
    EXPECT_EQ(classify_faces(m, n).concave, std::vector<std::uint32_t>{0}) << f;
  }
}

TEST(MeshImport, ObjIndexForms) {
  // Relative indices: -1 is the last vertex read so far.
  const PolygonMesh m =
      load_mesh_memory("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3/1/1 -2//1 -1/2\nv 5 5 5\nf 4 1 2\n", "obj", "t");
  ASSERT_EQ(m.face_count(), 2u);
  EXPECT_EQ(std::vector<std::uint32_t>(m.face(0).begin(), m.face(0).end()),
            (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(std::vector<std::uint32_t>(m.face(1).begin(), m.face(1).end()),
            (std::vector<std::uint32_t>{3, 0, 1}));
  std::vector<std::string> warnings;
  load_mesh_memory("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nl 1 2\nl 2 3\ncurv 0 1 1 2\nf 1 2 3\n", ".OBJ", "t",
                   &warnings);
  ASSERT_EQ(warnings.size(), 1u);  // one warning naming what was ignored
  EXPECT_NE(warnings[0].find("l (2)"), std::string::npos) << warnings[0];
}

// Binary STL of the cube's 12 triangles from the ASCII one's triangles.
std::string binary_stl(const PolygonMesh& m, const char* header) {
  std::string b(80, '\0');
  std::memcpy(b.data(), header, std::strlen(header));
  const auto n = static_cast<std::uint32_t>(m.face_count());
  for (int k = 0; k < 4; ++k) b += static_cast<char>((n >> (8 * k)) & 0xff);
  for (std::size_t f = 0; f < n; ++f) {
    float rec[12] = {};
    for (int c = 0; c < 3; ++c)
      for (int a = 0; a < 3; ++a) rec[3 + 3 * c + a] = static_cast<float>(m.positions[m.face(f)[c]][a]);
    b.append(reinterpret_cast<const char*>(rec), sizeof rec);  // little-endian host
    b += std::string(2, '\0');
  }
  return b;
}

TEST(MeshImport, BinaryAndAsciiStlAgree) {
  const PolygonMesh ascii = load_mesh_file(kData + "cube_ascii.stl");
  // A binary header starting with "solid" must still be read as binary.
  const PolygonMesh bin = load_mesh_memory(binary_stl(ascii, "solid but binary"), "stl", "bin.stl");
  EXPECT_EQ(polygons(bin), polygons(ascii));
  std::string lying = binary_stl(ascii, "x");
  lying[80] = 13;  // 13 triangles claimed, 12 stored
  EXPECT_THROW(load_mesh_memory(lying, "stl", "lying.stl"), InputError);
  EXPECT_THROW(load_mesh_memory(lying.substr(0, 100), "stl", "cut.stl"), InputError);
}

// The concave L as binary PLY in either byte order, float32 x/y/z, int32 indices.
std::string binary_ply(bool big) {
  std::string s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&](const void* p, int n) {
    const char* c = static_cast<const char*>(p);
    for (int i = 0; i < n; ++i) s += c[big ? n - 1 - i : i];
  };
  const float v[6][3] = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  for (const auto& p : v)
    for (float x : p) put(&x, 4);
  s += '\6';
  for (std::int32_t i = 0; i < 6; ++i) put(&i, 4);
  return s;
}

TEST(MeshImport, BinaryPlyBothEndiansAgreeWithAscii) {
  const auto ascii = polygons(load_mesh_file(kData + "concave_l.ply"));
  EXPECT_EQ(polygons(load_mesh_memory(binary_ply(false), "ply", "le.ply")), ascii);
  EXPECT_EQ(polygons(load_mesh_memory(binary_ply(true), "ply", "be.ply")), ascii);
  // Wrong endianness declared: indices become huge and are refused.
  std::string wrong = binary_ply(true);
  wrong.replace(wrong.find("binary_big_endian"), 17, "binary_little_endian");
  EXPECT_THROW(load_mesh_memory(wrong, "ply", "wrong.ply"), InputError);
  EXPECT_THROW(load_mesh_memory(binary_ply(false).substr(0, 200), "ply", "cut.ply"), InputError);
}

void expect_refused(const std::string& bytes, const char* ext, const char* needle) {
  try {
    load_mesh_memory(bytes, ext, "bad");
    ADD_FAILURE() << "accepted: " << bytes.substr(0, 60);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

TEST(MeshImport, MalformedAndHostileFilesAreRefused) {
  expect_refused("", "obj", "no faces");
  expect_refused("v 0 0 0\nv 1 0 0\nv 0 1 0\np 1 2 3\n", "obj", "no faces");
  expect_refused("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "obj", "bad:4: face vertex index 4");
  expect_refused("v 0 0 0\nv 1 x 0\n", "obj", "bad:2: expected a number");
  expect_refused("v 0 0 0\nv 1 0 0\nf 1 2\n", "obj", "at least 3");
  expect_refused("v 0 0 0\nf 0 1 1\n", "obj", "out of range");
  expect_refused("OFF\n99999999 1 0\n0 0 0\n", "off", "do not fit");
  expect_refused("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "off", "bad:6: face vertex index 7");
  expect_refused("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "off", "do not fit");
  expect_refused("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n#        \n", "off", "truncated");
  expect_refused("ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nend_header\n", "ply",
                 "more than 20000000 vertices");  // the limit comes before the size check
  expect_refused("ply\nformat ascii 1.0\nelement vertex 1000000\nproperty float x\nend_header\n", "ply",
                 "only");
  expect_refused(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf" +
          [] {
            std::string f;
            for (int i = 0; i < 65537; ++i) f += " 1";
            return f;
          }() +
          "\n",
      "obj", "bad:4: a face of more than 65536 vertices");
  expect_refused("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "ply", "end_header");
  expect_refused(
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" +
          std::string(36, '\0') + "\xff",
      "ply", "");
  // A NaN index is refused as out of range (and never converted to an integer for the message).
  expect_refused(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 nan 1\n",
      "ply", "bad:13: face vertex index nan is out of range (3 vertices)");
  // So is a NaN list length (never converted to a count).
  expect_refused(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\nnan 0 1 2\n",
      "ply", "impossible list length nan");
  expect_refused("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", "stl", "");
  expect_refused("garbage", "stl", "not an STL");
  expect_refused("v 0 0 0", "xyz", "unknown mesh format");
}

}  // namespace
}  // namespace mesh_import_test
}  // namespace pv
