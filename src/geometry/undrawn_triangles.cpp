// Triangles a rasteriser draws nothing of (geometry/undrawn_triangles.hpp has the bounds).
#include "geometry/undrawn_triangles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>

#include <glm/vec2.hpp>

#include "base/parallel.hpp"

namespace pv {
namespace {

// Twice gamma_4 for float (4u / (1 - 4u), u = 2^-24): the error of a dot
// product of four terms in any order, fused or not, twice over. It also
// stands for one rounded division, reciprocal or multiply-add below.
constexpr double kG = 8.0 * 0x1p-24;
// A corner whose float error could pass this many pixels makes its triangles stay.
constexpr double kMaxCornerError = 1.0 / 128.0;
// What a dot product's terms and partial sums can lose to underflow (subnormals, or
// flushed to zero), twice over: 8 roundings of at most 2^-126 each, on top of kG s.
constexpr double kUnderflow = 16.0 * 0x1p-126;
// Above this, a term or partial sum might overflow a float on the rasteriser (where
// the relative bound no longer holds): such a corner's triangles stay.
constexpr double kMaxTerms = 0x1p100;

// Window coordinates relative to the viewport's centre for corners [b, e)
// (NaN where the bound does not hold); returns the largest error bound among the others.
//
// A corner's bound: the rasteriser's clip coordinates are c_k + a_k, |a_k| <= a(s_k)
// = kG s_k + kUnderflow (s_k: the sum of the magnitudes of c_k's four terms, at most
// kMaxTerms); x / w then moves by at most (a(s_x) + |x / w| a(s_w)) / (w - a(s_w)),
// and its division, the scale by W / 2 and the offset by W / 2 add kG each
// (|x / w| < 1 inside the clip volume). With a(s_w) <= w / 1024 (or the corner is
// left out) that is at most
//   W / 2 (kG (s_x + s_w + 2 kUnderflow / kG) / w (1 + 1/1000) (1 + kG) + 3 kG).
template <class P>
double window_corners(const P* pos, std::size_t b, std::size_t e, const glm::dvec3& origin,
                      const WindowMapping& w, glm::vec2* out) {
  const glm::mat4& m = w.clip_from_position;
  const double sx = 0.5 * w.width, sy = 0.5 * w.height, scale = std::max(sx, sy);
  const double per_ratio = scale * kG * 1.001 * (1.0 + kG), fixed = scale * 3.0 * kG;
  constexpr float nan = std::numeric_limits<float>::quiet_NaN();
  double worst_ratio = 0.0;  // the largest (s_x or s_y, + s_w) / w of the corners kept
  for (std::size_t i = b; i < e; ++i) {
    const glm::vec3 r(glm::dvec3(pos[i]) - origin);  // what the shader reads
    double c[4], s[4];  // clip coordinates (exact but for double rounding) and their terms' magnitudes
    for (int k = 0; k < 4; ++k) {
      const double t0 = double(m[0][k]) * r.x, t1 = double(m[1][k]) * r.y, t2 = double(m[2][k]) * r.z,
                   t3 = double(m[3][k]);
      c[k] = t0 + t1 + t2 + t3;
      s[k] = std::abs(t0) + std::abs(t1) + std::abs(t2) + std::abs(t3);
    }
    double a[4];  // the rasteriser's clip coordinates lie within these of c
    for (int k = 0; k < 4; ++k) a[k] = kG * s[k] + kUnderflow;
    const double aw = a[3], w_low = c[3] - aw;  // the rasteriser's w is at least w_low
    const bool inside =
        std::max({s[0], s[1], s[2], s[3]}) <= kMaxTerms && aw <= c[3] / 1024.0 &&
        std::abs(c[0]) + a[0] < w_low && std::abs(c[1]) + a[1] < w_low &&
        (w.zero_to_one_depth ? c[2] - a[2] > 0.0 && c[2] + a[2] < w_low : std::abs(c[2]) + a[2] < w_low);
    out[i] = {nan, nan};
    if (!inside) continue;  // clipped, near a plane or the eye: stays
    const double inv = 1.0 / c[3];
    const double ratio = (std::max(s[0], s[1]) + s[3] + 2.0 * kUnderflow / kG) * inv;
    if (!(per_ratio * ratio + fixed <= kMaxCornerError)) continue;
    out[i] = {float(sx * c[0] * inv), float(sy * c[1] * inv)};
    worst_ratio = std::max(worst_ratio, ratio);
  }
  return per_ratio * worst_ratio + fixed;
}

using Verdict = UndrawnTest::Verdict;
using Tests = UndrawnTest::Tests;

// floor(x) for |x| < 2^62, without a call to libm (the baseline x86-64 has no
// rounding instruction): window coordinates lie within the viewport.
double floor_near(double x) {
  const double t = double(std::int64_t(x));  // towards zero
  return t > x ? t - 1.0 : t;
}

// Whether [lo - d, hi + d] holds no point o + k, k an integer.
bool no_centre_between(double lo, double hi, double o, double d) {
  return floor_near(hi + d - o) < -floor_near(-(lo - d - o));  // floor(b) < ceil(a)
}

// Whether the rasteriser culls (a, b, c) whatever its rounding (none NaN).
bool surely_back(const glm::vec2& a, const glm::vec2& b, const glm::vec2& c, double d) {
  const double ux = double(b.x) - a.x, uy = double(b.y) - a.y;
  const double vx = double(c.x) - a.x, vy = double(c.y) - a.y;
  const double p = ux * vy, q = uy * vx;
  const double bound = 2.0 * d * (std::abs(ux) + std::abs(uy) + std::abs(vx) + std::abs(vy)) + 8.0 * d * d +
                       kG * (std::abs(p) + std::abs(q));  // also a float area's own rounding
  return p - q < -bound;
}

// Whether the box of these corners (none NaN), widened by d, holds no pixel centre.
template <std::size_t N>
bool surely_no_centre(const glm::vec2 (&corners)[N], const Tests& t) {
  float lx = corners[0].x, hx = lx, ly = corners[0].y, hy = ly;
  for (const glm::vec2& p : corners)
    lx = std::min(lx, p.x), hx = std::max(hx, p.x), ly = std::min(ly, p.y), hy = std::max(hy, p.y);
  return no_centre_between(lx, hx, t.ox, t.d) || no_centre_between(ly, hy, t.oy, t.d);
}

Verdict verdict(const glm::vec2& a, const glm::vec2& b, const glm::vec2& c, const Tests& t) {
  if (std::isnan(a.x) || std::isnan(b.x) || std::isnan(c.x)) return Verdict::Kept;
  if (t.back_faces && surely_back(a, b, c, t.d)) return Verdict::BackFace;
  const glm::vec2 corners[3] = {a, b, c};
  if (t.centres && surely_no_centre(corners, t)) return Verdict::NoCentre;
  return Verdict::Kept;
}

// Compacts triangles [b, e) to the front of their range.
UndrawnCount compact(const UndrawnTest& test, std::uint32_t* idx, std::size_t b, std::size_t e) {
  UndrawnCount n;
  std::size_t out = b;
  for (std::size_t f = b; f < e; ++f) {
    const std::uint32_t i0 = idx[3 * f], i1 = idx[3 * f + 1], i2 = idx[3 * f + 2];
    const Verdict v = test.triangle(i0, i1, i2);
    if (v == Verdict::BackFace) {
      ++n.back_faces;
    } else if (v == Verdict::NoCentre) {
      ++n.no_centre;
    } else {
      idx[3 * out] = i0, idx[3 * out + 1] = i1, idx[3 * out + 2] = i2;
      ++out;
    }
  }
  n.kept = out - b;
  return n;
}

template <class P>
UndrawnCount keep(const P* pos, std::size_t count, const glm::dvec3& origin, std::uint32_t* idx,
                  std::size_t triangles, const WindowMapping& w) {
  UndrawnCount all;
  all.kept = triangles;
  if (triangles == 0) return all;
  const UndrawnTest test(pos, count, origin, w);
  if (!test.active()) return all;
  const std::size_t tmid = triangles / 2;
  UndrawnCount part[2];
  in_two_parts(triangles, [&](int k) {
    part[k] = k ? compact(test, idx, tmid, triangles) : compact(test, idx, 0, tmid);
  });
  std::memmove(idx + 3 * part[0].kept, idx + 3 * tmid, 3 * part[1].kept * sizeof(std::uint32_t));
  return {part[0].kept + part[1].kept, part[0].back_faces + part[1].back_faces,
          part[0].no_centre + part[1].no_centre};
}

}  // namespace

template <class P>
void UndrawnTest::init(const P* pos, std::size_t count, const glm::dvec3& origin, const WindowMapping& w) {
  count_ = count;
  if (count == 0 || w.width <= 0 || w.height <= 0 || !(w.culls_back_faces || w.single_sample)) return;
  win_ = std::make_unique_for_overwrite<glm::vec2[]>(count);
  const std::size_t vmid = count / 2;
  double worst[2] = {0.0, 0.0};
  in_two_parts(count, [&](int k) {
    worst[k] = k ? window_corners(pos, vmid, count, origin, w, win_.get())
                 : window_corners(pos, 0, vmid, origin, w, win_.get());
  });
  // The float window coordinates stored above are rounded once more.
  t_.d = snap_error_px(w) + std::max(worst[0], worst[1]) + 0x1p-23 * 0.5 * std::max(w.width, w.height);
  t_.ox = 0.5 - 0.5 * w.width, t_.oy = 0.5 - 0.5 * w.height;  // window x = X + width / 2
  t_.back_faces = w.culls_back_faces, t_.centres = w.single_sample;
}

UndrawnTest::UndrawnTest(const glm::vec3* positions, std::size_t count, const glm::dvec3& origin,
                         const WindowMapping& w) {
  init(positions, count, origin, w);
}

UndrawnTest::UndrawnTest(const glm::dvec3* positions, std::size_t count, const glm::dvec3& origin,
                         const WindowMapping& w) {
  init(positions, count, origin, w);
}

UndrawnTest::Verdict UndrawnTest::triangle(std::uint32_t i0, std::uint32_t i1, std::uint32_t i2) const {
  if (!win_ || i0 >= count_ || i1 >= count_ || i2 >= count_) return Verdict::Kept;
  return verdict(win_[i0], win_[i1], win_[i2], t_);
}

UndrawnTest::Verdict UndrawnTest::quad(const std::uint32_t* c) const {
  if (!win_ || c[0] >= count_ || c[1] >= count_ || c[2] >= count_ || c[3] >= count_) return Verdict::Kept;
  const glm::vec2 p[4] = {win_[c[0]], win_[c[1]], win_[c[2]], win_[c[3]]};
  if (std::isnan(p[0].x) || std::isnan(p[1].x) || std::isnan(p[2].x) || std::isnan(p[3].x))
    return Verdict::Kept;
  // The triangle at corner k is (k - 1, k, k + 1); a cut into (0, 1, 2), (0, 2, 3)
  // takes those at corners 1 and 3, the other cut those at 0 and 2, each from
  // any of its corners (the bound of the area is not the same from each).
  auto back = [&](int k) {
    const glm::vec2 &u = p[(k + 3) % 4], &v = p[k], &w = p[(k + 1) % 4];
    return surely_back(u, v, w, t_.d) && surely_back(v, w, u, t_.d) && surely_back(w, u, v, t_.d);
  };
  if (t_.back_faces && back(0) && back(1) && back(2) && back(3)) return Verdict::BackFace;
  // Each of them lies in the quad's box.
  if (t_.centres && surely_no_centre(p, t_)) return Verdict::NoCentre;
  return Verdict::Kept;
}

// Fewer bits than GL's 4 (a driver out of the specification) are taken as they are, down to none.
double snap_error_px(const WindowMapping& w) {
  return std::ldexp(1.0, -(std::clamp(w.subpixel_bits, 1, 16) - 1));
}

UndrawnCount keep_possibly_drawn(const glm::vec3* positions, std::size_t count, const glm::dvec3& origin,
                                 std::uint32_t* indices, std::size_t triangles, const WindowMapping& w) {
  return keep(positions, count, origin, indices, triangles, w);
}

UndrawnCount keep_possibly_drawn(const glm::dvec3* positions, std::size_t count, const glm::dvec3& origin,
                                 std::uint32_t* indices, std::size_t triangles, const WindowMapping& w) {
  return keep(positions, count, origin, indices, triangles, w);
}

}  // namespace pv
