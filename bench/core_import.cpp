// Benchmark: the mesh readers on one thread and on two, alternating when run
// with --benchmark_enable_random_interleaving. The meshes are the benchmark
// spheres that bench/ab_binaries.py and bench/bench_vs_f3d.py keep with
// --meshes DIR, named by PV_BENCH_MESHES=DIR (sphere_<triangles>.<fmt>); each
// file is read into memory once, so only the parse is timed.
#include <cstdlib>
#include <limits>
#include <map>
#include <string>

#include <benchmark/benchmark.h>

#include "io/input_file.hpp"
#include "io/mesh_import.hpp"

namespace pv {
namespace {

void BM_ImportThreads(benchmark::State& st, const char* fmt, long triangles, int threads) {
  const char* dir = std::getenv("PV_BENCH_MESHES");
  if (!dir) return st.SkipWithError("set PV_BENCH_MESHES to a folder of benchmark spheres");
  static std::map<std::string, std::string> files;
  const std::string path = std::string(dir) + "/sphere_" + std::to_string(triangles) + "." + fmt;
  if (!files.count(path)) files[path] = read_input_file(path, kMaxMeshFileBytes, "mesh files");
  const std::size_t two_thread_min =
      threads == 2 ? kTwoThreadMinItems : std::numeric_limits<std::size_t>::max();
  std::size_t faces = 0;
  for (auto _ : st) {
    const PolygonMesh m = load_mesh_memory(files[path], fmt, path, nullptr, two_thread_min);
    faces = m.face_count();
    benchmark::DoNotOptimize(m.face_indices.data());
  }
  st.counters["Mtriangles/s"] =
      benchmark::Counter(double(faces) * double(st.iterations()) / 1e6, benchmark::Counter::kIsRate);
}

#define PV_IMPORT_BENCH(fmt, n)                                         \
  BENCHMARK_CAPTURE(BM_ImportThreads, fmt##_##n##_1thread, #fmt, n, 1)  \
      ->Unit(benchmark::kMillisecond)                                   \
      ->UseRealTime();                                                  \
  BENCHMARK_CAPTURE(BM_ImportThreads, fmt##_##n##_2threads, #fmt, n, 2) \
      ->Unit(benchmark::kMillisecond)                                   \
      ->UseRealTime()

PV_IMPORT_BENCH(obj, 200000);
PV_IMPORT_BENCH(obj, 1000000);
PV_IMPORT_BENCH(obj, 4000000);
PV_IMPORT_BENCH(obj, 10000000);
PV_IMPORT_BENCH(ply, 200000);
PV_IMPORT_BENCH(ply, 1000000);
PV_IMPORT_BENCH(ply, 4000000);
PV_IMPORT_BENCH(ply, 10000000);
PV_IMPORT_BENCH(stl, 200000);
PV_IMPORT_BENCH(stl, 1000000);
PV_IMPORT_BENCH(stl, 4000000);
PV_IMPORT_BENCH(stl, 10000000);

}  // namespace
}  // namespace pv
