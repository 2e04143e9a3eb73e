// Writing 8-bit RGB or RGBA images as PNG (libpng), rows from the top.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace pv {

// channels: 3 (RGB) or 4 (RGBA). zlib_level 0..9; 1 is fast and is the default.
// Throws std::runtime_error naming the path when it cannot be written.
void write_png(const std::string& path, int width, int height, int channels, const std::uint8_t* pixels,
               int zlib_level = 1);

struct PngImage {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;
};
// Reads an 8-bit PNG as RGB (alpha dropped); throws std::runtime_error.
PngImage read_png_rgb(const std::string& path);

}  // namespace pv
