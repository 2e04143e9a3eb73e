// libFuzzer target: the render pipeline on small inputs, without GL: a scene
// (JSON), a mesh file it may name as "m.obj", and a --set; then the drawing
// range check, the flat vertex buffer the GPU would get, the quick culling
// proof against the full orientation analysis, the effect analysis,
// an 8x6 reference render and a probe. Input: scene \x01 mesh bytes \x02 --set.
// Any exception other than InputError, a NaN or Inf in a pixel, any crash,
// leak or hang is a finding.
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "geometry/closed_surface.hpp"
#include "geometry/flat_vertex_buffer.hpp"
#include "geometry/orientation.hpp"
#include "geometry/exact_weld.hpp"
#include "reference/probe.hpp"
#include "reference/reference_renderer.hpp"
#include "analysis/effects.hpp"
#include "base/input_error.hpp"
#include "scene/render_limits.hpp"
#include "io/scene_json.hpp"

namespace {

// A folder of this process for the mesh file the scene may name.
const std::string& fuzz_dir() {
  static const std::string dir = [] {
    std::string d = "/tmp/pv_fuzz_pipeline_" + std::to_string(::getpid());
    std::remove((d + "/m.obj").c_str());
    ::mkdir(d.c_str(), 0700);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size), mesh, set;
  if (const auto a = text.find('\x01'); a != std::string::npos) {
    mesh = text.substr(a + 1);
    text.resize(a);
    if (const auto b = mesh.find('\x02'); b != std::string::npos) {
      set = mesh.substr(b + 1);
      mesh.resize(b);
    }
  }
  const std::string dir = fuzz_dir();
  if (FILE* f = std::fopen((dir + "/m.obj").c_str(), "wb")) {
    std::fwrite(mesh.data(), 1, mesh.size(), f);
    std::fclose(f);
  }
  try {
    std::vector<pv::SceneOverride> overrides;
    if (!set.empty()) overrides.push_back(pv::parse_override(set));
    pv::Scene s = pv::load_scene_json(text, "fuzz.json", dir, overrides);
    pv::check_render_ranges(s);
    for (const auto& o : s.objects) {
      pv::FlatVertexBuffer buf;
      pv::build_flat_vertex_buffer(o.mesh, glm::dvec3(0.0), buf);
    }
    for (const auto& o : s.objects) {
      // The quick culling proof never proves what the full analysis rejects,
      // where every position is distinct (the full one welds equal positions).
      const pv::ClosedSurfaceProof quick = pv::prove_closed_outward(o.mesh, false, 2);
      const bool distinct = pv::weld_exact_positions(o.mesh.positions).identity();
      if (quick.proven && distinct && !pv::analyze_orientation(o.mesh).closed_consistent_outward)
        __builtin_trap();
    }
    pv::analyze_effects(s);
    pv::ReferenceOptions opt;
    opt.threads = 1;
    const pv::ReferenceImage img = pv::render_reference(s, 8, 6, opt);
    for (const auto& v : img.linear)
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) __builtin_trap();
    const pv::SceneRaycaster rc(s);
    const pv::PixelProbe p = pv::probe_pixel(s, rc, 8, 6, 4, 3);
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(p.total[c])) __builtin_trap();
  } catch (const pv::InputError&) {}
  return 0;
}
