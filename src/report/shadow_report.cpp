// Exact against map shadows: what each costs per frame and how far each is
// from the reference's shadow rays, on a sphere over a floor at growing triangle counts.
#include "report/shadow_report.hpp"

#include <chrono>
#include <memory>
#include <string>

#include "context/gl_context.hpp"
#include "geometry/uv_sphere.hpp"
#include "gl/framebuffer.hpp"
#include "reference/image_compare.hpp"
#include "reference/reference_renderer.hpp"
#include "reference/shadow_rays.hpp"
#include "render/renderer.hpp"

namespace pv {
namespace {

// A unit sphere of about `triangles` triangles over a 6 x 6 floor, lit from above
// and to the side by a point light outside the scene's bounds.
Scene sphere_over_floor(std::size_t triangles) {
  Scene s;
  s.has_camera = true;
  s.camera.eye = {0.5, -5, 4};
  s.camera.target = {0, 0, 0.5};
  s.camera.up = {0, 0, 1};
  s.camera.near_plane = 0.1;
  s.camera.far_plane = 50;
  s.render.shadows = true;
  SceneObject floor;
  floor.name = "floor";
  floor.mesh.add_polygon(
      std::array{glm::dvec3{-3, -3, 0}, glm::dvec3{3, -3, 0}, glm::dvec3{3, 3, 0}, glm::dvec3{-3, 3, 0}});
  floor.material.diffuse = rgb(0.6, 0.7, 0.8);
  SceneObject ball;
  ball.name = "sphere";
  ball.mesh = uv_sphere_of_about(triangles - 2);
  for (auto& p : ball.mesh.positions) p = p + glm::dvec3(0, 0, 1.3);
  ball.material.diffuse = rgb(0.8, 0.4, 0.3);
  s.objects = {floor, ball};
  PhongLight l;
  l.position = {2.5, -2, 6};
  l.ambient = rgb(0.2);
  s.lights = {l};
  return s;
}

// Per pixel: 0 lit, 1 shadowed, 2 facing away, -1 background (the shadow view's classes).
std::vector<int> reference_classes(const Scene& s, int w, int h) {
  const SceneRaycaster caster(s);
  std::vector<int> out(std::size_t(w) * h, -1);
  const PhongLight& l = s.lights[0];
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto hit = caster.intersect(pixel_ray(s.camera, w, h, x + 0.5, y + 0.5));
      if (!hit) continue;
      const bool facing = glm::dot(caster.face_normal(hit->object, hit->face), l.position - hit->point) > 0.0;
      out[std::size_t(y) * w + x] = !facing ? 2 : trace_shadow_ray(caster, l, *hit).visible ? 0 : 1;
    }
  return out;
}

// The shadow view's class of a pixel: its nearest class colour.
int shown_class(const std::uint8_t* px) {
  static const int kColour[3][3] = {{255, 217, 153}, {0, 51, 153}, {77, 77, 77}};
  int best = 0, best_d = 1 << 30;
  for (int k = 0; k < 3; ++k) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d += (px[c] - kColour[k][c]) * (px[c] - kColour[k][c]);
    if (d < best_d) best = k, best_d = d;
  }
  return best;
}

struct Method {
  std::string name;
  ShadowMethod method;
  int size, pcf;
};

}  // namespace

std::vector<BenchRow> run_shadow_bench(const BenchConfig& cfg) {
  using clock = std::chrono::steady_clock;
  const int w = cfg.shadow_width, h = cfg.shadow_height;
  auto context = create_offscreen_context(parse_backend(cfg.backend), 16, 16);
  auto renderer = std::make_unique<Renderer>(context->loader());
  std::vector<Method> methods{{"exact", ShadowMethod::Exact, 2048, 1}};
  for (int size : cfg.shadow_map_sizes)
    for (int pcf : cfg.shadow_pcf)
      methods.push_back({"map " + std::to_string(size) + (pcf > 1 ? " pcf " + std::to_string(pcf) : ""),
                         ShadowMethod::Map, size, pcf});
  std::vector<BenchRow> rows;
  gl::OffscreenFramebuffer fb(w, h);
  for (std::size_t triangles : cfg.shadow_triangles) {
    Scene s = sphere_over_floor(triangles);
    const std::string input = "sphere over a floor (" + std::to_string(triangles) + " triangles)";
    const ReferenceImage ref = render_reference(s, w, h);
    const std::vector<int> classes = reference_classes(s, w, h);
    context->make_current();
    renderer->upload(s);
    fb.bind_for_drawing();
    std::vector<BenchRow> group;
    for (const Method& m : methods) {
      s.render.shadow_method = m.method;
      s.render.shadow_map_size = m.size;
      s.render.shadow_map_pcf = m.pcf;
      BenchRow row = bench_row("shadows", m.name, input);
      renderer->draw(s, s.camera, w, h);  // compiles the variants
      const ImageErrorStats st = compare_to_reference(ref, fb.read_rgb8());
      row.err_max = st.max_error;
      row.err_rms = st.rmse;
      FrameOptions view;
      view.view = ViewMode::Shadow;
      renderer->draw(s, s.camera, w, h, view);
      const std::vector<std::uint8_t> shown = fb.read_rgb8();
      std::size_t compared = 0, wrong = 0;
      for (std::size_t i = 0; i < classes.size(); ++i) {
        if (classes[i] < 0) continue;
        ++compared;
        wrong += shown_class(&shown[i * 3]) != classes[i];
      }
      row.samples = compared;
      row.share_above_1 = compared ? double(wrong) / double(compared) : 0.0;
      group.push_back(row);
    }
    // Frame times: the exact method and each map in turn, frame by frame, so the
    // machine's noise falls on both alike and a map's texture is allocated once.
    std::vector<std::vector<double>> ns(methods.size());
    auto time_frame = [&](std::size_t k) {
      s.render.shadow_method = methods[k].method;
      s.render.shadow_map_size = methods[k].size;
      s.render.shadow_map_pcf = methods[k].pcf;
      const auto t0 = clock::now();
      renderer->draw(s, s.camera, w, h);
      gl::finish();
      ns[k].push_back(std::chrono::duration<double, std::nano>(clock::now() - t0).count());
    };
    for (std::size_t k = 1; k < methods.size(); ++k) {
      time_frame(k);  // the map's texture at this size: allocated outside the timing
      ns[k].clear();
      for (int f = 0; f < cfg.shadow_frames; ++f) {
        time_frame(0);
        time_frame(k);
      }
    }
    for (std::size_t k = 0; k < methods.size(); ++k) {
      group[k].time_ns = median_of(ns[k]);
      group[k].time_lo_ns = ns[k].front();
      group[k].time_hi_ns = ns[k].back();
    }
    rows.insert(rows.end(), group.begin(), group.end());
  }
  renderer.reset();  // GL objects go before the context
  mark_dominated(
      rows, [](const BenchRow& r) { return r.input; }, [](const BenchRow& r) { return r.share_above_1; });
  return rows;
}

}  // namespace pv
