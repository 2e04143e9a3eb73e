// The shadows bench: the exact method (stencil shadow volumes) against shadow
// maps of several sizes, with and without PCF, on a sphere over a floor of
// growing triangle counts: misclassified pixels and RMSE against the reference,
// and frame time.
#pragma once
#include <vector>

#include "report/report_common.hpp"

namespace pv {

// Rows of part "shadows": config "exact" or "map 2048" / "map 2048 pcf 3", input
// "sphere of N triangles"; share_above_1 is the share of geometry pixels whose
// lit / shadowed / facing-away class differs from the reference's shadow rays.
std::vector<BenchRow> run_shadow_bench(const BenchConfig& cfg);

}  // namespace pv
