// keep_possibly_front_facing (geometry/back_faces.hpp) drops only triangles
// that every rounding of a rasteriser culls: checked against hand-derived
// cases, and on a dense sphere against a simulated rasteriser that computes
// each corner in float (two summation orders, fused or not), snaps it to the
// subpixel grid (nearest and floor, with and without the half-pixel offset)
// and takes the area in integers, as llvmpipe's triangle setup does.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

#include "geometry/back_faces.hpp"
#include "geometry/uv_sphere.hpp"

namespace pv {
namespace {

using Tri = std::array<std::uint32_t, 3>;

WindowMapping identity_mapping(bool zero_to_one = false) {
  WindowMapping w;  // clip = position: window x = 50 (x + 1), y = 50 (y + 1)
  w.width = w.height = 100;
  w.zero_to_one_depth = zero_to_one;
  w.subpixel_bits = 8;
  return w;
}

// Runs the function on triangles over pts; returns the triangles kept, in order.
std::vector<Tri> kept(const std::vector<glm::vec3>& pts, const std::vector<Tri>& tris,
                      const WindowMapping& w) {
  std::vector<std::uint32_t> idx;
  for (const Tri& t : tris) idx.insert(idx.end(), t.begin(), t.end());
  const std::size_t n =
      keep_possibly_front_facing(pts.data(), pts.size(), glm::dvec3(0.0), idx.data(), tris.size(), w);
  std::vector<Tri> out;
  for (std::size_t f = 0; f < n; ++f) out.push_back({idx[3 * f], idx[3 * f + 1], idx[3 * f + 2]});
  return out;
}

TEST(BackFaces, HandDerivedCases) {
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
}

// The simulated rasteriser's doubled area for one rounding: corners in float,
// snapped to 1/256 pixel (FIXED_ORDER 8), the area in 64-bit integers.
std::int64_t snapped_area(const glm::mat4& m, const glm::vec3* c, int w, int h, int variant) {
  const bool reversed = variant & 1, fused = variant & 2, floor_snap = variant & 4, offset = variant & 8;
  std::int64_t x[3], y[3];
  for (int i = 0; i < 3; ++i) {
    const float v[4] = {c[i].x, c[i].y, c[i].z, 1.0f};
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
    x[i] = snap(wx), y[i] = snap(wy);
  }
  return (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
}

bool inside_clip_volume(const glm::mat4& m, const glm::vec3& p) {
  const glm::dvec4 c = glm::dmat4(m) * glm::dvec4(glm::dvec3(p), 1.0);
  return c.w > 0 && std::abs(c.x) <= c.w && std::abs(c.y) <= c.w && std::abs(c.z) <= c.w;
}

// A dense sphere (409,600 triangles, many far below a pixel near the
// silhouette), framed whole and then cut by the viewport and the near plane.
TEST(BackFaces, EveryDroppedTriangleIsCulledByEveryRounding) {
  const PolygonMesh sphere = uv_sphere(320, 640);
  std::vector<glm::vec3> pts;
  for (const glm::dvec3& p : sphere.positions) pts.emplace_back(p);
  constexpr int kW = 1280, kH = 720;
  struct View {
    glm::vec3 eye;
    float near_plane;
    std::size_t least_dropped;  // of 409,600
  };
  const View views[] = {{{0.3f, 0.4f, 3.2f}, 0.1f, 180'000}, {{0.2f, -0.3f, 1.6f}, 0.75f, 40'000}};
  for (const View& v : views) {
    SCOPED_TRACE(v.near_plane);
    WindowMapping w;
    w.clip_from_position = glm::perspective(0.8f, float(kW) / kH, v.near_plane, 10.0f) *
                           glm::lookAt(v.eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
    w.width = kW, w.height = kH, w.subpixel_bits = 8;
    std::vector<std::uint32_t> idx = sphere.face_indices;
    const std::size_t triangles = idx.size() / 3;
    const std::size_t n =
        keep_possibly_front_facing(pts.data(), pts.size(), glm::dvec3(0.0), idx.data(), triangles, w);
    // The kept triangles are the original ones in order, less some: walk both lists.
    std::size_t next = 0, dropped = 0, checked = 0;
    for (std::size_t f = 0; f < triangles; ++f) {
      const std::uint32_t* t = &sphere.face_indices[3 * f];
      if (next < n && std::equal(t, t + 3, &idx[3 * next])) {
        ++next;
        continue;
      }
      ++dropped;
      const glm::vec3 c[3] = {pts[t[0]], pts[t[1]], pts[t[2]]};
      for (const glm::vec3& p : c)
        ASSERT_TRUE(inside_clip_volume(w.clip_from_position, p)) << "triangle " << f;
      for (int variant = 0; variant < 16; ++variant)
        ASSERT_LT(snapped_area(w.clip_from_position, c, kW, kH, variant), 0)
            << "triangle " << f << " variant " << variant;
      ++checked;
    }
    EXPECT_EQ(next, n) << "the kept triangles are not a subsequence of the mesh's";
    EXPECT_EQ(dropped, triangles - n);
    EXPECT_GE(dropped, v.least_dropped);
    EXPECT_EQ(checked, dropped);
  }
}

}  // namespace
}  // namespace pv
