// PLY headers: the "Created by ..." line that Blender's old exporter writes
// without "comment" is read as a comment; other unknown lines stay errors.
#include <string>

#include <gtest/gtest.h>

#include "geometry/face_normals.hpp"
#include "base/input_error.hpp"
#include "io/mesh_import.hpp"

namespace pv {
namespace mesh_ply_header_test {
namespace {

const std::string kData = std::string(PV_TEST_DATA) + "/meshes/";

// A 2 x 3 quad in the plane y = 0, listed (0,0,0), (0,0,3), (2,0,3), (2,0,0):
// the first edge runs along +z, the second along +x, so by the right-hand rule
// the normal is z x x = +y.
TEST(MeshPlyHeader, BlenderCreatedByLineIsAComment) {
  const PolygonMesh m = load_mesh_file(kData + "blender_created_by.ply");
  ASSERT_EQ(m.face_count(), 1u);
  ASSERT_EQ(m.positions.size(), 4u);
  std::vector<glm::dvec3> pts;
  m.face_points(0, pts);
  ASSERT_EQ(pts.size(), 4u);
  EXPECT_EQ(pts[0], glm::dvec3(0, 0, 0));
  EXPECT_EQ(pts[1], glm::dvec3(0, 0, 3));
  EXPECT_EQ(pts[2], glm::dvec3(2, 0, 3));
  EXPECT_EQ(pts[3], glm::dvec3(2, 0, 0));
  const std::vector<FaceNormal> n = face_normals(m);
  ASSERT_FALSE(n[0].degenerate);
  EXPECT_EQ(n[0].normal, glm::dvec3(0, 1, 0));
}

std::string header_with(const std::string& line) {
  return "ply\nformat ascii 1.0\n" + line +
         "\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
}

TEST(MeshPlyHeader, CreatedLinesAnywhereInTheHeader) {
  EXPECT_EQ(load_mesh_memory(header_with("Created by Blender3D 249"), "ply", "a.ply").face_count(), 1u);
  EXPECT_EQ(load_mesh_memory(header_with("Created"), "ply", "b.ply").face_count(), 1u);
  EXPECT_EQ(load_mesh_memory(header_with("comment Created by Blender 2.79"), "ply", "c.ply").face_count(),
            1u);
}

TEST(MeshPlyHeader, OtherUnknownLinesAreStillRefusedWithTheLine) {
  for (const char* line : {"Createdby Blender", "created by blender", "Made by hand"}) {
    try {
      load_mesh_memory(header_with(line), "ply", "bad.ply");
      ADD_FAILURE() << "accepted a header line '" << line << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.ply:3"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("unknown header line"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace mesh_ply_header_test
}  // namespace pv
