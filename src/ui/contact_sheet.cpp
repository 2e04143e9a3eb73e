// Contact sheets: tiles of a sweep laid out in a grid, each with its label strip.
#include "ui/contact_sheet.hpp"

#include <algorithm>
#include <array>

#include "base/input_error.hpp"
#include "ui/text_raster.hpp"

namespace pv::ui {
namespace {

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

void put_tile(ContactSheet& s, int c, int r, const std::vector<std::uint8_t>& tile,
              const std::vector<std::string>& lines) {
  const int x0 = c * s.tile_w, y0 = r * (s.tile_h + s.band), sw = s.width();
  const std::size_t row = std::size_t(s.tile_w) * 3;
  for (int y = 0; y < s.tile_h && tile.size() >= row * std::size_t(s.tile_h); ++y)
    std::copy_n(&tile[std::size_t(y) * row], row, &s.rgb[(std::size_t(y0 + y) * sw + std::size_t(x0)) * 3]);
  for (int y = y0 + s.tile_h; y < y0 + s.tile_h + s.band; ++y)
    for (int x = x0; x < x0 + s.tile_w; ++x)
      std::copy(kBand.begin(), kBand.end(), &s.rgb[(std::size_t(y) * sw + std::size_t(x)) * 3]);
  for (std::size_t i = 0; i < lines.size(); ++i)
    draw_text_rgb8(s.rgb, sw, s.height(), x0 + 3, y0 + s.tile_h + 2 + int(i) * text_line_height(), lines[i],
                   kInk, x0 + s.tile_w - 1);
}

}  // namespace

ContactSheet render_contact_sheet(const Scene& base, const std::vector<SweepAxis>& axes, int tile_w,
                                  int tile_h, const TileRenderer& render, bool geometry_uploaded) {
  ContactSheet s;
  s.tile_w = tile_w;
  s.tile_h = tile_h;
  s.band = int(axes.size()) * text_line_height() + 4;  // one label line per axis
  s.cols = int(axes.at(0).values.size());
  s.rows = axes.size() > 1 ? int(axes[1].values.size()) : 1;
  if (long(s.cols) * tile_w > kMaxSheetSide || long(s.rows) * (tile_h + s.band) > kMaxSheetSide)
    throw InputError("", "--size",
                     "a sheet of " + std::to_string(s.cols) + "x" + std::to_string(s.rows) + " tiles of " +
                         std::to_string(tile_w) + "x" + std::to_string(tile_h) + " exceeds " +
                         std::to_string(kMaxSheetSide) + " pixels a side");
  s.rgb.resize(std::size_t(s.width()) * std::size_t(s.height()) * 3);
  bool geometry = false;
  for (const auto& a : axes) geometry = geometry || sweep_path_changes_geometry(a.path);
  const std::vector<std::string> names = axis_names(axes);
  bool uploaded = geometry_uploaded;
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.cols; ++c) {
      std::vector<SceneOverride> ov{sweep_override(axes[0], std::size_t(c))};
      std::vector<std::string> lines{names[0] + "=" + sweep_value_text(axes[0].values[std::size_t(c)])};
      if (axes.size() > 1) {
        ov.push_back(sweep_override(axes[1], std::size_t(r)));
        lines.push_back(names[1] + "=" + sweep_value_text(axes[1].values[std::size_t(r)]));
      }
      const bool upload = geometry || !uploaded;  // parameters only: one upload serves every tile
      put_tile(s, c, r, render(tile_scene(base, ov, geometry), upload), lines);
      s.uploads += upload;
      uploaded = true;
      s.labels.push_back(lines.size() > 1 ? lines[0] + " " + lines[1] : lines[0]);
    }
  return s;
}

}  // namespace pv::ui
