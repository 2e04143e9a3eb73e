// The visibility bench: depth format x mapping x distance, the share of
// face-interior pixels showing the wrong face against the reference, and frame time.
#pragma once
#include <string>
#include <vector>

#include "report/report_common.hpp"

namespace pv {

// Rows of part "visibility": config "fixed24 classic" | "float32 classic" | "float32 reversed",
// input "gap 1e-4 at d=..." or "coincident squares"; share_above_1 is the share of
// wrong-face pixels (the two faces differ by far more than one level).
std::vector<BenchRow> run_visibility_bench(const BenchConfig& cfg);

}  // namespace pv
