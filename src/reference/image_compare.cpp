// Image comparison on face interiors (no GL, no file formats).
#include "reference/image_compare.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "reference/reference_renderer.hpp"

namespace pv {
namespace {

bool single_id_around(std::span<const std::int64_t> id, int w, int h, int x, int y) {
  const std::int64_t c = id[static_cast<std::size_t>(y) * w + x];
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;  // clipped at the border
      if (id[static_cast<std::size_t>(ny) * w + nx] != c) return false;
    }
  return true;
}

bool compared(std::span<const std::uint8_t> mask, std::size_t p) { return mask.empty() || mask[p] != 0; }

}  // namespace

std::vector<std::uint8_t> interior_mask(std::span<const std::int64_t> face_id, int width, int height,
                                        bool include_background) {
  assert(face_id.size() == static_cast<std::size_t>(width) * height && "face_id must hold width*height ids");
  std::vector<std::uint8_t> mask(face_id.size(), 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * width + x;
      if (face_id[p] < 0 && !include_background) continue;
      mask[p] = single_id_around(face_id, width, height, x, y) ? 1 : 0;
    }
  return mask;
}

ImageErrorStats compare_rgb8(std::span<const std::uint8_t> actual, std::span<const std::uint8_t> expected,
                             std::span<const std::uint8_t> mask, int width, int height) {
  const std::size_t n = static_cast<std::size_t>(width) * height;
  assert(actual.size() == 3 * n && expected.size() == 3 * n && "images must be width*height RGB8");
  assert((mask.empty() || mask.size() == n) && "mask must be empty or width*height");
  ImageErrorStats s;
  double sum_abs = 0, sum_sq = 0;
  for (std::size_t p = 0; p < n; ++p) {
    if (!compared(mask, p)) continue;
    ++s.pixels;
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(actual[3 * p + c]) - int(expected[3 * p + c]));
      worst = std::max(worst, d);
      sum_abs += d;
      sum_sq += double(d) * d;
    }
    if (worst > 1) ++s.above_1;
    if (worst > s.max_error || s.worst_x < 0) {
      s.worst_x = static_cast<int>(p % width);
      s.worst_y = static_cast<int>(p / width);
      s.max_error = worst;
    }
  }
  if (s.pixels == 0) return s;
  const double samples = 3.0 * static_cast<double>(s.pixels);
  s.mean_error = sum_abs / samples;
  s.rmse = std::sqrt(sum_sq / samples);
  s.psnr_db = s.rmse > 0 ? 20.0 * std::log10(255.0 / s.rmse) : std::numeric_limits<double>::infinity();
  s.share_above_1 = static_cast<double>(s.above_1) / static_cast<double>(s.pixels);
  return s;
}

FloatErrorStats compare_linear(std::span<const glm::vec3> actual, std::span<const glm::vec3> expected,
                               std::span<const std::uint8_t> mask, bool clamp01) {
  assert(actual.size() == expected.size() && "float images must have the same size");
  assert((mask.empty() || mask.size() == actual.size()) && "mask must be empty or one per pixel");
  FloatErrorStats s;
  double sum_sq = 0;
  for (std::size_t p = 0; p < actual.size(); ++p) {
    if (!compared(mask, p)) continue;
    ++s.pixels;
    for (int c = 0; c < 3; ++c) {
      double a = actual[p][c], e = expected[p][c];
      if (clamp01) {
        a = std::clamp(a, 0.0, 1.0);
        e = std::clamp(e, 0.0, 1.0);
      }
      const double d = std::abs(a - e);
      s.max_abs = std::max(s.max_abs, d);
      sum_sq += d * d;
    }
  }
  if (s.pixels > 0) s.rmse = std::sqrt(sum_sq / (3.0 * static_cast<double>(s.pixels)));
  return s;
}

std::vector<std::uint8_t> diff_image_rgb8(std::span<const std::uint8_t> actual,
                                          std::span<const std::uint8_t> expected,
                                          std::span<const std::uint8_t> mask, int width, int height,
                                          int gain) {
  const std::size_t n = static_cast<std::size_t>(width) * height;
  assert(actual.size() == 3 * n && expected.size() == 3 * n && "images must be width*height RGB8");
  std::vector<std::uint8_t> out(3 * n, 0);
  for (std::size_t p = 0; p < n; ++p) {
    std::uint8_t* o = &out[3 * p];
    if (!compared(mask, p)) {
      for (int c = 0; c < 3; ++c) o[c] = static_cast<std::uint8_t>(expected[3 * p + c] / 4);
      continue;
    }
    int worst = 0;
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, std::abs(int(actual[3 * p + c]) - int(expected[3 * p + c])));
    if (worst == 1) o[2] = 255;
    if (worst > 1) o[0] = static_cast<std::uint8_t>(std::min(255, 64 + gain * worst));
  }
  return out;
}

ImageErrorStats compare_to_reference(const ReferenceImage& ref, std::span<const std::uint8_t> actual,
                                     bool include_background) {
  const auto mask = interior_mask(ref.face_id, ref.width, ref.height, include_background);
  return compare_rgb8(actual, ref.rgb8, mask, ref.width, ref.height);
}

}  // namespace pv
