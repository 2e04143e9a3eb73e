// Per-frame benchmarks on llvmpipe, measured side by side and alternating:
// the seed's legacy frame against phongview's, and specialised against full shader.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "gl/framebuffer.hpp"
#include <cstdlib>

#include "gl_legacy.hpp"
#include "gl_pv_frame.hpp"
#include "render/gpu_mesh.hpp"
#include "render/png_write.hpp"
#include "geometry/uv_sphere.hpp"
#include "render/renderer.hpp"
#include "gl/gl.hpp"

namespace pv::bench {
namespace {

FrameOptions full() {
  FrameOptions o;
  o.full_shader = true;
  return o;
}

// Each iteration runs draw(0) .. draw(n - 1), starting one later than the
// iteration before: whichever frame follows another pays for its caches (and,
// across contexts, the switch), so no frame always comes first.
template <class Draw>
void in_rotating_order(benchmark::State& state, int n, Draw draw) {
  int turn = 0;
  for (auto _ : state) {
    for (int k = 0; k < n; ++k) draw((turn + k) % n);
    ++turn;
  }
}

// One triangle removed: the sphere is open, so nothing may be culled.
void open_up(Scene& scene) {
  PolygonMesh& m = scene.objects[0].mesh;
  m.face_indices.resize(m.face_indices.size() - 3);
  m.face_offsets.pop_back();
}

// Legacy immediate mode vs phongview (specialised, culling where proven) vs
// phongview's full shader (no culling), on OSMesa, one frame of each per iteration.
// open_mesh: the sphere less one triangle, so phongview's own frame is unculled too.
void BM_LegacyVsPhongview(benchmark::State& state) {
  Scene scene = sphere_scene(std::size_t(state.range(0)), 0.5);
  if (state.range(1) != 0) open_up(scene);
  LegacyRenderer legacy(kW, kH);
  PvFrame pv(OffscreenBackend::OSMesa, scene);
  // Compile and generate code outside the timing, and let the renderer's draw-chunk
  // rounds pass (one for culled frames, one for the others).
  PvFrame::settle([&] { pv.draw(scene, full()), pv.draw(scene, {}); });
  legacy.draw(scene);
  std::vector<double> l, p, f;
  std::size_t p_chunk = 0, f_chunk = 0;
  const bool culls = pv.stats().effects.cull_back_faces;  // of the specialised draw
  in_rotating_order(state, 3, [&](int i) {
    if (i == 0) l.push_back(legacy.draw(scene));
    else if (i == 1) p.push_back(pv.draw(scene, {})), p_chunk = pv.stats().draw_chunk;
    else f.push_back(pv.draw(scene, full())), f_chunk = pv.stats().draw_chunk;
  });
  {  // a baseline that drew nothing (GL calls served by the wrong library) would be absurdly fast
    const auto& px = legacy.rgba();
    const std::size_t centre = (std::size_t(kH / 2) * kW + kW / 2) * 4;
    if (px.size() <= centre || (px[centre] == px[0] && px[centre + 1] == px[1] && px[centre + 2] == px[2]))
      state.SkipWithError("the legacy baseline drew nothing at the centre of the image");
  }
  if (const char* dump = std::getenv("PV_BENCH_DUMP")) {  // look at what the baseline drew
    const auto& px = legacy.rgba();
    std::vector<std::uint8_t> rgb(std::size_t(kW) * kH * 3);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        for (int c = 0; c < 3; ++c)
          rgb[(std::size_t(kH - 1 - y) * kW + x) * 3 + c] = px[(std::size_t(y) * kW + x) * 4 + c];
    write_png(dump, kW, kH, 3, rgb.data());
  }
  state.counters["legacy_ms"] = median(l);
  state.counters["pv_ms"] = median(p);
  state.counters["pv_unculled_ms"] = median(f);
  state.counters["legacy_over_pv"] = median(l) / median(p);
  state.counters["legacy_over_pv_unculled"] = median(l) / median(f);
  state.counters["pv_chunk"] = double(p_chunk);  // the draw chunks the rounds chose
  state.counters["pv_unculled_chunk"] = double(f_chunk);
  state.SetLabel(culls ? "pv culls back faces (proven)" : "pv does not cull");
}
BENCHMARK(BM_LegacyVsPhongview)
    ->Args({1000000, 0})
    ->Args({1000000, 1})
    ->Iterations(9)
    ->Unit(benchmark::kMillisecond);

// The pulled corners' positions: one RGB32F texel per vertex (GL 4.0) against
// three R32F texels (the fallback), the unculled full-shader frame of each in
// turn, and their images compared.
void BM_PulledPositions(benchmark::State& state) {
  Scene scene = sphere_scene(std::size_t(state.range(0)), 0.5);
  open_up(scene);
  PvFrame three(OffscreenBackend::OSMesa, scene, [](DriverProfile& d) { d.rgb32_positions = false; });
  PvFrame one(OffscreenBackend::OSMesa, scene);
  PvFrame::settle([&] { three.draw(scene, full()), one.draw(scene, full()); });
  if (three.stats().variant.find("PV_PULL_RGB32=0") == std::string::npos ||
      one.stats().variant.find("PV_PULL_RGB32=1") == std::string::npos) {
    state.SkipWithError("the two frames did not use the two layouts");
    return;
  }
  std::vector<double> a, b;
  in_rotating_order(state, 2, [&](int i) { (i ? b : a).push_back((i ? one : three).draw(scene, full())); });
  if (three.read_rgb8() != one.read_rgb8()) state.SkipWithError("the two layouts drew different images");
  state.counters["three_texels_ms"] = median(a);
  state.counters["one_texel_ms"] = median(b);
  state.counters["three_over_one"] = median(a) / median(b);
}
BENCHMARK(BM_PulledPositions)->Arg(1000000)->Iterations(15)->Unit(benchmark::kMillisecond);

// Triangles per flushed draw call: the unculled full-shader frame of one
// upload drawn in turn with each chunk size (the last: one call, no flush).
void BM_DrawChunks(benchmark::State& state) {
  Scene scene = sphere_scene(std::size_t(state.range(0)), 0.5);
  open_up(scene);
  PvFrame pv(OffscreenBackend::OSMesa, scene);
  const std::size_t sizes[] = {16384, 32768, 65536, 262144, std::size_t(1) << 40};
  constexpr int kSizes = 5;
  std::vector<double> t[kSizes];
  // Each size held by the driver profile in turn.
  auto hold = [&](std::size_t chunk) {
    DriverProfile d = pv.renderer().driver();
    d.tune_draw_chunk = false;
    d.draw_chunk = chunk;
    pv.renderer().set_driver(d);
  };
  for (std::size_t c : sizes) hold(c), pv.draw(scene, full());
  in_rotating_order(state, kSizes, [&](int i) {
    hold(sizes[i]);
    t[i].push_back(pv.draw(scene, full()));
  });
  const char* names[] = {"c16k_ms", "c32k_ms", "c64k_ms", "c256k_ms", "one_call_ms"};
  for (int i = 0; i < kSizes; ++i) state.counters[names[i]] = median(t[i]);
}
BENCHMARK(BM_DrawChunks)->Arg(1000000)->Arg(4000000)->Iterations(10)->Unit(benchmark::kMillisecond);

// No specular anywhere: the specialised variant against the full shader.
// open_mesh: one triangle removed, so neither culls and only the terms differ.
// The 2000-triangle sphere has large triangles: the frame is fragment-bound.
void BM_Specialisation(benchmark::State& state) {
  Scene scene = sphere_scene(std::size_t(state.range(0)), 0.0);
  const bool open_mesh = state.range(1) != 0;
  if (open_mesh) open_up(scene);
  PvFrame pv(OffscreenBackend::OSMesa, scene);
  PvFrame::settle([&] { pv.draw(scene, {}), pv.draw(scene, full()); });
  std::vector<double> s, f;
  for (auto _ : state) {
    s.push_back(pv.draw(scene, {}));
    f.push_back(pv.draw(scene, full()));
  }
  state.counters["specialised_ms"] = median(s);
  state.counters["full_ms"] = median(f);
  state.counters["full_over_specialised"] = median(f) / median(s);
  state.SetLabel(open_mesh ? "terms only (open mesh, no culling)" : "terms and culling");
}
BENCHMARK(BM_Specialisation)
    ->Args({1000000, 0})
    ->Args({1000000, 1})
    ->Args({2000, 1})
    ->Iterations(15)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pv::bench

BENCHMARK_MAIN();
