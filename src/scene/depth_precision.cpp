// Depth-buffer resolution in world units.
#include "scene/depth_precision.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace pv {

std::string describe_depth(const DepthSetup& s) {
  const std::string format = s.format == DepthFormat::Float32 ? "32-bit float" : "24-bit fixed";
  return format + (s.mapping == DepthMapping::Reversed ? ", reversed (near 1, far 0)" : ", classic (near 0, far 1)");
}

double depth_step(DepthFormat format, double w) {
  if (format == DepthFormat::Fixed24) return 1.0 / 16777215.0;
  const float f = static_cast<float>(std::clamp(w, 0.0, 1.0));
  if (f >= 1.0f) return 1.0 - double(std::nextafter(1.0f, 0.0f));  // nothing above 1: the step below
  return double(std::nextafter(f, 2.0f)) - double(f);
}

double depth_resolution(const Camera& cam, const DepthSetup& setup, double d) {
  const double n = cam.near_plane, f = cam.far_plane;
  const double slope = n * f / (d * d * (f - n));  // |dw/dd|
  return depth_step(setup.format, window_depth(cam, setup.mapping, d)) / slope;
}

std::pair<double, double> visible_depth_range(const Camera& cam, const Bounds& box) {
  const glm::dvec3 fwd = glm::normalize(cam.target - cam.eye);
  double lo = INFINITY, hi = -INFINITY;
  for (int k = 0; k < 8; ++k) {  // the corners bound the depth of every point of the box
    const glm::dvec3 p{k & 1 ? box.hi.x : box.lo.x, k & 2 ? box.hi.y : box.lo.y, k & 4 ? box.hi.z : box.lo.z};
    const double d = glm::dot(p - cam.eye, fwd);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return {std::max(lo, cam.near_plane), std::min(hi, cam.far_plane)};
}

}  // namespace pv
