// What shadows cost on llvmpipe (OSMesa, 1280x720): a UV sphere over a floor
// with the exact method (stencil shadow volumes) against the same frame without
// shadows, alternating; and what the proofs that skip a pass cost against the
// pass they save (the sphere alone: closed and convex, its pass is skipped).
#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <vector>

#include "gl_pv_frame.hpp"
#include "analysis/effects.hpp"
#include "analysis/shadow_analysis.hpp"

namespace pv::bench {
namespace {

Scene sphere_over_floor(std::size_t triangles, bool with_floor) {
  Scene s = sphere_scene(triangles, 0.5);
  s.render.shadows = true;
  s.has_camera = true;
  s.camera.eye = {0, -3.5, 3};
  s.camera.target = {0, 0, -0.6};
  s.camera.up = {0, 0, 1};
  s.camera.fov_y_deg = 60;
  s.camera.near_plane = 0.05;
  s.camera.far_plane = 50;
  s.lights[0].position = {1, -1, 4};
  if (with_floor) {
    SceneObject floor;
    floor.name = "floor";
    const std::array<glm::dvec3, 4> q{glm::dvec3{-4, -4, -1.6}, {4, -4, -1.6}, {4, 4, -1.6}, {-4, 4, -1.6}};
    floor.mesh.add_polygon(q);
    floor.material = s.objects[0].material;
    s.objects.push_back(floor);
  }
  return s;
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The exact method's frame against the frame without shadows.
void BM_ExactShadowCost(benchmark::State& state) {
  Scene on = sphere_over_floor(std::size_t(state.range(0)), true);
  Scene off = on;
  off.render.shadows = false;
  PvFrame pv(OffscreenBackend::OSMesa, on);
  // Compile and generate code outside the timing; the draw-chunk rounds pass.
  PvFrame::settle([&] { pv.draw(on, {}), pv.draw(off, {}); });
  if (!pv.stats().effects.shadow_passes.empty()) state.SkipWithError("shadows off ran a pass");
  std::vector<double> a, b;
  for (auto _ : state) {
    a.push_back(pv.draw(off, {}));
    b.push_back(pv.draw(on, {}));
  }
  if (!pv.stats().effects.shadows) state.SkipWithError("the sphere over the floor ran no shadow pass");
  state.counters["no_shadows_ms"] = median(a);
  state.counters["exact_ms"] = median(b);
  state.counters["triangles"] = double(pv.stats().triangles);
}
BENCHMARK(BM_ExactShadowCost)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);

// The proofs (facts once per upload, decision per frame) against the pass they save.
void BM_ShadowProofCost(benchmark::State& state) {
  const Scene alone = sphere_over_floor(std::size_t(state.range(0)), false);
  std::vector<double> facts_ms, decide_ms, pass_ms;
  GeometryFacts g;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    g = analyze_geometry(alone);  // includes the orientation analysis the culling proof needs anyway
    facts_ms.push_back(g.shadow.ms);
    const auto t1 = std::chrono::steady_clock::now();
    const auto d = decide_shadow_passes(alone, g.shadow, alone.camera.eye);
    decide_ms.push_back(ms_since(t1));
    benchmark::DoNotOptimize(d);
    (void)t0;
  }
  const auto d = decide_shadow_passes(alone, g.shadow, alone.camera.eye);
  if (d.empty() || d[0].simulate)
    state.SkipWithError(("the sphere's pass was not skipped: " + d[0].reason).c_str());
  {  // the pass it saves: the sphere's frame with the pass forced (the full shader runs every pass)
    PvFrame pv(OffscreenBackend::OSMesa, alone);
    FrameOptions full;
    full.full_shader = true;
    Scene off = alone;
    off.render.shadows = false;
    PvFrame::settle([&] { pv.draw(alone, full), pv.draw(off, full); });
    std::vector<double> with, without;
    for (int i = 0; i < 3; ++i) {
      with.push_back(pv.draw(alone, full));
      without.push_back(pv.draw(off, full));
    }
    pass_ms.push_back(median(with) - median(without));
  }
  state.counters["facts_ms"] = median(facts_ms);
  state.counters["decide_ms"] = median(decide_ms);
  state.counters["pass_saved_ms"] = median(pass_ms);
}
BENCHMARK(BM_ShadowProofCost)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pv::bench
