// The normals part of the report: five methods on classes of hard inputs.
#pragma once
#include <vector>

#include "report/report_common.hpp"

namespace pv {

// One row per method and input class, plus per method the pooled classes
// "planar" (triangles, n-gons, collinear start, slivers, far) and "all".
std::vector<BenchRow> run_normals_bench(const BenchConfig& cfg);

}  // namespace pv
