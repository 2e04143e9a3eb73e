// The Stats panel's comparison with the reference renderer: per-fragment
// Phong agrees within a level on the quad, per-vertex (Gouraud) does not.
#include "gui_fixture.hpp"

namespace pv::test {
namespace reference_compare_test {
namespace {

int reported_max_levels(const std::string& report) {
  const auto at = report.find("max ");
  return at == std::string::npos ? -1 : std::atoi(report.c_str() + at + 4);
}

TEST_F(GuiTest, StatsPanelComparesTheViewWithTheReference) {
  core_->ui().reference_request = true;
  frame(-1, -1, false);
  const std::string fragment = core_->ui().reference_report;
  ASSERT_NE(fragment.find("per fragment vs reference"), std::string::npos) << fragment;
  EXPECT_GE(reported_max_levels(fragment), 0) << fragment;
  EXPECT_LE(reported_max_levels(fragment), 1) << fragment;

  // Gouraud interpolates the four corner colours of the quad: the highlight
  // between the corners is lost, which the reference sees as many levels off.
  core_->scene().render.shading = ShadingFrequency::Vertex;
  core_->ui().reference_request = true;
  frame(-1, -1, false);
  const std::string vertex = core_->ui().reference_report;
  ASSERT_NE(vertex.find("per vertex vs reference"), std::string::npos) << vertex;
  EXPECT_GT(reported_max_levels(vertex), 5) << vertex;
}

}  // namespace
}  // namespace reference_compare_test
}  // namespace pv::test
