// Times the effect analysis of a mesh or scene file outside any GL: the
// culling proof's orientation analysis, the coincident-faces check, and the
// two together on two threads (analyze_geometry, what render and the viewer
// run), the quick closed-surface proof that render uses above 200k faces, each in wall and process CPU
// milliseconds. The first call of each faults its arrays in fresh, as render's single call does; later calls
// reuse the freed memory. Usage: pv_analysis_time FILE [CALLS]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "geometry/closed_surface.hpp"
#include "geometry/orientation.hpp"
#include "analysis/coincident_faces.hpp"
#include "analysis/effects.hpp"
#include "io/scene_input.hpp"

namespace {

double cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) / 1e6;
}

template <class F>
void timed(const char* what, F f) {
  const double c0 = cpu_ms();
  const auto t0 = std::chrono::steady_clock::now();
  f();
  const double wall =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%-12s wall %8.1f ms  cpu %8.1f ms\n", what, wall, cpu_ms() - c0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: pv_analysis_time FILE [CALLS]\n");
    return 2;
  }
  const pv::Scene scene = pv::load_input_scene(argv[1], {});
  const int calls = argc > 2 ? std::atoi(argv[2]) : 2;
  std::printf("%zu faces\n", pv::scene_face_count(scene));
  for (int i = 0; i < calls; ++i) {
    timed("geometry", [&] { (void)pv::analyze_geometry(scene); });
    timed("orientation", [&] {
      for (const auto& o : scene.objects) (void)pv::analyze_orientation(o.mesh);
    });
    timed("coincident", [&] { (void)pv::find_coincident_faces(scene); });
    timed("quick proof", [&] {
      for (const auto& o : scene.objects) {
        const pv::ClosedSurfaceProof p = pv::prove_closed_outward(o.mesh);
        if (!p.proven) std::printf("  not proven: %s\n", p.why_not.c_str());
      }
    });
  }
  return 0;
}
