// Flat face normals: Newell's vector area (double, about the centroid, scaled
// by a power of two so nothing under- or overflows), the triangle methods the
// accuracy report compares, and the classification of polygons.
#include "geometry/face_normals.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <cstdint>
#include <cstring>
#include <limits>

#include <glm/geometric.hpp>

#include "geometry/polygon_projection.hpp"

namespace pv {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr float kEpsF = std::numeric_limits<float>::epsilon();

using detail::cross_normal;
using detail::finite3;

FaceNormal non_finite_face() {
  FaceNormal f;
  f.non_finite = true;
  return f;
}

// Unit normal from a vector area v of length len, or degenerate when len is
// not above tol (or not finite).
FaceNormal finish(const glm::dvec3& v, double len, double tol) {
  FaceNormal f;
  if (!(len > tol) || !std::isfinite(len)) return f;
  f.normal = v / len;
  f.degenerate = false;
  return f;
}

// a*b - c*d with one rounding error (Kahan): w = c*d exactly split by FMA.
double diff_of_products(double a, double b, double c, double d) {
  const double w = c * d;
  const double e = std::fma(-c, d, w);  // w - c*d, exact
  const double f = std::fma(a, b, -w);
  return f + e;
}

// 2^-floor(log2 s) for finite s > 0: built from s's exponent bits where it
// is a normal double with a normal inverse (no library call), else by ldexp.
double inverse_power_of_two(double s) {
  std::uint64_t bits;
  std::memcpy(&bits, &s, sizeof bits);
  const auto biased = static_cast<int>((bits >> 52) & 0x7ff);  // 1023 + floor(log2 s) for normal s
  if (biased > 1 && biased < 2046) {
    const std::uint64_t inverse = std::uint64_t(2046 - biased) << 52;  // 1023 - floor(log2 s), biased
    double k;
    std::memcpy(&k, &inverse, sizeof k);
    return k;
  }
  return std::ldexp(1.0, -std::ilogb(s));
}

// Newell's sum about the centroid: A = sum_i (p_i - c) x (p_{i+1} - c), with
// the p_i - c scaled by 2^-k (exact) so the largest coordinate is in [1, 2).
FaceNormal newell_double(std::span<const glm::dvec3> pts) {
  const std::size_t n = pts.size();
  const double inv_n = 1.0 / static_cast<double>(n);
  glm::dvec3 c(0.0);
  for (const auto& p : pts) c += p * inv_n;  // scaled before summing: no overflow
  double s = 0.0;
  for (const auto& p : pts) {  // branch-free: the values are finite or infinite, never NaN
    const glm::dvec3 d = p - c;
    s = std::max(s, std::max(std::fabs(d.x), std::max(std::fabs(d.y), std::fabs(d.z))));
  }
  if (!(s > 0.0) || !std::isfinite(s)) return FaceNormal{};
  const double k = inverse_power_of_two(s);  // a power of two: exact scaling
  glm::dvec3 v(0.0);
  glm::dvec3 prev = (pts[n - 1] - c) * k;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 cur = (pts[i] - c) * k;
    v += glm::cross(prev, cur);
    prev = cur;
  }
  const double sk = s * k;  // in [1, 2)
  return finish(v, glm::length(v), kDegenerateUlps * static_cast<double>(n) * kEps * sk * sk);
}

FaceNormal triangle_float(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::vec3 fa(a), e1 = glm::vec3(b) - fa, e2 = glm::vec3(c) - fa;
  const glm::vec3 v = glm::cross(e1, e2);
  const float len = glm::length(v);
  const float tol = 8.0f * kEpsF * glm::length(e1) * glm::length(e2);
  return finish(glm::dvec3(v), static_cast<double>(len), static_cast<double>(tol));
}

FaceNormal triangle_double(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, bool kahan) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  glm::dvec3 v = glm::cross(e1, e2);
  if (kahan)
    v = glm::dvec3(diff_of_products(e1.y, e2.z, e1.z, e2.y), diff_of_products(e1.z, e2.x, e1.x, e2.z),
                   diff_of_products(e1.x, e2.y, e1.y, e2.x));
  const double tol = 8.0 * kEps * glm::length(e1) * glm::length(e2);
  return finish(v, glm::length(v), tol);
}

// Newell in float about the first vertex, no scaling: the naive GPU-style sum.
FaceNormal newell_float(std::span<const glm::dvec3> pts) {
  const glm::vec3 o(pts[0]);
  glm::vec3 v(0.0f);
  float s = 0.0f;
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const glm::vec3 p = glm::vec3(pts[i]) - o, q = glm::vec3(pts[i + 1]) - o;
    v += glm::cross(p, q);
    s = std::max({s, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  }
  const float tol = kDegenerateUlps * static_cast<float>(pts.size()) * kEpsF * s * s;
  return finish(glm::dvec3(v), static_cast<double>(glm::length(v)), static_cast<double>(tol));
}

}  // namespace

const char* normal_method_name(NormalMethod m) {
  static constexpr const char* kNames[] = {"triangle-float", "triangle-double", "triangle-kahan",
                                           "newell-float", "newell-double"};  // in NormalMethod's order
  const auto i = static_cast<std::size_t>(m);
  return i < std::size(kNames) ? kNames[i] : "?";
}

std::size_t open_point_count(std::span<const glm::dvec3> pts) {
  std::size_t n = pts.size();
  if (n >= 2 && pts[n - 1] == pts[0]) --n;
  return n;
}

// triangle_normal (inline in the header) beyond cross_normal's range.
FaceNormal detail::triangle_normal_scaled(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 tri[3] = {a, b, c};
  if (!finite3(a) || !finite3(b) || !finite3(c)) return non_finite_face();
  return newell_double(tri);
}

FaceNormal quad_normal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  FaceNormal f;
  const bool finite = finite3(a) && finite3(b) && finite3(c) && finite3(d);
  if (!finite) return non_finite_face();
  if (cross_normal(c - a, d - b, 4.0, f)) return f;
  const glm::dvec3 quad[4] = {a, b, c, d};
  return newell_double(quad);
}

FaceNormal polygon_normal(std::span<const glm::dvec3> all, NormalMethod method) {
  const std::span<const glm::dvec3> pts = all.first(open_point_count(all));
  if (!std::all_of(pts.begin(), pts.end(), finite3)) return non_finite_face();
  if (pts.size() < 3) return FaceNormal{};
  switch (method) {
    case NormalMethod::TriangleFloat:
      return triangle_float(pts[0], pts[1], pts[2]);
    case NormalMethod::TriangleDouble:
      return triangle_double(pts[0], pts[1], pts[2], false);
    case NormalMethod::TriangleKahan:
      return triangle_double(pts[0], pts[1], pts[2], true);
    case NormalMethod::NewellFloat:
      return newell_float(pts);
    case NormalMethod::NewellDouble:
      break;
  }
  if (pts.size() == 3) return triangle_normal(pts[0], pts[1], pts[2]);
  if (pts.size() == 4) return quad_normal(pts[0], pts[1], pts[2], pts[3]);
  return newell_double(pts);
}

std::vector<FaceNormal> face_normals(const PolygonMesh& mesh, NormalMethod method) {
  std::vector<FaceNormal> out(mesh.face_count());
  std::vector<glm::dvec3> pts;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto idx = mesh.face(f);
    if (idx.size() == 3 && method == NormalMethod::NewellDouble) {
      out[f] = triangle_normal(mesh.positions[idx[0]], mesh.positions[idx[1]], mesh.positions[idx[2]]);
      continue;
    }
    if (idx.size() == 4 && method == NormalMethod::NewellDouble) {
      const glm::dvec3 *p = mesh.positions.data(), &a = p[idx[0]], &d = p[idx[3]];
      if (d != a) {  // a closed triangle is left to polygon_normal
        out[f] = quad_normal(a, p[idx[1]], p[idx[2]], d);
        continue;
      }
    }
    mesh.face_points(f, pts);
    out[f] = polygon_normal(pts, method);
  }
  return out;
}

double polygon_non_planarity(std::span<const glm::dvec3> all, const glm::dvec3& normal) {
  const std::span<const glm::dvec3> pts = all.first(open_point_count(all));
  if (pts.size() < 4 || normal == glm::dvec3(0.0)) return 0.0;
  glm::dvec3 c(0.0);
  Bounds b;
  for (const auto& p : pts) {
    c += p / static_cast<double>(pts.size());
    b.add(p);
  }
  double dmax = 0.0;  // distance of a vertex from the plane through c with normal n
  for (const auto& p : pts) dmax = std::max(dmax, std::fabs(glm::dot(p - c, normal)));
  const double diag = glm::length(b.hi - b.lo);
  return diag > 0.0 ? dmax / diag : 0.0;
}

bool polygon_is_convex(std::span<const glm::dvec3> all, const glm::dvec3& normal) {
  const std::span<const glm::dvec3> pts = all.first(open_point_count(all));
  if (normal == glm::dvec3(0.0) || pts.size() < 3) return false;
  if (pts.size() == 3) return true;
  thread_local std::vector<glm::dvec2> q;
  project_polygon(pts, normal, q);
  q.erase(std::unique(q.begin(), q.end()), q.end());  // repeated vertices
  while (q.size() > 1 && q.back() == q.front()) q.pop_back();
  const std::size_t n = q.size();
  if (n < 3) return false;
  int x_sign_changes = 0, last_sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 &a = q[i == 0 ? n - 1 : i - 1], &b = q[i], &c = q[i + 1 == n ? 0 : i + 1];
    const double turn = orient2d(a, b, c);  // (b-a) x (c-b): left turn > 0
    // A reflex vertex; the scale (>= 0) matters only for a right turn.
    if (turn < 0.0 && turn < -1e-12 * (glm::length(b - a) * glm::length(c - b))) return false;
    const double dx = c.x - b.x;
    const int sgn = (dx > 0.0) - (dx < 0.0);
    if (sgn != 0) {
      if (last_sign != 0 && sgn != last_sign) ++x_sign_changes;
      last_sign = sgn;
    }
  }
  // Closing the loop: the first non-zero sign against the last one.
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = q[i + 1 == n ? 0 : i + 1].x - q[i].x;
    const int sgn = (dx > 0.0) - (dx < 0.0);
    if (sgn != 0) {
      if (sgn != last_sign) ++x_sign_changes;
      break;
    }
  }
  return x_sign_changes <= 2;  // winds once: a simple convex polygon
}

FaceClassification classify_faces(const PolygonMesh& mesh, std::span<const FaceNormal> normals) {
  FaceClassification out;
  std::vector<glm::dvec3> pts;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto fi = static_cast<std::uint32_t>(f);
    if (normals[f].degenerate) {
      out.degenerate.push_back(fi);
      continue;
    }
    if (mesh.face(f).size() <= 3) continue;  // a triangle is planar and convex
    mesh.face_points(f, pts);
    if (polygon_non_planarity(pts, normals[f].normal) > kNonPlanarTolerance) out.non_planar.push_back(fi);
    if (!polygon_is_convex(pts, normals[f].normal)) out.concave.push_back(fi);
  }
  return out;
}

}  // namespace pv
