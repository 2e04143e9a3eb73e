// Sweep axes: values from FROM:TO[:N][:log], errors naming --vary, which paths
// keep the geometry, and parameter overrides that leave the meshes untouched.
#include <cmath>

#include <gtest/gtest.h>

#include "base/input_error.hpp"
#include "io/sweep_axis.hpp"

namespace pv {
namespace sweep_axis_test {
namespace {

TEST(SweepAxis, EvenlySpacedAndLogValues) {
  const SweepAxis lin = parse_sweep_axis("objects[0].material.diffuse=0:1:5");
  EXPECT_EQ(lin.path, "objects[0].material.diffuse");
  EXPECT_EQ(lin.values, (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  const SweepAxis lg = parse_sweep_axis("objects[0].material.shininess=1:1000:4:log");
  ASSERT_EQ(lg.values.size(), 4u);
  const double want[4] = {1, 10, 100, 1000};  // 1000^(i/3)
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(lg.values[i], want[i], 1e-12 * want[i]) << i;
  EXPECT_EQ(lg.values[3], 1000.0) << "the end value exactly";
  EXPECT_EQ(parse_sweep_axis("x=2:3").values.size(), std::size_t(kSweepDefaultCount));
  EXPECT_EQ(parse_sweep_axis("x=2:3:1").values, std::vector<double>{2});
  EXPECT_EQ(parse_sweep_axis("x=3:-1:3").values, (std::vector<double>{3, 1, -1}));
  EXPECT_EQ(sweep_override(lin, 1).value, "0.25");
  EXPECT_EQ(sweep_value_text(1.0 / 3.0), "0.3333");
}

TEST(SweepAxis, BadAxesNameVary) {
  for (const char* bad : {"x", "=1:2", "x=1", "x=1:2:0", "x=1:2:65", "x=1:2:3:4", "x=a:2", "x=1:2:n",
                          "x=0:10:3:log", "x=-1:10:log", "x=1:inf", "x=1:2:3:lin"}) {
    try {
      parse_sweep_axis(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key_path.rfind("--vary ", 0), 0u) << e.what();
    }
  }
}

TEST(SweepAxis, WhichPathsChangeTheGeometry) {
  EXPECT_FALSE(sweep_path_changes_geometry("objects[0].material.shininess"));
  EXPECT_FALSE(sweep_path_changes_geometry("objects[12].material.diffuse"));
  EXPECT_FALSE(sweep_path_changes_geometry("lights[0].position"));
  EXPECT_FALSE(sweep_path_changes_geometry("camera.fov_y_deg"));
  EXPECT_FALSE(sweep_path_changes_geometry("background"));
  EXPECT_FALSE(sweep_path_changes_geometry("render.two_sided"));
  EXPECT_TRUE(sweep_path_changes_geometry("objects[0].transform.scale"));
  EXPECT_TRUE(sweep_path_changes_geometry("objects[0].polygons[0][0][0]"));
  EXPECT_TRUE(sweep_path_changes_geometry("objects[0].materials"));
  EXPECT_TRUE(sweep_path_changes_geometry("lightsx"));
  EXPECT_FALSE(sweep_path_changes_geometry("lights[1]"));
}

TEST(SweepAxis, ParameterOverridesKeepTheMeshes) {
  const Scene base = default_scene();
  const Scene s = apply_parameter_overrides(
      base, {{"objects[0].material.shininess", "7"}, {"lights[0].diffuse", "[1,0,0]"}});
  EXPECT_EQ(s.objects[0].material.shininess, 7.0);
  EXPECT_EQ(s.lights[0].diffuse, rgb(1, 0, 0));
  EXPECT_EQ(s.objects[0].mesh.positions, base.objects[0].mesh.positions);
  EXPECT_EQ(s.objects[0].mesh.face_offsets, base.objects[0].mesh.face_offsets);
  EXPECT_EQ(s.objects[0].material.diffuse, base.objects[0].material.diffuse) << "the rest unchanged";
  EXPECT_EQ(s.camera.eye, base.camera.eye);
  EXPECT_THROW(apply_parameter_overrides(base, {{"objects[0].material.shininess", "-1"}}), InputError);
}

}  // namespace
}  // namespace sweep_axis_test
}  // namespace pv
