// Depth format and mapping against the thin-gap and coincident hard cases.
#include "report/visibility_report.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/geometric.hpp>

#include "context/gl_context.hpp"
#include "gl/framebuffer.hpp"
#include "reference/image_compare.hpp"
#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"

namespace pv {
namespace {

SceneObject square(const char* name, glm::dvec3 c, glm::dvec3 u, glm::dvec3 v, double h, rgb colour) {
  SceneObject o;
  o.name = name;
  o.mesh.add_polygon(std::array{c - h * u - h * v, c + h * u - h * v, c + h * u + h * v, c - h * u + h * v});
  o.material.ambient = rgb(0.1);
  o.material.diffuse = colour;
  o.material.specular = rgb(0.3);
  o.material.shininess = 16;
  return o;
}

// Two squares tilted 35 degrees about y, the smaller one `gap` in front (gap 0: coincident).
Scene pair_scene(double d, double gap) {
  Scene s;
  s.has_camera = true;
  s.camera.eye = {0, 0, d};
  s.camera.fov_y_deg = 60;
  s.camera.near_plane = 1e-3;
  s.camera.far_plane = 4 * d;
  PhongLight l;
  l.position = {0.3 * d, 0.5 * d, d};
  l.ambient = rgb(0.3);
  s.lights.push_back(l);
  const double a = 35.0 * std::numbers::pi / 180.0;
  const glm::dvec3 u{std::cos(a), 0, -std::sin(a)}, v{0, 1, 0}, n = glm::cross(u, v);
  s.objects.push_back(square("back", glm::dvec3(0), u, v, 0.45 * d, rgb(0.1, 0.8, 0.2)));
  s.objects.push_back(
      square("front", gap * n + glm::dvec3(0.05 * d, 0, 0), u, v, 0.22 * d, rgb(0.9, 0.1, 0.1)));
  if (gap == 0.0) std::swap(s.objects[0], s.objects[1]);  // coincident: the small square listed first wins
  return s;
}

struct Setup {
  const char* name;
  DepthFormat format;
  DepthMapping mapping;
};

BenchRow measure(Renderer& r, const Scene& s, const ReferenceImage& ref, const BenchConfig& cfg,
                 const Setup& setup) {
  using clock = std::chrono::steady_clock;
  gl::OffscreenFramebuffer fb(cfg.width, cfg.height, 0, false, setup.format);
  r.set_depth_mapping(setup.mapping);
  fb.bind_for_drawing();
  r.draw(s, s.camera, cfg.width, cfg.height);  // compiles the variants
  gl::finish();
  std::vector<double> ns;
  for (int f = 0; f < cfg.frames; ++f) {
    const auto t0 = clock::now();
    r.draw(s, s.camera, cfg.width, cfg.height);
    gl::finish();
    ns.push_back(std::chrono::duration<double, std::nano>(clock::now() - t0).count());
  }
  BenchRow row = bench_row("visibility", setup.name, "");
  row.time_ns = median_of(ns);
  row.time_lo_ns = ns.front();
  row.time_hi_ns = ns.back();
  const ImageErrorStats st = compare_to_reference(ref, fb.read_rgb8());
  row.samples = st.pixels;
  row.err_max = st.max_error;
  row.err_rms = st.rmse;
  row.share_above_1 = st.share_above_1;
  const RenderStats& rs = r.stats();
  if (rs.depth.setup.mapping != setup.mapping || rs.depth.setup.format != setup.format)
    row.note = "not available";
  return row;
}

}  // namespace

std::vector<BenchRow> run_visibility_bench(const BenchConfig& cfg) {
  auto context = create_offscreen_context(parse_backend(cfg.backend), 16, 16);
  auto renderer = std::make_unique<Renderer>(context->loader());
  const Setup setups[] = {{"fixed24 classic", DepthFormat::Fixed24, DepthMapping::Classic},
                          {"float32 classic", DepthFormat::Float32, DepthMapping::Classic},
                          {"float32 reversed", DepthFormat::Float32, DepthMapping::Reversed}};
  std::vector<std::pair<std::string, Scene>> scenes;
  for (double d : {1.0, 10.0, 100.0, 1e3, 1e4}) {
    char name[48];
    std::snprintf(name, sizeof name, "gap 1e-4 at d=%g", d);
    scenes.emplace_back(name, pair_scene(d, 1e-4 * d));
  }
  // A thin gap at a wide near/far ratio: below a 24-bit classic buffer's resolution at 50.
  Scene thin = pair_scene(50.0, 5e-3);
  thin.camera.near_plane = 0.01;
  thin.camera.far_plane = 1e4;
  scenes.emplace_back("gap 0.005 at d=50 near 0.01 far 1e4", thin);
  scenes.emplace_back("coincident squares", pair_scene(3.0, 0.0));
  std::vector<BenchRow> rows;
  for (const auto& [name, scene] : scenes) {
    const ReferenceImage ref = render_reference(scene, cfg.width, cfg.height);
    context->make_current();
    renderer->upload(scene);
    for (const Setup& setup : setups) {
      BenchRow row = measure(*renderer, scene, ref, cfg, setup);
      row.input = name;
      rows.push_back(row);
    }
  }
  renderer.reset();  // GL objects go before the context
  mark_dominated(
      rows, [](const BenchRow& r) { return r.input; }, [](const BenchRow& r) { return r.share_above_1; });
  return rows;
}

}  // namespace pv
