// A contact sheet of a parameter sweep: one labelled tile per value (a grid for
// two axes), the tiles drawn by a caller-given renderer (docs/contract.md,
// Command line). Used by `phongview sweep` and the viewer's sweep export.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "io/sweep_axis.hpp"

namespace pv::ui {

struct ContactSheet {
  int tile_w = 0, tile_h = 0, band = 0, cols = 0, rows = 0;  // band: label rows under each tile
  int uploads = 0;                  // how many tiles asked for the geometry to be uploaded
  std::vector<std::uint8_t> rgb;    // width() x height() x 3, rows from the top
  std::vector<std::string> labels;  // row by row
  int width() const { return cols * tile_w; }
  int height() const { return rows * (tile_h + band); }
};

// Draws one tile of the scene (tile_w x tile_h, rgb8 rows from the top);
// upload: the geometry differs from the last tile's (or none was uploaded yet).
using TileRenderer = std::function<std::vector<std::uint8_t>(const Scene& scene, bool upload)>;

inline constexpr int kMaxSheetSide = 16384;

// One or two axes; throws InputError naming --size when a side would exceed
// kMaxSheetSide. geometry_uploaded: the base scene's geometry is already on the GPU.
ContactSheet render_contact_sheet(const Scene& base, const std::vector<SweepAxis>& axes, int tile_w,
                                  int tile_h, const TileRenderer& render, bool geometry_uploaded = false);

}  // namespace pv::ui
