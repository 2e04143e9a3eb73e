// phongview sweep [FILE] --vary PATH=FROM:TO[:N][:log] [--vary ...] -o SHEET.png [--size WxH]
// [--backend ...] [--set ...]: a contact sheet, one labelled tile per value (a
// grid for two axes), every tile rendered in one context; the geometry is
// uploaded once unless a varied path changes it (docs/contract.md, Command line).
#include <chrono>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/cli_args.hpp"
#include "cli/commands.hpp"
#include "cli/usage.hpp"
#include "render/offscreen_render.hpp"
#include "render/png_write.hpp"
#include "base/input_error.hpp"
#include "io/scene_input.hpp"
#include "io/sweep_axis.hpp"
#include "ui/contact_sheet.hpp"

namespace pv {
namespace {

std::vector<SweepAxis> parse_axes(const CliArgs& cli) {
  std::vector<SweepAxis> axes;
  for (const auto& v : cli.values("--vary")) axes.push_back(parse_sweep_axis(v));
  if (axes.empty() || axes.size() > 2)
    throw InputError(
        "", "--vary",
        "sweep takes one or two --vary PATH=FROM:TO[:N][:log], got " + std::to_string(axes.size()));
  return axes;
}

}  // namespace

int run_sweep(const Args& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const CliArgs cli(args, {"--vary", "-o", "--out", "--size", "--backend", "--set"}, {});
  if (cli.help()) return print_command_usage("sweep");
  const std::string file = cli.optional_file("sweep");  // none: the built-in default scene
  auto out = cli.value("-o");
  if (!out) out = cli.value("--out");
  if (!out) throw InputError("", "-o", "sweep needs an output file: -o SHEET.png");
  require_png_path(*out, cli.value("-o") ? "-o" : "--out");
  const std::vector<SweepAxis> axes = parse_axes(cli);
  int w = 256, h = 256;
  cli.size(w, h);
  const OffscreenBackend backend = parse_backend(cli.value("--backend").value_or("auto"));
  const Scene base = load_input_scene(file, cli.overrides());

  OffscreenSession session(backend, w, h);
  std::string backend_name;
  const ui::ContactSheet sheet = ui::render_contact_sheet(base, axes, w, h, [&](const Scene& s, bool upload) {
    OffscreenImage img = session.render(s, scene_frame_options(s), upload);
    backend_name = img.backend;
    return std::move(img.rgb8);
  });
  try {
    write_png(*out, sheet.width(), sheet.height(), 3, sheet.rgb.data());
  } catch (const std::runtime_error& e) {
    throw InputError(*out, "", "cannot write the PNG (" + std::string(e.what()) + ")");
  }
  nlohmann::json j{{"sheet", *out},
                   {"size", {sheet.width(), sheet.height()}},
                   {"columns", sheet.cols},
                   {"rows", sheet.rows},
                   {"tile", {w, h}},
                   {"label_height", sheet.band},
                   {"uploads", sheet.uploads},
                   {"backend", backend_name},
                   {"labels", sheet.labels}};
  for (const auto& a : axes) j["axes"].push_back({{"path", a.path}, {"values", a.values}, {"log", a.log}});
  j["total_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s\n", j.dump().c_str());
  return kExitOk;
}

}  // namespace pv
