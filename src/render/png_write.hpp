// Writing 8-bit RGB or RGBA images as PNG (libpng), rows from the top, to an
// atomic OutputFile (io/output_file.hpp): the old file survives a failure.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pv {

// A PNG written a band of rows at a time, so that an image never has to be in
// memory whole. Every failure, libpng's own included, is an InputError naming
// the path, with the reason in the same line; nothing is printed.
class PngStreamWriter {
 public:
  // channels: 3 (RGB) or 4 (RGBA). zlib_level 0..9; 1 is fast and is the default.
  PngStreamWriter(const std::string& path, int width, int height, int channels, int zlib_level = 1);
  ~PngStreamWriter();
  // rows * width * channels bytes, the next rows from the top.
  void write_rows(const std::uint8_t* pixels, int rows);
  // After the last row: ends the PNG and replaces the target file.
  void finish();

  struct State;

 private:
  std::unique_ptr<State> s_;
};

// The whole image at once.
void write_png(const std::string& path, int width, int height, int channels, const std::uint8_t* pixels,
               int zlib_level = 1);

struct PngImage {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;
};
// Reads an 8-bit PNG as RGB (alpha dropped); throws std::runtime_error.
PngImage read_png_rgb(const std::string& path);

}  // namespace pv
