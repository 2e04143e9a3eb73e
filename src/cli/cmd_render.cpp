// phongview render FILE -o OUT.png [--size WxH] [--backend ...] [--set ...]... [--stats]
#include <chrono>
#include <cstdio>

#include "cli/api.hpp"
#include "cli/cli_args.hpp"
#include "cli/commands.hpp"
#include "cli/usage.hpp"
#include "io/scene_input.hpp"
#include "render/offscreen_render.hpp"
#include "render/png_write.hpp"
#include "base/input_error.hpp"
#include "base/quote.hpp"

namespace pv {

static double ms_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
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
  // One frame, the scene handed over to it: the plan chooses its analysis, upload and draw chunk for that;
  // the analysis starts before the context, so that it overlaps context creation, normals and upload.
  SingleFrameAnalysis analysis = start_single_frame_analysis(scene, width, height, backend);
  OffscreenSession session(backend, width, height);
  prepare_single_frame(session, std::move(analysis));
  const auto t1b = clock::now();
  double encode_ms = 0;
  const OffscreenImage img =
      render_png(session, std::move(scene), *out, encode_ms);  // large images: in bands
  const auto t3 = clock::now();
  for (const auto& w : img.stats.depth.warnings) std::fprintf(stderr, "phongview: warning: %s\n", w.c_str());
  const auto& inward = img.stats.effects.inward_objects;
  if (!inward.empty()) {
    std::string names;
    for (const auto& n : inward) names += (names.empty() ? "" : ", ") + quote_input(n);
    std::fprintf(
        stderr,
        "phongview: warning: %s face%s inward: rendered one-sided as it is; render.two_sided=true or "
        "Re-orient shows the outside\n",
        names.c_str(), inward.size() == 1 ? "s" : "");
  }
  if (cli.flag("--stats")) {
    const CommandTimings t{ms_between(t0, t1), ms_between(t1, t1b), encode_ms, ms_between(t0, t3)};
    std::printf("%s\n", render_stats_json(img, session.renderer().driver(), t).dump(2).c_str());
  } else {
    std::fprintf(stderr, "phongview: rendered %s (%dx%d, %s)\n", quote_input(*out).c_str(), width, height,
                 img.backend.c_str());
  }
  return kExitOk;
}

}  // namespace pv
