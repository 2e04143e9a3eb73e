// PNG encoding and decoding with libpng. libpng reports errors through
// callbacks and longjmp: each entry point below sets its own jump target and
// turns a failure into an exception once back in C++.
#include "render/png_write.hpp"

#include <png.h>

#include <csetjmp>
#include <stdexcept>

#include "base/input_error.hpp"
#include "io/output_file.hpp"

namespace pv {

struct PngStreamWriter::State {
  OutputFile out;
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::string message;  // libpng's own error text, or the write's
  std::size_t stride = 0;
  int rows_left = 0;
  explicit State(const std::string& path) : out(path) {}
  ~State() { png_destroy_write_struct(&png, &info); }  // also when the constructor throws
};

namespace {

void on_error(png_structp png, png_const_charp msg) {
  auto* s = static_cast<PngStreamWriter::State*>(png_get_error_ptr(png));
  if (s->message.empty()) s->message = msg ? msg : "libpng error";
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}  // nothing reaches stderr

void on_write(png_structp png, png_bytep data, png_size_t n) {
  auto* s = static_cast<PngStreamWriter::State*>(png_get_io_ptr(png));
  if (!s->out.write(data, n)) {
    s->message = s->out.error();
    png_error(png, s->message.c_str());
  }
}
void on_flush(png_structp) {}

[[noreturn]] void fail(PngStreamWriter::State& s) {
  throw InputError(s.out.path(), "",
                   "cannot write the PNG: " + (s.message.empty() ? "libpng failed" : s.message));
}

}  // namespace

PngStreamWriter::PngStreamWriter(const std::string& path, int width, int height, int channels, int zlib_level)
    : s_(std::make_unique<State>(path)) {
  State& s = *s_;
  s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &s, on_error, on_warning);
  s.info = s.png ? png_create_info_struct(s.png) : nullptr;
  if (!s.png || !s.info) fail(s);
  s.stride = std::size_t(width) * std::size_t(channels);
  s.rows_left = height;
  if (setjmp(png_jmpbuf(s.png))) fail(s);
  png_set_write_fn(s.png, &s, on_write, on_flush);
  png_set_compression_level(s.png, zlib_level);
  png_set_filter(s.png, 0, zlib_level <= 1 ? PNG_FILTER_SUB : PNG_ALL_FILTERS);
  png_set_IHDR(s.png, s.info, png_uint_32(width), png_uint_32(height), 8,
               channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(s.png, s.info);
}

PngStreamWriter::~PngStreamWriter() = default;

void PngStreamWriter::write_rows(const std::uint8_t* pixels, int rows) {
  State& s = *s_;
  if (rows > s.rows_left) throw std::logic_error("PngStreamWriter: more rows than the image has");
  if (setjmp(png_jmpbuf(s.png))) fail(s);
  for (int y = 0; y < rows; ++y) png_write_row(s.png, pixels + s.stride * std::size_t(y));
  s.rows_left -= rows;
}

void PngStreamWriter::finish() {
  State& s = *s_;
  if (s.rows_left != 0) throw std::logic_error("PngStreamWriter: finish() before the last row");
  if (setjmp(png_jmpbuf(s.png))) fail(s);
  png_write_end(s.png, nullptr);
  s.out.commit();
}

void write_png(const std::string& path, int width, int height, int channels, const std::uint8_t* pixels,
               int zlib_level) {
  PngStreamWriter w(path, width, height, channels, zlib_level);
  w.write_rows(pixels, height);
  w.finish();
}

PngImage read_png_rgb(const std::string& path) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str()))
    throw std::runtime_error(path + ": not a readable PNG: " + img.message);
  img.format = PNG_FORMAT_RGB;
  PngImage out;
  out.width = int(img.width);
  out.height = int(img.height);
  out.channels = 3;
  out.pixels.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.pixels.data(), 0, nullptr)) {
    png_image_free(&img);
    throw std::runtime_error(path + ": decoding failed: " + img.message);
  }
  return out;
}

}  // namespace pv
