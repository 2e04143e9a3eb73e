// Depth-buffer resolution in world units.
#include "analysis/depth_precision.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

namespace pv {

std::string describe_depth(const DepthSetup& s) {
  const std::string format = s.format == DepthFormat::Float32 ? "32-bit float" : "24-bit fixed";
  return format +
         (s.mapping == DepthMapping::Reversed ? ", reversed (near 1, far 0)" : ", classic (near 0, far 1)");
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

static std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

void fill_depth_report(DepthReport& r, const Scene& scene, const Camera& cam,
                       const std::vector<ClosePair>& close) {
  const auto [lo, hi] = visible_depth_range(cam, scene_bounds(scene));
  if (!(lo <= hi)) return;
  r.nearest = lo, r.farthest = hi;
  r.nearest_resolution = depth_resolution(cam, r.setup, lo);
  r.farthest_resolution = depth_resolution(cam, r.setup, hi);
  const glm::dvec3 fwd = glm::normalize(cam.target - cam.eye);
  for (const ClosePair& c : close) {
    const double d = glm::dot(c.point - cam.eye, fwd);
    if (!(d >= cam.near_plane && d <= cam.far_plane)) continue;
    const double res = depth_resolution(cam, r.setup, d);
    if (c.gap >= res && c.gap >= 1e-5 * d) continue;
    auto name = [&](std::uint32_t o) { return std::to_string(o) + " (" + scene.objects.at(o).name + ")"; };
    r.warnings.push_back("objects " + name(c.a) + " and " + name(c.b) + ": near-parallel faces " +
                         num(c.gap) + " apart at depth " + num(d) + ", below " +
                         (c.gap < res ? "the depth resolution " + num(res) + " there"
                                      : "1e-5 of their distance (the contract's limit)") +
                         ": the nearer one may be drawn behind");
  }
}

std::string depth_summary(const DepthReport& r) {
  if (!r.buffer) return "no depth buffer";
  std::string s = describe_depth(r.setup);
  if (r.nearest > 0)
    s += ": resolves " + num(r.nearest_resolution) + " at depth " + num(r.nearest) + ", " +
         num(r.farthest_resolution) + " at " + num(r.farthest);
  if (!r.note.empty()) s += " (" + r.note + ")";
  return s;
}

}  // namespace pv
