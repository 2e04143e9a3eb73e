// phongview sweep [FILE] --vary PATH=FROM:TO[:N][:log] [--vary ...] -o SHEET.png [--size WxH]
// [--backend ...] [--set ...]: a contact sheet, one labelled tile per value (a
// grid for two axes), every tile rendered in one context; the geometry is
// uploaded once unless a varied path changes it (docs/contract.md, Command line).
#include <chrono>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/cli_args.hpp"
#include "cli/commands.hpp"
#include "render/offscreen_render.hpp"
#include "render/png_write.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_input.hpp"
#include "scene/sweep_axis.hpp"
#include "ui/text_raster.hpp"

namespace pv {
namespace {

constexpr int kMaxSheetSide = 16384;
constexpr std::array<std::uint8_t, 3> kBand{24, 24, 24}, kInk{235, 235, 235};

// The label's name for each axis: the last part of its path, or the whole
// path when two axes would share a name.
std::vector<std::string> axis_names(const std::vector<SweepAxis>& axes) {
  std::vector<std::string> names;
  for (const auto& a : axes) names.push_back(a.path.substr(a.path.find_last_of('.') + 1));
  if (names.size() == 2 && names[0] == names[1])
    for (std::size_t i = 0; i < 2; ++i) names[i] = axes[i].path;
  return names;
}

// The scene for one tile; a path the scene format rejects is named as --vary's.
Scene tile_scene(const Scene& base, const std::vector<SceneOverride>& ov, bool geometry) {
  try {
    return geometry ? apply_overrides(base, ov) : apply_parameter_overrides(base, ov);
  } catch (const InputError& e) {
    std::string key = e.key_path;
    if (key.rfind("--set ", 0) == 0) key = "--vary " + key.substr(6);
    throw InputError(e.file, key, e.what_is_wrong, e.line, e.column);
  }
}

// The sheet: cols x rows tiles of w x h, each with a label strip of band rows below it.
struct Sheet {
  int w = 0, h = 0, band = 0, cols = 0, rows = 0;
  std::vector<std::uint8_t> rgb;
  int width() const { return cols * w; }
  int height() const { return rows * (h + band); }

  void put_tile(int c, int r, const std::vector<std::uint8_t>& tile, const std::vector<std::string>& lines) {
    const int x0 = c * w, y0 = r * (h + band), sw = width();
    for (int y = 0; y < h; ++y)
      std::copy_n(&tile[std::size_t(y) * w * 3], std::size_t(w) * 3, &rgb[(std::size_t(y0 + y) * sw + x0) * 3]);
    for (int y = y0 + h; y < y0 + h + band; ++y)
      for (int x = x0; x < x0 + w; ++x) std::copy(kBand.begin(), kBand.end(), &rgb[(std::size_t(y) * sw + x) * 3]);
    for (std::size_t i = 0; i < lines.size(); ++i)
      ui::draw_text_rgb8(rgb, sw, height(), x0 + 3, y0 + h + 2 + int(i) * ui::text_line_height(), lines[i], kInk,
                         x0 + w - 1);
  }
};

Sheet sheet_for(const std::vector<SweepAxis>& axes, int w, int h) {
  Sheet s{w, h, int(axes.size()) * ui::text_line_height() + 4,  // one label line per axis
          int(axes[0].values.size()), axes.size() > 1 ? int(axes[1].values.size()) : 1, {}};
  if (long(s.cols) * w > kMaxSheetSide || long(s.rows) * (h + s.band) > kMaxSheetSide)
    throw InputError("", "--size", "a sheet of " + std::to_string(s.cols) + "x" + std::to_string(s.rows) +
                                       " tiles of " + std::to_string(w) + "x" + std::to_string(h) + " exceeds " +
                                       std::to_string(kMaxSheetSide) + " pixels a side");
  s.rgb.resize(std::size_t(s.width()) * std::size_t(s.height()) * 3);
  return s;
}

std::vector<SweepAxis> parse_axes(const CliArgs& cli) {
  std::vector<SweepAxis> axes;
  for (const auto& v : cli.values("--vary")) axes.push_back(parse_sweep_axis(v));
  if (axes.empty() || axes.size() > 2)
    throw InputError("", "--vary", "sweep takes one or two --vary PATH=FROM:TO[:N][:log], got " +
                                       std::to_string(axes.size()));
  return axes;
}

}  // namespace

int run_sweep(const Args& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const CliArgs cli(args, {"--vary", "-o", "--out", "--size", "--backend", "--set"}, {});
  const std::string file = cli.optional_file("sweep");  // none: the built-in default scene
  auto out = cli.value("-o");
  if (!out) out = cli.value("--out");
  if (!out) throw InputError("", "-o", "sweep needs an output file: -o SHEET.png");
  const std::vector<SweepAxis> axes = parse_axes(cli);
  int w = 256, h = 256;
  cli.size(w, h);
  Sheet sheet = sheet_for(axes, w, h);
  const OffscreenBackend backend = parse_backend(cli.value("--backend").value_or("auto"));
  const Scene base = load_input_scene(file, cli.overrides());
  bool geometry = false;
  for (const auto& a : axes) geometry = geometry || sweep_path_changes_geometry(a.path);

  OffscreenSession session(backend, w, h);
  const std::vector<std::string> names = axis_names(axes);
  nlohmann::json labels = nlohmann::json::array();
  int uploads = 0;
  std::string backend_name;
  for (int r = 0; r < sheet.rows; ++r)
    for (int c = 0; c < sheet.cols; ++c) {
      std::vector<SceneOverride> ov{sweep_override(axes[0], std::size_t(c))};
      std::vector<std::string> lines{names[0] + "=" + sweep_value_text(axes[0].values[std::size_t(c)])};
      if (axes.size() > 1) {
        ov.push_back(sweep_override(axes[1], std::size_t(r)));
        lines.push_back(names[1] + "=" + sweep_value_text(axes[1].values[std::size_t(r)]));
      }
      const bool upload = geometry || uploads == 0;  // parameters only: the first upload serves every tile
      const OffscreenImage img = session.render(tile_scene(base, ov, geometry), {}, upload);
      uploads += upload;
      backend_name = img.backend;
      sheet.put_tile(c, r, img.rgb8, lines);
      labels.push_back(lines.size() > 1 ? lines[0] + " " + lines[1] : lines[0]);
    }
  try {
    write_png(*out, sheet.width(), sheet.height(), 3, sheet.rgb.data());
  } catch (const std::runtime_error& e) {
    throw InputError(*out, "", "cannot write the PNG (" + std::string(e.what()) + ")");
  }
  nlohmann::json j{{"sheet", *out},        {"size", {sheet.width(), sheet.height()}}, {"columns", sheet.cols},
                   {"rows", sheet.rows},   {"tile", {w, h}}, {"label_height", sheet.band}, {"uploads", uploads},
                   {"backend", backend_name}, {"labels", labels}};
  for (const auto& a : axes) j["axes"].push_back({{"path", a.path}, {"values", a.values}, {"log", a.log}});
  j["total_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s\n", j.dump().c_str());
  return kExitOk;
}

}  // namespace pv
