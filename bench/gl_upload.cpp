// The upload that keeps the mesh (the viewer's), whole on llvmpipe: polygon
// meshes cut and sent indexed against the same polygons fanned into a
// triangle mesh beforehand (the same positions and triangles), and the
// octagons through the flat vertex buffer as they went before; one upload of
// each per iteration, in turn.
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <vector>

#include "bench_meshes.hpp"
#include "gl_pv_frame.hpp"
#include "render/gpu_mesh.hpp"

namespace pv::bench {
namespace {

// The mesh's faces fanned as (0, i, i + 1): a triangle mesh of the same positions.
PolygonMesh fanned(const PolygonMesh& m) {
  PolygonMesh t;
  t.positions = m.positions;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const auto c = m.face(f);
    for (std::size_t i = 1; i + 1 < c.size(); ++i) {
      const std::uint32_t tri[3] = {c[0], c[i], c[i + 1]};
      t.add_face(tri);
    }
  }
  return t;
}

void BM_KeptUpload(benchmark::State& state) {
  const Scene tiny = sphere_scene(200, 0.5);
  PvFrame pv(OffscreenBackend::OSMesa, tiny);
  pv.draw(tiny, {});  // its context current, GL loaded
  const PolygonMesh octs = octagons(250000), quads = grid(1000, true, false);
  const PolygonMesh meshes[4] = {octs, fanned(octs), quads, fanned(quads)};
  const char* names[5] = {"octagons", "octagons_as_triangles", "quads", "quads_as_triangles",
                          "octagons_flat"};
  constexpr int kUploads = 5;
  std::vector<double> t[kUploads], cpu[kUploads];
  bool as_expected = true;
  int turn = 0;
  for (auto _ : state) {
    for (int k = 0; k < kUploads; ++k) {
      const int i = (turn + k) % kUploads;
      const PolygonMesh& m = meshes[i == 4 ? 0 : i];
      UploadTimings u;
      const auto t0 = std::chrono::steady_clock::now();
      GpuMesh g(m, glm::dvec3(0.0), u, {.index_polygons = i != 4});
      glFinish();
      t[i].push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      cpu[i].push_back(u.normals_ms);
      as_expected = as_expected && g.indexed() == (i != 4) &&
                    g.triangle_count() == m.face_indices.size() - 2 * m.face_count();
    }
    ++turn;
  }
  if (!as_expected) state.SkipWithError("an upload did not go up as intended");
  for (int i = 0; i < kUploads; ++i) {
    state.counters[std::string(names[i]) + "_ms"] = median(t[i]);
    state.counters[std::string(names[i]) + "_cpu_ms"] = median(cpu[i]);  // normals, cut or flat buffer
  }
  // The polygons' time over their triangles' (the same triangles): 1 or less is the triangle path's speed.
  state.counters["octagons_over_triangles"] = median(t[0]) / median(t[1]);
  state.counters["quads_over_triangles"] = median(t[2]) / median(t[3]);
  state.counters["octagons_flat_over_indexed"] = median(t[4]) / median(t[0]);
}
BENCHMARK(BM_KeptUpload)->Iterations(15)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pv::bench
