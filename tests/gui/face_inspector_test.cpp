// The face inspector on the default scene: a click on the middle face CDEF
// shows the lecture's steps, whose numbers are checked here against glm's
// cross product and the face's winding seen from the viewer; the construction
// is drawn only when its checkbox is on.
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>

#include "gui_fixture.hpp"
#include "render/normal_construction.hpp"

namespace pv::test {
namespace face_inspector_test {
namespace {

class FaceInspectorTest : public GuiTest {
 protected:
  void SetUp() override {
    GuiTest::SetUp();
    core_.reset();
    core_ = std::make_unique<ViewerCore>(context_->loader(), default_scene(), context_->backend_name());
    for (int i = 0; i < 3; ++i) frame(-1, -1, false);
  }
  // The vector printed after `prefix` in the panel's lines.
  bool panel_vec(const std::string& prefix, glm::dvec3& v, std::string* line_out = nullptr) {
    for (const auto& line : core_->ui().face_lines)
      if (line.rfind(prefix, 0) == 0 &&
          std::sscanf(line.c_str() + prefix.size(), " (%lf, %lf, %lf)", &v.x, &v.y, &v.z) == 3) {
        if (line_out) *line_out = line;
        return true;
      }
    return false;
  }
  int count_colour(const glm::vec3& c) {
    const auto px = fb_->read_rgb8();
    const int want[3] = {int(std::lround(255 * c.r)), int(std::lround(255 * c.g)),
                         int(std::lround(255 * c.b))};
    int n = 0;
    for (std::size_t i = 0; i + 2 < px.size(); i += 3)
      n += std::abs(px[i] - want[0]) <= 2 && std::abs(px[i + 1] - want[1]) <= 2 &&
           std::abs(px[i + 2] - want[2]) <= 2;
    return n;
  }
};

void expect_vec(const glm::dvec3& got, const glm::dvec3& want, double tol, const char* what) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], tol) << what << "[" << c << "]";
}

TEST_F(FaceInspectorTest, ClickedFaceShowsTheLecturesSteps) {
  EXPECT_TRUE(core_->ui().face_lines.empty());
  click(600.5f, 380.5f);  // below the image centre: the middle face, in the plane z = 0
  const auto face = core_->inspected_face();
  ASSERT_TRUE(face);
  EXPECT_EQ((*face)[0], 0u);
  EXPECT_EQ((*face)[1], 1u);
  ASSERT_FALSE(core_->ui().face_lines.empty());

  // Independent evaluation: glm::cross of the face's first three points.
  std::vector<glm::dvec3> pts;
  default_scene().objects[0].mesh.face_points(1, pts);
  const glm::dvec3 a = pts[0], b = pts[1], c = pts[2];
  const glm::dvec3 n = glm::cross(a - b, c - b);
  glm::dvec3 got;
  ASSERT_TRUE(panel_vec("2. a = BA = A - B =", got));
  expect_vec(got, a - b, 1e-5, "BA");
  ASSERT_TRUE(panel_vec("   b = BC = C - B =", got));
  expect_vec(got, c - b, 1e-5, "BC");
  std::string ba_x_bc_line, bc_x_ba_line;
  ASSERT_TRUE(panel_vec("BA x BC =", got, &ba_x_bc_line));
  expect_vec(got, n, 1e-5, "BA x BC");
  ASSERT_TRUE(panel_vec("BC x BA =", got, &bc_x_ba_line));
  expect_vec(got, -n, 1e-5, "BC x BA");
  ASSERT_TRUE(panel_vec("unit = BA x BC / length =", got));
  expect_vec(got, glm::normalize(n), 1e-5, "unit");
  // The face is counter-clockwise seen from the eye: the order whose normal
  // points at the eye agrees with the winding and is the one marked.
  const glm::dvec3 eye = default_scene().camera.eye;
  const bool bc_x_ba_faces_eye = glm::dot(-n, eye - b) > 0.0;
  EXPECT_TRUE(bc_x_ba_faces_eye);
  const std::string mark = "agrees with the winding";
  EXPECT_NE(bc_x_ba_line.find(mark), std::string::npos) << bc_x_ba_line;
  EXPECT_EQ(ba_x_bc_line.find(mark), std::string::npos) << ba_x_bc_line;
  ASSERT_TRUE(panel_vec("Newell's normal (phongview uses it) =", got));
  expect_vec(got, glm::normalize(-n), 1e-5, "Newell's normal of a planar convex face");
  EXPECT_EQ(core_->ui().face_lines.back().rfind("verdict: ok.", 0), 0u) << core_->ui().face_lines.back();
}

TEST_F(FaceInspectorTest, ConstructionDrawnOnlyWhenAsked) {
  click(600.5f, 380.5f);
  ASSERT_TRUE(core_->inspected_face());
  frame(-1, -1, false);
  EXPECT_EQ(count_colour(kConstructionBA), 0);
  EXPECT_EQ(count_colour(kConstructionGlyph), 0);
  core_->ui().show_construction = true;
  frame(-1, -1, false);
  EXPECT_GE(count_colour(kConstructionBA), 20);
  EXPECT_GE(count_colour(kConstructionGlyph), 20);
}

}  // namespace
}  // namespace face_inspector_test
}  // namespace pv::test
