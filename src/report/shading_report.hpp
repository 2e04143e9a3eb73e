// The shading part of the report: per-face, per-vertex and per-fragment
// Phong with and without MSAA, and Blinn per vertex and per fragment (the
// fixed-function approximation), timed on the GPU path, against the reference (R.V).
#pragma once
#include <string>
#include <vector>

#include "report/report_common.hpp"
#include "scene/scene.hpp"

namespace pv {

struct ShadingBenchResult {
  std::vector<BenchRow> rows;
  std::string gl_description;  // the context that was timed
  std::string backend;
  std::vector<std::string> notes;  // e.g. "MSAA 4x unavailable: got 0 samples"
};

// A UV sphere of radius 1 with 4 rings (rings - 1) triangles, lit from the
// upper right, its own camera; shininess is set per configuration.
Scene bench_sphere_scene(int rings);

// Throws GlContextError when no offscreen context can be created.
ShadingBenchResult run_shading_bench(const BenchConfig& cfg);

}  // namespace pv
