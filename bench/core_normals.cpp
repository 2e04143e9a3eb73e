// Benchmarks: face normals per method (1M triangles, n-gons), the flat
// vertex-buffer build, and OBJ import of a generated 1M-triangle file.
#include <cmath>
#include <cstdio>
#include <string>

#include <benchmark/benchmark.h>

#include "geometry/face_normals.hpp"
#include "geometry/face_cut.hpp"
#include "geometry/flat_vertex_buffer.hpp"
#include "io/mesh_import.hpp"
#include "bench_meshes.hpp"

namespace pv {
namespace {

using bench::grid;
using bench::octagons;

const PolygonMesh& triangles_1m() {
  static const PolygonMesh m = grid(708, false);  // 1,002,528 triangles
  return m;
}

void BM_FaceNormals(benchmark::State& st, const PolygonMesh& m, NormalMethod method) {
  for (auto _ : st) benchmark::DoNotOptimize(face_normals(m, method));
  st.counters["faces/s"] =
      benchmark::Counter(double(m.face_count()) * double(st.iterations()), benchmark::Counter::kIsRate);
}

void BM_FlatBuffer(benchmark::State& st, const PolygonMesh& m) {
  FlatVertexBuffer buf;
  build_flat_vertex_buffer(m, {100, 0, 0}, buf);  // warm: later builds reuse the storage
  for (auto _ : st) {
    build_flat_vertex_buffer(m, {100, 0, 0}, buf);
    benchmark::DoNotOptimize(buf.vertices.data());
  }
  st.counters["triangles/s"] =
      benchmark::Counter(double(buf.triangle_count()) * double(st.iterations()), benchmark::Counter::kIsRate);
}

void BM_FlatBufferCold(benchmark::State& st) {
  for (auto _ : st) {
    FlatVertexBuffer buf;
    build_flat_vertex_buffer(triangles_1m(), {100, 0, 0}, buf);
    benchmark::DoNotOptimize(buf.vertices.data());
  }
  st.counters["triangles/s"] = benchmark::Counter(
      double(triangles_1m().face_count()) * double(st.iterations()), benchmark::Counter::kIsRate);
}

// The indexed upload's cut (render's single frame): triangles with their
// face's normal, on two threads. On a triangle mesh it does the triangle
// path's own work (a normal per triangle, the indices copied), so the rates
// compare polygons with triangles directly (quads_1m's folded quads are
// refused: they take the flat buffer's general path).
void BM_CutFaces(benchmark::State& st, const PolygonMesh& m) {
  CutTriangles cut;
  for (auto _ : st) {
    if (!cut_faces(m, cut)) st.SkipWithError("a face refused");
    benchmark::DoNotOptimize(cut.corners.get());
  }
  st.counters["triangles/s"] =
      benchmark::Counter(double(cut.count) * double(st.iterations()), benchmark::Counter::kIsRate);
}

// A 1M-triangle OBJ written like common exporters: "v %.6f" lines, "f a b c".
const std::string& obj_1m() {
  static const std::string text = [] {
    const PolygonMesh& m = triangles_1m();
    std::string s;
    char line[96];
    for (const auto& p : m.positions)
      s.append(line, std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", p.x, p.y, p.z));
    for (std::size_t f = 0; f < m.face_count(); ++f) {
      const auto i = m.face(f);
      s.append(line, std::snprintf(line, sizeof line, "f %u %u %u\n", i[0] + 1, i[1] + 1, i[2] + 1));
    }
    return s;
  }();
  return text;
}

void BM_ObjImport(benchmark::State& st) {
  const std::string& text = obj_1m();
  for (auto _ : st) benchmark::DoNotOptimize(load_mesh_memory(text, "obj", "bench.obj"));
  st.counters["MB"] = double(text.size()) / 1e6;
  st.counters["faces/s"] = benchmark::Counter(double(triangles_1m().face_count()) * double(st.iterations()),
                                              benchmark::Counter::kIsRate);
}

const PolygonMesh& quads_1m() {
  static const PolygonMesh m = grid(1000, true);
  return m;
}
const PolygonMesh& smooth_quads_1m() {
  static const PolygonMesh m = grid(1000, true, false);
  return m;
}
const PolygonMesh& octagons_250k() {
  static const PolygonMesh m = octagons(250000);
  return m;
}

#define PV_METHOD_BENCH(name, mesh, method) \
  BENCHMARK_CAPTURE(BM_FaceNormals, name, mesh(), NormalMethod::method)->Unit(benchmark::kMillisecond)

PV_METHOD_BENCH(tri1m_triangle_float, triangles_1m, TriangleFloat);
PV_METHOD_BENCH(tri1m_triangle_double, triangles_1m, TriangleDouble);
PV_METHOD_BENCH(tri1m_triangle_kahan, triangles_1m, TriangleKahan);
PV_METHOD_BENCH(tri1m_newell_float, triangles_1m, NewellFloat);
PV_METHOD_BENCH(tri1m_newell_double, triangles_1m, NewellDouble);
PV_METHOD_BENCH(quad1m_triangle_float, quads_1m, TriangleFloat);
PV_METHOD_BENCH(quad1m_newell_double, quads_1m, NewellDouble);
PV_METHOD_BENCH(oct250k_triangle_float, octagons_250k, TriangleFloat);
PV_METHOD_BENCH(oct250k_newell_double, octagons_250k, NewellDouble);
// Wall-clock rates: the triangle path runs a second thread.
BENCHMARK_CAPTURE(BM_FlatBuffer, tri1m, triangles_1m())->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_FlatBuffer, quad1m, quads_1m())->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_FlatBuffer, quad1m_smooth, smooth_quads_1m())
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_FlatBuffer, oct250k, octagons_250k())->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FlatBufferCold)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_CutFaces, tri1m, triangles_1m())->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_CutFaces, quad1m_smooth, smooth_quads_1m())
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_CutFaces, oct250k, octagons_250k())->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ObjImport)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace pv
