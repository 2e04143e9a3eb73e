// Image comparison on synthetic images with statistics worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "reference/image_compare.hpp"
#include "reference/reference_renderer.hpp"

namespace pv {
namespace image_compare_test {
namespace {

TEST(ImageCompare, InteriorMaskDropsPixelsNextToAnotherId) {
  // 6 x 4 ids: columns 0-2 face 0, columns 3-5 face 1, except pixel (5, 3)
  // background. A pixel is interior when its clipped 3x3 block holds one id:
  // face 0: columns 0-1 (column 2 touches column 3) -> 8 pixels;
  // face 1: columns 4-5 minus those touching (5, 3): (4,2), (5,2), (4,3) go;
  // (5, 3) itself is background whose block also holds face 1: it goes too.
  const std::vector<std::int64_t> id{0, 0, 0, 1, 1, 1, 0, 0, 0, 1, 1, 1, 0, 0, 0, 1, 1, 1, 0, 0, 0, 1, 1, -1};
  const std::vector<std::uint8_t> expect{1, 1, 0, 0, 1, 1, 1, 1, 0, 0, 1, 1,
                                         1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0};
  EXPECT_EQ(interior_mask(id, 6, 4), expect);
}

TEST(ImageCompare, BackgroundOnlyPixelsCountOnlyOnRequest) {
  // 3 x 3 all background: every block is a single id (-1).
  const std::vector<std::int64_t> id(9, -1);
  EXPECT_EQ(interior_mask(id, 3, 3), std::vector<std::uint8_t>(9, 0));
  EXPECT_EQ(interior_mask(id, 3, 3, true), std::vector<std::uint8_t>(9, 1));
}

TEST(ImageCompare, StatisticsByHand) {
  // 4 x 4 image, 16 pixels, 48 samples. Pixel 5 differs by (3, 0, 0) and
  // pixel 10 by (1, 1, 1): sum |d| = 6, sum d^2 = 9 + 3 = 12.
  // mean = 6/48 = 0.125, RMSE = sqrt(12/48) = 0.5, PSNR = 20 log10(255/0.5),
  // max 3 at pixel 5 = (1, 1); above 1 level: pixel 5 only -> 1/16.
  std::vector<std::uint8_t> e(48, 100), a = e;
  a[3 * 5 + 0] = 103;
  for (int c = 0; c < 3; ++c) a[3 * 10 + c] = 99;
  const ImageErrorStats s = compare_rgb8(a, e, {}, 4, 4);
  EXPECT_EQ(s.pixels, 16u);
  EXPECT_EQ(s.max_error, 3);
  EXPECT_DOUBLE_EQ(s.mean_error, 0.125);
  EXPECT_DOUBLE_EQ(s.rmse, 0.5);
  EXPECT_NEAR(s.psnr_db, 20 * std::log10(510.0), 1e-12);
  EXPECT_EQ(s.above_1, 1u);
  EXPECT_DOUBLE_EQ(s.share_above_1, 1.0 / 16);
  EXPECT_EQ(s.worst_x, 1);
  EXPECT_EQ(s.worst_y, 1);
}

TEST(ImageCompare, MaskExcludesPixelsAndEqualImagesHaveInfinitePsnr) {
  // Mask out pixel 5: only the 1-level pixel remains, 15 pixels, 45 samples:
  // RMSE = sqrt(3/45); max 1; nothing above 1 level.
  std::vector<std::uint8_t> e(48, 100), a = e;
  a[3 * 5 + 0] = 103;
  for (int c = 0; c < 3; ++c) a[3 * 10 + c] = 99;
  std::vector<std::uint8_t> mask(16, 1);
  mask[5] = 0;
  const ImageErrorStats s = compare_rgb8(a, e, mask, 4, 4);
  EXPECT_EQ(s.pixels, 15u);
  EXPECT_EQ(s.max_error, 1);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(3.0 / 45));
  EXPECT_EQ(s.above_1, 0u);
  const ImageErrorStats same = compare_rgb8(e, e, {}, 4, 4);
  EXPECT_EQ(same.rmse, 0.0);
  EXPECT_TRUE(std::isinf(same.psnr_db));
}

TEST(ImageCompare, FloatComparisonClampsOnRequest) {
  // Pixel 0 differs by 0.001 in red; pixel 1 is 1.5 against 1.2 (both
  // saturate: 0 when clamped, 0.3 unclamped). 6 samples.
  const std::vector<glm::vec3> e{{0.5f, 0.5f, 0.5f}, {1.2f, 0.0f, 0.0f}};
  const std::vector<glm::vec3> a{{0.501f, 0.5f, 0.5f}, {1.5f, 0.0f, 0.0f}};
  const FloatErrorStats c = compare_linear(a, e, {});
  EXPECT_NEAR(c.max_abs, 0.001, 1e-7);
  EXPECT_NEAR(c.rmse, std::sqrt(1e-6 / 6), 1e-8);
  EXPECT_NEAR(c.max_levels(), 0.255, 3e-5);
  const FloatErrorStats u = compare_linear(a, e, {}, false);
  EXPECT_NEAR(u.max_abs, 0.3, 1e-6);
}

TEST(ImageCompare, DiffImageColoursByError) {
  // Pixels: equal -> black; 1 level -> blue; 3 levels -> red 64 + 16*3 = 112;
  // masked out -> expected / 4 (100 -> 25).
  std::vector<std::uint8_t> e(12, 100), a = e;
  a[3] = 101;
  a[6] = 97;
  const std::vector<std::uint8_t> mask{1, 1, 1, 0};
  const auto d = diff_image_rgb8(a, e, mask, 4, 1);
  const std::vector<std::uint8_t> expect{0, 0, 0, 0, 0, 255, 112, 0, 0, 25, 25, 25};
  EXPECT_EQ(d, expect);
}

TEST(ImageCompare, ToReferenceUsesTheReferenceMask) {
  // A 3 x 3 reference of one face: only the centre's block is all face 0
  // when the border ring is background.
  ReferenceImage ref;
  ref.width = ref.height = 3;
  ref.face_id = {-1, -1, -1, -1, 0, -1, -1, -1, -1};
  ref.rgb8.assign(27, 10);
  std::vector<std::uint8_t> a = ref.rgb8;
  a[0] = 200;  // a background pixel: not compared
  EXPECT_EQ(compare_to_reference(ref, a).pixels, 0u);
  EXPECT_EQ(compare_to_reference(ref, a, true).pixels, 0u);  // every block touches both ids
}

}  // namespace
}  // namespace image_compare_test
}  // namespace pv
