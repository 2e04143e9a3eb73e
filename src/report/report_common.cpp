// Settings per bench mode and sample statistics.
#include "report/report_common.hpp"

#include <algorithm>
#include <cmath>

namespace pv {

BenchConfig bench_config(BenchMode mode) {
  BenchConfig c;
  c.mode = mode;
  if (mode == BenchMode::Quick) {
    c.faces_per_class = 5000;
    c.runs = 5;
    c.width = c.height = 256;
    c.frames = 8;
    c.shadow_triangles = {10000, 100000};
    c.shadow_map_sizes = {512, 2048};
    c.shadow_frames = 3;
  } else if (mode == BenchMode::Smoke) {
    c.faces_per_class = 300;
    c.runs = 3;
    c.width = c.height = 64;
    c.frames = 2;
    c.sphere_rings = 24;
    c.exponents = {8, 1000};
    c.shadow_triangles = {1000};
    c.shadow_map_sizes = {512};
    c.shadow_pcf = {1};
    c.shadow_width = 64;
    c.shadow_height = 48;
    c.shadow_frames = 1;
  }
  return c;
}

const char* bench_mode_name(BenchMode mode) {
  switch (mode) {
    case BenchMode::Smoke:
      return "smoke";
    case BenchMode::Quick:
      return "quick";
    case BenchMode::Full:
      return "full";
  }
  return "?";
}

double quantile_of(std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double rank = std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size()));
  const std::size_t i = rank < 1.0 ? 0 : static_cast<std::size_t>(rank) - 1;
  return v[std::min(i, v.size() - 1)];
}

double median_of(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace pv
