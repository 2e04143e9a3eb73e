// The accuracy-vs-time report: its settings, its rows, and small statistics.
#pragma once
#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace pv {

enum class BenchMode { Smoke, Quick, Full };

struct BenchConfig {
  BenchMode mode = BenchMode::Full;
  int faces_per_class = 20000;    // normals: faces generated per input class
  int runs = 7;                   // normals: timed passes over each class (median, spread)
  int width = 512, height = 512;  // shading: image size
  int frames = 20;                // shading: timed frames per configuration
  int sphere_rings = 160;         // shading: sphere of 2 * rings * (2 * rings) ~ 100k triangles
  std::vector<double> exponents{8, 64, 1000};
  // shadows: exact against maps of these sizes and PCF widths, on these scene sizes
  std::vector<std::size_t> shadow_triangles{10000, 100000, 1000000};
  std::vector<int> shadow_map_sizes{512, 1024, 2048, 4096};
  std::vector<int> shadow_pcf{1, 3};
  int shadow_width = 320, shadow_height = 240;  // small: the 1M-triangle reference traces every pixel
  int shadow_frames = 5;
  std::string backend = "auto";
};

BenchConfig bench_config(BenchMode mode);
const char* bench_mode_name(BenchMode mode);

// One line of accuracy.csv (the columns are documented at the end of accuracy.md).
struct BenchRow {
  std::string part;       // "normals" or "shading"
  std::string config;     // normals: method; shading: frequency/msaa/exponent
  std::string input;      // normals: input class; shading: scene
  double time_ns = 0;     // normals: ns per face; shading: ns per frame (median)
  double time_lo_ns = 0;  // spread of the timed runs: fastest
  double time_hi_ns = 0;  // and slowest
  double err_median = 0;  // normals: angle in radians; shading: levels per pixel (worst channel)
  double err_p99 = 0;
  double err_max = 0;
  double err_rms = 0;                 // normals: RMS angle; shading: RMSE in levels over channels
  double err_rms_float = 0;           // shading: RMSE in levels of a float (RGBA32F) read-back; 0 for normals
  double share_above_1 = 0;           // shading: share of interior pixels off by more than 1 level
  std::size_t samples = 0;            // faces, or compared pixels
  std::size_t wrong_orientation = 0;  // normals: angle > 90 degrees (or missing normal)
  std::size_t nan_count = 0;          // normals: non-finite components
  bool dominated = false;  // another configuration of the same group is no slower and no less accurate
  std::string note;        // e.g. "msaa unsupported"
};

inline BenchRow bench_row(std::string part, std::string config, std::string input) {
  BenchRow r;
  r.part = std::move(part);
  r.config = std::move(config);
  r.input = std::move(input);
  return r;
}

// Marks rows dominated within each group (rows with equal group_key): b
// dominates a when b.time <= a.time and err(b) <= err(a), one strictly;
// errors within 2% of each other count as equal (measurement noise).
template <typename GroupKey, typename Err>
void mark_dominated(std::vector<BenchRow>& rows, GroupKey group_key, Err err) {
  for (auto& a : rows) {
    a.dominated = false;
    for (const auto& b : rows) {
      if (&a == &b || group_key(a) != group_key(b) || !b.note.empty()) continue;
      const double tol = 0.02 * std::max(err(a), err(b));  // closer than 2%: equally accurate
      const bool no_worse = b.time_ns <= a.time_ns && err(b) <= err(a) + tol;
      const bool better = b.time_ns < a.time_ns || err(b) < err(a) - tol;
      if (no_worse && better) a.dominated = true;
    }
  }
}

// Sorted-sample statistics (the vector is sorted in place).
double median_of(std::vector<double>& v);
double quantile_of(std::vector<double>& v, double q);  // nearest rank, q in [0, 1]

}  // namespace pv
