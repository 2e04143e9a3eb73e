// What each lighting term and light type costs per frame (specialised variant
// against the version 1 scene and against the full shader, one frame of each per
// iteration), and the seed's fixed-function approximations (Blinn, infinite
// viewer, per-vertex) against the lecture's formula: image error and frame time.
#include <benchmark/benchmark.h>

#include <string>

#include "gl_legacy.hpp"
#include "gl_pv_frame.hpp"
#include "reference/image_compare.hpp"
#include "reference/reference_renderer.hpp"

namespace pv::bench {
namespace {

FrameOptions full_shader() {
  FrameOptions o;
  o.full_shader = true;
  return o;
}

// The sphere scene with one term or light type of version 2 switched on.
Scene with_caster(Scene s, int which) {
  PhongLight& l = s.lights[0];
  const glm::dvec3 at_sphere = -l.position;  // the light looks at the sphere's centre
  switch (which) {
    case 1:
      l.attenuation = {1, 0.05, 0.01};
      break;
    case 2:
      l.type = LightType::Spot, l.direction = at_sphere, l.cutoff_deg = 8, l.spot_exponent = 8;
      break;
    case 3:
      l.type = LightType::Directional, l.direction = at_sphere;
      break;
    case 4:
      s.objects[0].material.emission = rgb(0.1), s.ambient = rgb(0.2);
      break;
    case 5:
      s.render.specular_model = SpecularModel::Blinn;
      break;
    default:
      break;
  }
  return s;
}
const char* const kCasterNames[] = {"point",       "attenuation",      "spot",
                                    "directional", "emission_ambient", "blinn"};

void BM_LightCasterCost(benchmark::State& state) {
  const Scene base = sphere_scene(std::size_t(state.range(0)), 0.5);
  PvFrame pv(OffscreenBackend::OSMesa, base);
  std::vector<Scene> scenes;
  for (int k = 0; k < 6; ++k) scenes.push_back(with_caster(base, k));
  for (const Scene& s : scenes) {  // compile and generate code outside the timing
    pv.draw(s, {});
    pv.draw(s, full_shader());
  }
  std::vector<std::vector<double>> spec(6), full(6);
  for (auto _ : state)
    for (int k = 0; k < 6; ++k) {
      spec[k].push_back(pv.draw(scenes[k], {}));
      full[k].push_back(pv.draw(scenes[k], full_shader()));
    }
  const double base_ms = median(spec[0]);
  state.counters["point_ms"] = base_ms;
  state.counters["full_ms"] = median(full[0]);
  for (int k = 1; k < 6; ++k) {
    const std::string n = kCasterNames[k];
    state.counters[n + "_ms"] = median(spec[k]);
    state.counters[n + "_over_point"] = median(spec[k]) / base_ms;
    state.counters[n + "_full_over_specialised"] = median(full[k]) / median(spec[k]);
  }
  state.SetLabel("1280x720, OSMesa; _over_point: the specialised frame against the version 1 point light");
}
BENCHMARK(BM_LightCasterCost)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);

// Each approximation's image against the reference renderer (double, the
// lecture's R.V per fragment, viewer at E), on face interiors, and its frame time.
void BM_FixedFunctionApproximations(benchmark::State& state) {
  const Scene s = sphere_scene(std::size_t(state.range(0)), 0.5);
  const ReferenceImage ref = render_reference(s, kW, kH);
  const std::vector<std::uint8_t> mask = interior_mask(ref.face_id, kW, kH);
  Scene blinn = s, vertex = s, both = s;
  blinn.render.specular_model = SpecularModel::Blinn;
  vertex.render.shading = ShadingFrequency::Vertex;
  both.render.specular_model = SpecularModel::Blinn;
  both.render.shading = ShadingFrequency::Vertex;
  const std::vector<std::pair<const char*, const Scene*>> pv_rows{
      {"formula", &s}, {"blinn", &blinn}, {"per_vertex", &vertex}, {"blinn_per_vertex", &both}};
  PvFrame pv(OffscreenBackend::OSMesa, s);
  LegacyRenderer local(kW, kH), infinite(kW, kH);
  infinite.set_local_viewer(false);
  std::vector<std::vector<double>> ms(pv_rows.size() + 2);
  std::vector<std::vector<std::uint8_t>> images(pv_rows.size() + 2);
  for (const auto& r : pv_rows) pv.draw(*r.second, {});
  local.draw(s);
  infinite.draw(s);
  for (auto _ : state) {
    for (std::size_t k = 0; k < pv_rows.size(); ++k) {
      ms[k].push_back(pv.draw(*pv_rows[k].second, {}));
      images[k] = pv.read_rgb8();
    }
    ms[pv_rows.size()].push_back(local.draw(s));
    ms[pv_rows.size() + 1].push_back(infinite.draw(s));
  }
  for (std::size_t k = 0; k < 2; ++k) {  // OSMesa's RGBA rows from the bottom -> RGB from the top
    const auto& px = (k == 0 ? local : infinite).rgba();
    auto& out = images[pv_rows.size() + k];
    out.resize(std::size_t(kW) * kH * 3);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        for (int c = 0; c < 3; ++c)
          out[(std::size_t(y) * kW + x) * 3 + c] = px[(std::size_t(kH - 1 - y) * kW + x) * 4 + c];
  }
  const char* names[] = {"formula",          "blinn",        "per_vertex",
                         "blinn_per_vertex", "legacy_local", "legacy_infinite"};
  for (std::size_t k = 0; k < images.size(); ++k) {
    const ImageErrorStats e = compare_rgb8(images[k], ref.rgb8, mask, kW, kH);
    const std::string n = names[k];
    state.counters[n + "_max"] = e.max_error;
    state.counters[n + "_rmse"] = e.rmse;
    state.counters[n + "_ms"] = median(ms[k]);
    state.counters[n + "_over_formula"] = median(ms[k]) / median(ms[0]);
    state.counters["compared_pixels"] = double(e.pixels);  // face interiors: few when triangles are small
  }
  state.SetLabel(
      "levels against the reference renderer; legacy = immediate mode, fixed-function (Blinn, per vertex)");
}
BENCHMARK(BM_FixedFunctionApproximations)
    ->Arg(2000)
    ->Arg(10000)
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pv::bench
