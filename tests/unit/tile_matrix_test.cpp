// tile_matrix: a point that projects to pixel (px, py) of the whole image
// projects to (px - x, py - y) of the tile (pixel convention: x from the
// left, y from the top).
#include <gtest/gtest.h>

#include "scene/camera.hpp"

namespace pv {
namespace {

// Window coordinates (x from the left, y from the top) of p under m.
glm::dvec2 to_pixels(const glm::dmat4& m, const glm::dvec3& p, int w, int h) {
  const glm::dvec4 c = m * glm::dvec4(p, 1.0);
  return {(c.x / c.w + 1.0) * 0.5 * w, (1.0 - c.y / c.w) * 0.5 * h};
}

TEST(TileMatrix, TilePixelsAreTheWholeImagesShifted) {
  Camera cam;
  cam.eye = {1, 2, 7};
  cam.target = {0, 0.5, 0};
  const int W = 640, H = 480;
  const glm::dmat4 full = projection_matrix(cam, double(W) / H) * view_matrix(cam, glm::dvec3(0.0));
  const ImageTile tiles[] = {{W, H, 0, 0}, {W, H, 0, 100}, {W, H, 300, 7}, {W, H, 0, 470}};
  const int sizes[][2] = {{W, 64}, {W, 64}, {50, 30}, {W, 64}};  // the last reaches past the bottom
  for (int t = 0; t < 4; ++t) {
    const int w = sizes[t][0], h = sizes[t][1];
    const glm::dmat4 m = tile_matrix(tiles[t], w, h) * full;
    for (const glm::dvec3 p : {glm::dvec3(0, 0, 0), {0.3, -0.2, 1}, {-1, 1.2, -0.5}}) {
      const glm::dvec2 a = to_pixels(full, p, W, H), b = to_pixels(m, p, w, h);
      EXPECT_NEAR(b.x, a.x - tiles[t].x, 1e-9) << "tile " << t;
      EXPECT_NEAR(b.y, a.y - tiles[t].y, 1e-9) << "tile " << t;
    }
  }
  EXPECT_EQ(tile_matrix(ImageTile{}, 10, 10), glm::dmat4(1.0));
}

}  // namespace
}  // namespace pv
