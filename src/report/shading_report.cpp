// The shading bench: frame time (median of N glFinish-bounded frames) and
// error in levels on face interiors against the reference renderer.
#include "report/shading_report.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>

#include "context/gl_context.hpp"
#include "geometry/uv_sphere.hpp"
#include "gl/framebuffer.hpp"
#include "reference/image_compare.hpp"
#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"

namespace pv {

Scene bench_sphere_scene(int rings) {
  Scene s;
  s.has_camera = true;
  s.camera.eye = {0, 0, 3.4};
  s.camera.near_plane = 0.1;
  s.camera.far_plane = 20;
  PhongLight l;
  l.position = {2.5, 2.5, 5};
  l.ambient = rgb(0.2);
  s.lights.push_back(l);
  SceneObject o;
  o.name = "sphere";
  // Poles at theta = 0 and pi, rings - 1 circles between, 2 * rings points on each.
  o.mesh = uv_sphere(std::size_t(rings - 1), std::size_t(2 * rings));
  o.material.diffuse = rgb(0.7, 0.45, 0.3);
  o.material.specular = rgb(0.6);
  s.objects.push_back(std::move(o));
  return s;
}

namespace {

struct ShadingConfig {
  ShadingFrequency freq;
  int msaa;
  SpecularModel model = SpecularModel::Phong;  // Blinn: the fixed-function pipeline's half vector
};

const char* freq_name(ShadingFrequency f) {
  switch (f) {
    case ShadingFrequency::Face:
      return "per-face";
    case ShadingFrequency::Vertex:
      return "per-vertex";
    case ShadingFrequency::Fragment:
      return "per-fragment";
  }
  return "?";
}

std::string exponent_label(double a) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "a=%g", a);
  return buf;
}

// The pixels compared: face interiors, or for a finely tessellated mesh
// (faces of a pixel or two, where no 3x3 block holds one face) object
// interiors, which still leave out silhouettes and overlaps.
std::vector<std::uint8_t> comparison_mask(const Scene& scene, const ReferenceImage& ref, bool by_object) {
  if (!by_object) return interior_mask(ref.face_id, ref.width, ref.height);
  std::vector<std::int64_t> first_face;  // global id of each object's face 0
  std::int64_t n = 0;
  for (const auto& o : scene.objects) {
    first_face.push_back(n);
    n += static_cast<std::int64_t>(o.mesh.face_count());
  }
  std::vector<std::int64_t> object_id(ref.face_id.size(), -1);
  for (std::size_t p = 0; p < object_id.size(); ++p)
    if (ref.face_id[p] >= 0)
      object_id[p] =
          std::upper_bound(first_face.begin(), first_face.end(), ref.face_id[p]) - first_face.begin() - 1;
  return interior_mask(object_id, ref.width, ref.height);
}

// Per-pixel worst-channel errors on the mask, for the median and p99.
void pixel_error_quantiles(const std::vector<std::uint8_t>& actual, const ReferenceImage& ref,
                           const std::vector<std::uint8_t>& mask, BenchRow& row) {
  std::vector<double> e;
  for (std::size_t p = 0; p < mask.size(); ++p) {
    if (!mask[p]) continue;
    int worst = 0;
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, std::abs(int(actual[3 * p + c]) - int(ref.rgb8[3 * p + c])));
    e.push_back(worst);
  }
  row.err_median = median_of(e);
  row.err_p99 = quantile_of(e, 0.99);
}

// The same frame into a GL_RGBA32F target: RMSE in levels, clamped to [0, 1]
// like the display, without the 8-bit rounding (errors below one level).
double float_rmse_levels(Renderer& renderer, const Scene& scene, const Camera& cam, const ReferenceImage& ref,
                         const std::vector<std::uint8_t>& mask, const BenchConfig& cfg, int msaa) {
  gl::OffscreenFramebuffer fb(cfg.width, cfg.height, msaa, true);
  fb.bind_for_drawing();
  renderer.draw(scene, cam, cfg.width, cfg.height);
  const std::vector<float> f = fb.read_rgb_float();
  std::vector<glm::vec3> lin(f.size() / 3);
  for (std::size_t p = 0; p < lin.size(); ++p) lin[p] = {f[3 * p], f[3 * p + 1], f[3 * p + 2]};
  return compare_linear(lin, ref.linear, mask).rmse_levels();
}

// Draws one configuration: a warm-up frame (compiles the variant), then
// cfg.frames timed frames; reads back the last.
BenchRow measure(Renderer& renderer, const Scene& scene, const ReferenceImage& ref,
                 const std::vector<std::uint8_t>& mask, const BenchConfig& cfg, const ShadingConfig& sc,
                 std::vector<std::string>& notes) {
  using clock = std::chrono::steady_clock;
  gl::OffscreenFramebuffer fb(cfg.width, cfg.height, sc.msaa);
  BenchRow row = bench_row("shading",
                           std::string(freq_name(sc.freq)) + (sc.msaa ? " msaa4x" : "") +
                               (sc.model == SpecularModel::Blinn ? " blinn" : ""),
                           "");
  if (sc.msaa && fb.samples() < 2) {
    notes.push_back("MSAA 4x unavailable on this context (got " + std::to_string(fb.samples()) + " samples)");
    row.note = "msaa unavailable";
  }
  const Camera cam = effective_camera(scene);
  fb.bind_for_drawing();
  renderer.draw(scene, cam, cfg.width, cfg.height);
  gl::finish();
  std::vector<double> ns;
  for (int f = 0; f < cfg.frames; ++f) {
    const auto t0 = clock::now();
    renderer.draw(scene, cam, cfg.width, cfg.height);
    gl::finish();
    ns.push_back(std::chrono::duration<double, std::nano>(clock::now() - t0).count());
  }
  row.time_ns = median_of(ns);
  row.time_lo_ns = ns.front();
  row.time_hi_ns = ns.back();
  const std::vector<std::uint8_t> img = fb.read_rgb8();
  const ImageErrorStats s = compare_rgb8(img, ref.rgb8, mask, ref.width, ref.height);
  row.samples = s.pixels;
  row.err_max = s.max_error;
  row.err_rms = s.rmse;
  row.share_above_1 = s.share_above_1;
  pixel_error_quantiles(img, ref, mask, row);
  row.err_rms_float = float_rmse_levels(renderer, scene, cam, ref, mask, cfg, sc.msaa);
  return row;
}

}  // namespace

ShadingBenchResult run_shading_bench(const BenchConfig& cfg) {
  ShadingBenchResult out;
  auto context = create_offscreen_context(parse_backend(cfg.backend), 16, 16);
  out.backend = context->backend_name();
  auto renderer = std::make_unique<Renderer>(context->loader());
  out.gl_description = renderer->gl_description();
  struct BenchScene {
    std::string name;
    Scene scene;
    bool mask_by_object;
  };
  const Scene sphere = bench_sphere_scene(cfg.sphere_rings);
  const std::vector<BenchScene> scenes{
      {"sphere-" + std::to_string((scene_face_count(sphere) + 500) / 1000) + "k", sphere, true},
      {"default", default_scene(), false}};
  const ShadingConfig configs[] = {{ShadingFrequency::Face, 0},
                                   {ShadingFrequency::Vertex, 0},
                                   {ShadingFrequency::Fragment, 0},
                                   {ShadingFrequency::Face, 4},
                                   {ShadingFrequency::Vertex, 4},
                                   {ShadingFrequency::Fragment, 4},
                                   {ShadingFrequency::Vertex, 0, SpecularModel::Blinn},
                                   {ShadingFrequency::Fragment, 0, SpecularModel::Blinn}};
  for (const auto& [name, base, by_object] : scenes) {
    const SceneRaycaster caster(base);
    context->make_current();
    renderer->upload(base);
    for (double a : cfg.exponents) {
      Scene scene = base;
      for (auto& o : scene.objects) o.material.shininess = a;
      const ReferenceImage ref = render_reference(scene, caster, cfg.width, cfg.height);
      const std::vector<std::uint8_t> mask = comparison_mask(scene, ref, by_object);
      for (const ShadingConfig& sc : configs) {
        scene.render.shading = sc.freq;
        scene.render.msaa_samples = sc.msaa;
        scene.render.specular_model = sc.model;  // the reference stays the lecture's R.V
        BenchRow row = measure(*renderer, scene, ref, mask, cfg, sc, out.notes);
        row.input = name + " " + exponent_label(a);
        out.rows.push_back(row);
      }
    }
  }
  renderer.reset();  // GL objects go before the context
  mark_dominated(
      out.rows, [](const BenchRow& r) { return r.input; }, [](const BenchRow& r) { return r.err_rms; });
  return out;
}

}  // namespace pv
