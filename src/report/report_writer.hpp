// Writing the report: accuracy.csv, accuracy.md (also printed) and accuracy.svg.
#pragma once
#include <string>
#include <vector>

#include "report/report_common.hpp"

namespace pv {

struct BenchReport {
  BenchMode mode = BenchMode::Full;
  std::string machine;  // CPU model and cores
  std::string gl;       // the GL context timed (or why there was none)
  double seconds = 0;   // wall time of the whole run
  std::vector<BenchRow> normals, shading, visibility, shadows;
  std::vector<std::string> notes;
  std::string shadow_size;  // the shadows part's image size, "320x240"
};

// The documented CSV header, in order.
const std::vector<std::string>& bench_csv_columns();

std::string bench_csv(const BenchReport& r);
std::string bench_markdown(const BenchReport& r);
std::string bench_svg(const BenchReport& r);

// "Intel(R) Xeon(R) ... x 2 cores" from /proc/cpuinfo, or "unknown CPU".
std::string describe_machine();

}  // namespace pv
