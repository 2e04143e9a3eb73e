// keep_possibly_drawn (geometry/undrawn_triangles.hpp) drops only triangles
// of which every rounding of a rasteriser draws nothing: checked against
// hand-derived cases, and on a dense sphere against a simulated rasteriser
// that computes each corner in float (two summation orders, fused or not),
// snaps it to the subpixel grid (nearest and floor, with and without the
// half-pixel offset) and takes the area and the box in integers, as
// llvmpipe's triangle setup does: every dropped triangle has a negative area
// (back faces culled) or a box without a pixel centre (single-sampled).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

#include "geometry/undrawn_triangles.hpp"
#include "geometry/uv_sphere.hpp"

namespace pv {
namespace undrawn_triangles_test {
namespace {

using Tri = std::array<std::uint32_t, 3>;

// clip = position: window x = 50 (x + 1), y = 50 (y + 1).
WindowMapping identity_mapping(bool zero_to_one = false, bool culls = true, bool single_sample = false) {
  WindowMapping w;
  w.width = w.height = 100;
  w.zero_to_one_depth = zero_to_one;
  w.subpixel_bits = 8;
  w.culls_back_faces = culls;
  w.single_sample = single_sample;
  return w;
}

UndrawnCount run(const std::vector<glm::vec3>& pts, const std::vector<Tri>& tris, const WindowMapping& w,
                 std::vector<std::uint32_t>& idx) {
  idx.clear();
  for (const Tri& t : tris) idx.insert(idx.end(), t.begin(), t.end());
  return keep_possibly_drawn(pts.data(), pts.size(), glm::dvec3(0.0), idx.data(), tris.size(), w);
}

// The triangles kept, in order.
std::vector<Tri> kept(const std::vector<glm::vec3>& pts, const std::vector<Tri>& tris,
                      const WindowMapping& w) {
  std::vector<std::uint32_t> idx;
  const std::size_t n = run(pts, tris, w, idx).kept;
  std::vector<Tri> out;
  for (std::size_t f = 0; f < n; ++f) out.push_back({idx[3 * f], idx[3 * f + 1], idx[3 * f + 2]});
  return out;
}

TEST(UndrawnTriangles, HandDerivedBackFaces) {
  // Window coordinates relative to the centre, 50 per unit: (0,0), (0,25), (25,0) has
  // A = 0*0 - 25*25 = -625 (clockwise: back-facing); its mirror has +625.
  const std::vector<glm::vec3> pts = {
      {0, 0, 0},       {0, 0.5f, 0},     {0.5f, 0, 0},  // 0-2
      {0, 1e-4f, 0},   {1e-4f, 0, 0},                   // 3-4: 0.005 px legs, A = -2.5e-5 (below the bound)
      {1.5f, 0, 0},                                     // 5: outside the clip volume
      {0, 0.5f, 1.5f}, {0, 0.5f, -0.5f},                // 6, 7: depth outside, and below 0
  };
  const WindowMapping w = identity_mapping();
  const Tri back{0, 1, 2}, front{0, 2, 1}, tiny_back{0, 3, 4}, outside{0, 1, 5}, deep{0, 6, 2}, low{0, 7, 2};
  EXPECT_EQ(kept(pts, {back}, w), std::vector<Tri>{});
  EXPECT_EQ(kept(pts, {front}, w), std::vector<Tri>{front});
  EXPECT_EQ(kept(pts, {tiny_back}, w), std::vector<Tri>{tiny_back});
  EXPECT_EQ(kept(pts, {outside}, w), std::vector<Tri>{outside});
  EXPECT_EQ(kept(pts, {deep}, w), std::vector<Tri>{deep});
  EXPECT_EQ(kept(pts, {low}, w), std::vector<Tri>{});                          // -w <= z <= w
  EXPECT_EQ(kept(pts, {low}, identity_mapping(true)), std::vector<Tri>{low});  // 0 <= z <= w
  // The kept ones come first, in their order; an index past the positions is kept, never read.
  const Tri bad{0, 1, 99};
  EXPECT_EQ(kept(pts, {front, back, tiny_back, back, bad, back}, w),
            (std::vector<Tri>{front, tiny_back, bad}));
  // Four subpixel bits (GL's least) widen the margin: a back face with 0.05 px legs stays, with 8 it goes.
  const std::vector<glm::vec3> small = {{0, 0, 0}, {0, 1e-3f, 0}, {1e-3f, 0, 0}};
  WindowMapping coarse = w;
  coarse.subpixel_bits = 4;
  EXPECT_EQ(kept(small, {back}, w), std::vector<Tri>{});
  EXPECT_EQ(kept(small, {back}, coarse), std::vector<Tri>{back});
  // Without culling no back face goes.
  EXPECT_EQ(kept(pts, {back}, identity_mapping(false, false)), std::vector<Tri>{back});
  // w = x + y, x_clip = (x + y) / 4 + z, y_clip = (x - y) / 4: the corner (3e38, 3e38, 0) lands on
  // (1/4, 0) in double, but a float w overflows to infinity there (the rasteriser would put it at
  // the centre). Its terms pass 2^100, so its triangle stays; the same triangle with the corner at
  // (1, 1, 0), the same point of the window, goes (clockwise: A = -0.125 in clip units).
  WindowMapping big = w;
  glm::mat4& m = big.clip_from_position;
  m = glm::mat4(0.0f);
  m[0][0] = m[1][0] = 0.25f, m[2][0] = 1.0f;
  m[0][1] = 0.25f, m[1][1] = -0.25f;
  m[0][3] = m[1][3] = 1.0f;
  const std::vector<glm::vec3> huge = {{3e38f, 3e38f, 0}, {1, 0, 0.5f}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_EQ(kept(huge, {{0, 1, 2}}, big), (std::vector<Tri>{{0, 1, 2}}));
  EXPECT_EQ(kept(huge, {{3, 1, 2}}, big), std::vector<Tri>{});
}

// Pixel centres lie at window (i + 1/2, j + 1/2): relative to the centre of a
// 100 x 100 viewport at half-integers (50 pixels to a unit of position), of a
// 101 x 101 one at integers (50.5 to a unit).
TEST(UndrawnTriangles, HandDerivedPixelCentres) {
  auto px = [](double x, double y, double scale = 50.0) {
    return glm::vec3(float(x / scale), float(y / scale), 0.0f);
  };
  const std::vector<glm::vec3> pts = {
      px(0.1, 0.1),  px(0.4, 0.1),   px(0.1, 0.4),    // 0-2: box [0.1, 0.4]^2, no centre
      px(0.3, 0.3),  px(0.7, 0.3),   px(0.3, 0.7),    // 3-5: box [0.3, 0.7]^2 holds (0.5, 0.5)
      px(0.1, -3.0), px(0.4, 3.0),                    // 6-7: with 0, tall, but x within [0.1, 0.4]
      px(0.1, 0.1),  px(0.495, 0.1), px(0.1, 0.495),  // 8-10: 0.005 px short of a centre: within the bound
  };
  const WindowMapping w = identity_mapping(false, false, true);
  const Tri none{0, 1, 2}, holds{3, 4, 5}, tall{0, 6, 7}, near_miss{8, 9, 10};
  EXPECT_EQ(kept(pts, {none}, w), std::vector<Tri>{});
  EXPECT_EQ(kept(pts, {holds}, w), std::vector<Tri>{holds});
  EXPECT_EQ(kept(pts, {tall}, w), std::vector<Tri>{});  // one axis without a centre is enough
  EXPECT_EQ(kept(pts, {near_miss}, w), std::vector<Tri>{near_miss});
  // Multisampled: nothing goes for want of a centre.
  EXPECT_EQ(kept(pts, {none, holds, tall}, identity_mapping(false, false, false)),
            (std::vector<Tri>{none, holds, tall}));
  WindowMapping odd = w;
  odd.width = odd.height = 101;
  const std::vector<glm::vec3> odd_pts = {px(0.3, 0.3, 50.5),   px(0.7, 0.3, 50.5),  px(0.3, 0.7, 50.5),
                                          px(-0.2, -0.2, 50.5), px(0.2, -0.2, 50.5), px(-0.2, 0.2, 50.5)};
  EXPECT_EQ(kept(odd_pts, {{0, 1, 2}, {3, 4, 5}}, odd), (std::vector<Tri>{{3, 4, 5}}));  // it holds (0, 0)
  // A back face that holds no centre either counts once, as a back face.
  WindowMapping both = w;
  both.culls_back_faces = true;
  std::vector<std::uint32_t> idx;
  const UndrawnCount n = run(pts, {{0, 2, 1}, none, holds}, both, idx);
  EXPECT_EQ(n.kept, 1u);
  EXPECT_EQ(n.back_faces, 1u);
  EXPECT_EQ(n.no_centre, 1u);
}

// The simulated rasteriser's corners for one rounding: computed in float,
// snapped to 1/256 pixel (FIXED_ORDER 8); its pixel centres then lie at
// centre + 256 k.
struct Snapped {
  std::int64_t x[3], y[3], centre;
  std::int64_t area() const { return (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]); }
  // Whether [lo, hi] holds a point centre + 256 k.
  bool holds_centre(std::int64_t lo, std::int64_t hi) const {
    std::int64_t k = (lo - centre) / 256;  // rounded towards zero: one of the two nearest
    while (centre + 256 * k < lo) ++k;
    while (centre + 256 * (k - 1) >= lo) --k;
    return centre + 256 * k <= hi;
  }
  bool box_holds_centre() const {
    return holds_centre(std::min({x[0], x[1], x[2]}), std::max({x[0], x[1], x[2]})) &&
           holds_centre(std::min({y[0], y[1], y[2]}), std::max({y[0], y[1], y[2]}));
  }
};

// One corner's snapped window coordinates under one rounding.
std::array<std::int64_t, 2> snapped_corner(const glm::mat4& m, const glm::vec3& c, int w, int h,
                                           int variant) {
  const bool reversed = variant & 1, fused = variant & 2, floor_snap = variant & 4, offset = variant & 8;
  const float v[4] = {c.x, c.y, c.z, 1.0f};
  float clip[4];
  for (int k = 0; k < 4; ++k) {
    float acc = 0.0f;
    for (int j0 = 0; j0 < 4; ++j0) {
      const int j = reversed ? 3 - j0 : j0;
      acc = fused ? std::fma(m[j][k], v[j], acc) : acc + m[j][k] * v[j];
    }
    clip[k] = acc;
  }
  const float inv = 1.0f / clip[3];
  const float wx = clip[0] * inv * (0.5f * float(w)) + 0.5f * float(w) - (offset ? 0.5f : 0.0f);
  const float wy = clip[1] * inv * (0.5f * float(h)) + 0.5f * float(h) - (offset ? 0.5f : 0.0f);
  auto snap = [&](float a) {
    const float s = a * 256.0f;
    return std::int64_t(floor_snap ? std::floor(s) : std::nearbyint(s));
  };
  return {snap(wx), snap(wy)};
}

constexpr int kRoundings = 16;

// Every corner of pts under every rounding: [variant][vertex].
std::vector<std::vector<std::array<std::int64_t, 2>>> snapped_corners(const glm::mat4& m,
                                                                      const std::vector<glm::vec3>& pts,
                                                                      int w, int h) {
  std::vector<std::vector<std::array<std::int64_t, 2>>> out(kRoundings);
  for (int variant = 0; variant < kRoundings; ++variant)
    for (const glm::vec3& p : pts) out[variant].push_back(snapped_corner(m, p, w, h, variant));
  return out;
}

Snapped snapped(const std::vector<std::array<std::int64_t, 2>>& corners, const std::uint32_t* t,
                int variant) {
  Snapped out{};
  out.centre = variant & 8 ? 0 : 128;  // window i + 1/2, less the half-pixel offset, in 1/256 pixels
  for (int i = 0; i < 3; ++i) out.x[i] = corners[t[i]][0], out.y[i] = corners[t[i]][1];
  return out;
}

bool inside_clip_volume(const glm::mat4& m, const glm::vec3& p) {
  const glm::dvec4 c = glm::dmat4(m) * glm::dvec4(glm::dvec3(p), 1.0);
  return c.w > 0 && std::abs(c.x) <= c.w && std::abs(c.y) <= c.w && std::abs(c.z) <= c.w;
}

// What the test expects to go, from exact window coordinates (double): a
// triangle inside the clip volume by 1% whose area is below -0.05 pixel times
// its edges' lengths (back faces), or whose box misses every pixel centre by
// 0.05 pixel, ten times the function's bound. Each must go.
struct Clearly {
  bool back = false, no_centre = false;
};

Clearly clearly_undrawn(const glm::mat4& m, const glm::vec3* c, int w, int h) {
  double x[3], y[3];
  for (int i = 0; i < 3; ++i) {
    const glm::dvec4 q = glm::dmat4(m) * glm::dvec4(glm::dvec3(c[i]), 1.0);
    const double lim = 0.99 * q.w;
    if (!(q.w > 0) || std::abs(q.x) > lim || std::abs(q.y) > lim || std::abs(q.z) > lim) return {};
    x[i] = (q.x / q.w + 1.0) * 0.5 * w, y[i] = (q.y / q.w + 1.0) * 0.5 * h;
  }
  const double ux = x[1] - x[0], uy = y[1] - y[0], vx = x[2] - x[0], vy = y[2] - y[0];
  Clearly out;
  out.back = ux * vy - uy * vx < -0.05 * (std::abs(ux) + std::abs(uy) + std::abs(vx) + std::abs(vy));
  auto misses = [](const double* a) {  // centres at k + 1/2
    const double lo = std::min({a[0], a[1], a[2]}) - 0.05, hi = std::max({a[0], a[1], a[2]}) + 0.05;
    return std::floor(hi - 0.5) < std::ceil(lo - 0.5);
  };
  out.no_centre = misses(x) || misses(y);
  return out;
}

// A dense sphere (409,600 triangles, many far below a pixel near the
// silhouette), framed whole, far off, and cut by the viewport and the near
// plane; back faces alone, pixel centres alone, and both.
TEST(UndrawnTriangles, EveryDroppedTriangleIsUndrawnByEveryRounding) {
  const PolygonMesh sphere = uv_sphere(320, 640);
  std::vector<glm::vec3> pts;
  for (const glm::dvec3& p : sphere.positions) pts.emplace_back(p);
  constexpr int kW = 1280, kH = 720;
  struct View {
    glm::vec3 eye;
    float near_plane;
  };
  // Each view with the kinds of test it has most of (1: back faces, 2: pixel centres, 3: both): framed, all
  // three; far off (tiny triangles), the centres; cut by the near plane (large ones), the back faces.
  struct Case {
    View v;
    int tests;
  };
  const View framed{{0.3f, 0.4f, 3.2f}, 0.1f}, far{{0.5f, 1.0f, 8.9f}, 0.1f}, cut{{0.2f, -0.3f, 1.6f}, 0.75f};
  const Case cases[] = {{framed, 1}, {framed, 2}, {framed, 3}, {far, 2}, {far, 3}, {cut, 1}, {cut, 3}};
  for (const auto& [v, tests] : cases) {
    {
      SCOPED_TRACE("eye z " + std::to_string(v.eye.z) + ", tests " + std::to_string(tests));
      WindowMapping w;
      w.clip_from_position = glm::perspective(0.8f, float(kW) / kH, v.near_plane, 20.0f) *
                             glm::lookAt(v.eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
      w.width = kW, w.height = kH, w.subpixel_bits = 8;
      w.culls_back_faces = tests & 1;
      w.single_sample = tests & 2;
      std::vector<std::uint32_t> idx = sphere.face_indices;
      const std::size_t triangles = idx.size() / 3;
      const UndrawnCount n =
          keep_possibly_drawn(pts.data(), pts.size(), glm::dvec3(0.0), idx.data(), triangles, w);
      const auto rounded = snapped_corners(w.clip_from_position, pts, kW, kH);
      // The kept triangles are the original ones in order, less some: walk both lists.
      std::size_t next = 0, dropped = 0, clear_back = 0, clear_centre = 0;
      for (std::size_t f = 0; f < triangles; ++f) {
        const std::uint32_t* t = &sphere.face_indices[3 * f];
        const glm::vec3 c[3] = {pts[t[0]], pts[t[1]], pts[t[2]]};
        const Clearly clear = clearly_undrawn(w.clip_from_position, c, kW, kH);
        clear_back += clear.back, clear_centre += clear.no_centre;
        if (next < n.kept && std::equal(t, t + 3, &idx[3 * next])) {
          ++next;
          ASSERT_FALSE(w.culls_back_faces && clear.back) << "back face " << f << " kept";
          ASSERT_FALSE(w.single_sample && clear.no_centre) << "triangle " << f << " holds no centre, kept";
          continue;
        }
        ++dropped;
        for (const glm::vec3& p : c)
          ASSERT_TRUE(inside_clip_volume(w.clip_from_position, p)) << "triangle " << f;
        for (int variant = 0; variant < kRoundings; ++variant) {
          const Snapped r = snapped(rounded[variant], t, variant);
          const bool culled = w.culls_back_faces && r.area() < 0,
                     missed = w.single_sample && !r.box_holds_centre();
          ASSERT_TRUE(culled || missed) << "triangle " << f << " variant " << variant;
        }
      }
      EXPECT_EQ(next, n.kept) << "the kept triangles are not a subsequence of the mesh's";
      EXPECT_EQ(dropped, triangles - n.kept);
      EXPECT_EQ(dropped, n.back_faces + n.no_centre);
      EXPECT_TRUE(w.culls_back_faces || n.back_faces == 0);
      EXPECT_TRUE(w.single_sample || n.no_centre == 0);
      // Each view has plenty of each kind to find: framed, about half the triangles face away (a quarter
      // clearly so, the far view's being tiny), and some boxes miss every centre.
      EXPECT_GT(clear_back, v.near_plane < 0.5f ? triangles / 4 : triangles / 10);
      EXPECT_TRUE(v.near_plane > 0.5f || clear_centre > triangles / 50) << clear_centre;
    }
  }
}

}  // namespace
}  // namespace undrawn_triangles_test
}  // namespace pv
