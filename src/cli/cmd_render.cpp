// phongview render FILE -o OUT.png [--size WxH] [--backend ...] [--set ...]... [--stats]
#include <chrono>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/cli_args.hpp"
#include "cli/commands.hpp"
#include "cli/usage.hpp"
#include "io/scene_input.hpp"
#include "render/offscreen_render.hpp"
#include "render/png_write.hpp"
#include "analysis/effects.hpp"
#include "base/input_error.hpp"
#include "base/quote.hpp"

namespace pv {

static double ms_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

struct CommandTimings {
  double load_ms = 0, context_ms = 0, encode_ms = 0, total_ms = 0;
};

static nlohmann::json stats_json(const OffscreenImage& img, const DriverProfile& profile,
                                 const CommandTimings& t) {
  const RenderStats& s = img.stats;
  nlohmann::json skipped = nlohmann::json::array();
  for (const auto& k : s.effects.skipped) skipped.push_back({{"effect", k.effect}, {"reason", k.reason}});
  // docs/contract.md, Light casters and shadows: each light's shadow pass, simulated or skipped.
  nlohmann::json shadow_passes = nlohmann::json::array();
  for (std::size_t i = 0; i < s.effects.shadow_passes.size(); ++i) {
    const ShadowPassDecision& d = s.effects.shadow_passes[i];
    nlohmann::json light{{"light", i}, {"simulated", d.simulate}, {"pass", describe_shadow_pass(d)}};
    if (d.simulate) light["method"] = describe_shadow_method(d);  // which method ran, and why
    shadow_passes.push_back(light);
  }
  // The frame's plan (analysis/frame_plan.hpp), and the driver profile it followed.
  nlohmann::json plan = nlohmann::json::object(), driver = nlohmann::json::object();
  for (const auto& [decision, why] : s.plan) plan[decision] = why;
  for (const auto& [field, value] : describe_profile(profile)) driver[field] = value;
  return {
      {"backend", img.backend},
      {"driver", driver},
      {"plan", plan},
      {"gl", img.gl_description},
      {"size", {img.width, img.height}},
      {"effects", s.effects.needed},
      {"skipped", skipped},
      {"variant", s.variant},
      {"lights", s.effects.light_count},
      {"depth_test", s.effects.depth_test},
      {"depth_reason", s.effects.depth_reason},
      {"cull_back_faces", s.effects.cull_back_faces},
      {"cull_reason", s.effects.cull_reason},
      {"coincident_faces", s.effects.coincident_priority},
      {"coincident_reason", s.effects.coincident_reason},
      {"shadow_passes", shadow_passes},
      // docs/contract.md, Visibility: the depth buffer, its mapping and what it resolves in world units.
      {"depth",
       {{"buffer", s.depth.buffer},
        {"format", s.depth.setup.format == DepthFormat::Float32 ? "float32" : "fixed24"},
        {"mapping", s.depth.setup.mapping == DepthMapping::Reversed ? "reversed" : "classic"},
        {"summary", depth_summary(s.depth)},
        {"note", s.depth.note},
        {"nearest", s.depth.nearest},
        {"farthest", s.depth.farthest},
        {"nearest_resolution", s.depth.nearest_resolution},
        {"farthest_resolution", s.depth.farthest_resolution},
        {"warnings", s.depth.warnings}}},
      {"faces", s.faces},
      {"triangles", s.triangles},
      {"programs_compiled", s.programs_compiled},
      // Triangles the frame draws nothing of whatever the rounding, left out of the upload.
      {"not_sent", {{"back_faces", s.not_sent_back_faces}, {"no_pixel_centre", s.not_sent_no_centre}}},
      // compile: glCompileShader + glLinkProgram; jit: llvmpipe's code generation,
      // which it defers to the first draw (a one-triangle warm-up draw, cleared);
      // first_frame: the frame itself up to glFinish. analysis (orientation, for the
      // culling proof) runs beside normals and upload; analysis_wait is what the frame waited.
      {"timings_ms",
       {{"load", t.load_ms},
        {"context", t.context_ms},
        {"normals", s.normals_ms},
        {"upload", s.upload_ms},
        {"not_sent", s.undrawn_ms},
        {"analysis", s.analysis_ms},
        {"analysis_wait", s.analysis_wait_ms},
        {"shadow_analysis", s.shadow_analysis_ms},
        {"compile", s.program_ms},
        {"jit", s.jit_ms},
        {"first_frame", img.draw_ms},
        {"readback", img.readback_ms},
        {"encode", t.encode_ms},
        {"total", t.total_ms}}},
  };
}

int run_render(const Args& args) {
  using clock = std::chrono::steady_clock;
  const CliArgs cli(args, {"-o", "--out", "--size", "--backend", "--set"}, {"--stats"});
  if (cli.help()) return print_command_usage("render");
  const std::string file = cli.optional_file("render");  // none: the built-in default scene
  auto out = cli.value("-o");
  if (!out) out = cli.value("--out");
  if (!out) throw InputError("", "-o", "render needs an output file: -o OUT.png");
  require_png_path(*out, cli.value("-o") ? "-o" : "--out");
  int width = 1280, height = 720;
  cli.size(width, height);
  const OffscreenBackend backend = parse_backend(cli.value("--backend").value_or("auto"));

  const auto t0 = clock::now();
  Scene scene = load_input_scene(file, cli.overrides());
  const auto t1 = clock::now();
  // One frame, the scene handed over to it: the plan chooses its analysis, upload and draw chunk for that.
  const FrameTarget target = one_frame_target(width, height, drawn_in_bands(width, height));
  // The analysis runs beside the context's creation, so it is planned for the driver expected before
  // the real one is known; the upload drops it if the real driver's plan differs.
  const GeometryAnalysisKind early =
      plan_analysis(scene_face_count(scene), scene.render.shadows, target, expected_driver(backend)).kind;
  auto analysis = start_analysis(early, scene);
  OffscreenSession session(backend, width, height);
  Renderer& renderer = session.renderer();
  renderer.set_target(target);
  renderer.adopt_analysis(early, std::move(analysis));
  const auto t1b = clock::now();
  double encode_ms = 0;
  const OffscreenImage img =
      render_png(session, std::move(scene), *out, encode_ms);  // large images: in bands
  const auto t3 = clock::now();
  for (const auto& w : img.stats.depth.warnings) std::fprintf(stderr, "phongview: warning: %s\n", w.c_str());
  if (cli.flag("--stats")) {
    const CommandTimings t{ms_between(t0, t1), ms_between(t1, t1b), encode_ms, ms_between(t0, t3)};
    std::printf("%s\n", stats_json(img, renderer.driver(), t).dump(2).c_str());
  } else {
    std::fprintf(stderr, "phongview: rendered %s (%dx%d, %s)\n", quote_input(*out).c_str(), width, height,
                 img.backend.c_str());
  }
  return kExitOk;
}

}  // namespace pv
