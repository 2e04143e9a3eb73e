// Comparing a rendered image with the reference on face interiors: error in
// 8-bit levels (max, RMSE, PSNR, share above 1 level), float error, diff image.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace pv {

struct ReferenceImage;

// 1 where the pixel's 3x3 neighbourhood (clipped at the image border) holds a
// single face id, else 0. Background (-1) counts as an id, so pixels next to
// a silhouette are masked out; background-only pixels are excluded too unless
// include_background is set: any renderer gets the clear colour right, and
// counting them would dilute the error by the share of empty screen.
std::vector<std::uint8_t> interior_mask(std::span<const std::int64_t> face_id, int width, int height,
                                        bool include_background = false);

struct ImageErrorStats {
  std::size_t pixels = 0;          // pixels compared (mask == 1)
  int max_error = 0;               // levels: worst channel of the worst pixel
  double mean_error = 0;           // levels: mean |difference| over pixels and channels
  double rmse = 0;                 // levels: sqrt(mean difference^2) over pixels and channels
  double psnr_db = 0;              // 20 log10(255 / rmse); +inf when rmse == 0
  std::size_t above_1 = 0;         // pixels whose worst channel differs by more than 1 level
  double share_above_1 = 0;        // above_1 / pixels (0 when nothing was compared)
  int worst_x = -1, worst_y = -1;  // where max_error occurs first (row-major), -1 if none
};

// actual and expected: 3 bytes per pixel, rows from the top; mask: one byte
// per pixel (empty span: every pixel).
ImageErrorStats compare_rgb8(std::span<const std::uint8_t> actual, std::span<const std::uint8_t> expected,
                             std::span<const std::uint8_t> mask, int width, int height);

struct FloatErrorStats {
  std::size_t pixels = 0;
  double max_abs = 0;  // max |difference| over pixels and channels (intensity units)
  double rmse = 0;     // sqrt(mean difference^2) over pixels and channels
  double max_levels() const { return 255.0 * max_abs; }
  double rmse_levels() const { return 255.0 * rmse; }
};

// Float images (e.g. a GL_RGBA32F read-back against ReferenceImage::linear),
// for errors below one level. clamp01 compares what a display can show.
FloatErrorStats compare_linear(std::span<const glm::vec3> actual, std::span<const glm::vec3> expected,
                               std::span<const std::uint8_t> mask, bool clamp01 = true);

// An RGB8 picture of the difference: masked-out pixels are the expected image
// at a quarter brightness; compared pixels are black where equal, blue where
// within 1 level, and red at min(255, 64 + gain * error) beyond.
std::vector<std::uint8_t> diff_image_rgb8(std::span<const std::uint8_t> actual,
                                          std::span<const std::uint8_t> expected,
                                          std::span<const std::uint8_t> mask, int width, int height,
                                          int gain = 16);

// compare_rgb8 of actual against the reference's 8-bit image on its interior mask.
ImageErrorStats compare_to_reference(const ReferenceImage& ref, std::span<const std::uint8_t> actual,
                                     bool include_background = false);

}  // namespace pv
