// Flat face normals: one unit vector per polygon, oriented by its winding.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "geometry/polygon_mesh.hpp"

namespace pv {

// The methods the accuracy report compares. NewellDouble is the default.
enum class NormalMethod {
  TriangleFloat,   // the seed's (B-A) x (C-A) at the first corner, float
  TriangleDouble,  // the same in double
  TriangleKahan,   // the same with Kahan's FMA difference of products (double)
  NewellFloat,     // Newell's vector area in float about the first vertex
  NewellDouble,    // Newell's vector area in double about the centroid
};

const char* normal_method_name(NormalMethod m);

struct FaceNormal {
  glm::dvec3 normal{0.0};  // unit, or exactly zero when degenerate
  bool degenerate = true;
  bool non_finite = false;  // a coordinate is NaN or Inf (then degenerate too)
};

// A face is degenerate when its vector area is at most this many units of
// double rounding (times its vertex count) relative to its size squared:
// |A| <= kDegenerateUlps * n * eps * s^2, s = the largest coordinate of the
// face relative to its centroid. Larger areas are resolved to about 1e-12 rad.
constexpr double kDegenerateUlps = 16.0;

// A face is non-planar when a vertex lies farther than this fraction of the
// face's diameter (its bounding-box diagonal) from the plane through its
// centroid with its Newell normal.
constexpr double kNonPlanarTolerance = 1e-5;

// The normal of one polygon given by its points, in winding order. A last
// point equal to the first is ignored (the same polygon, closed explicitly).
FaceNormal polygon_normal(std::span<const glm::dvec3> pts, NormalMethod method = NormalMethod::NewellDouble);

// Newell's normal of a triangle in double: the fast path that polygon_normal
// and the flat vertex buffer share. About A, Newell's sum reduces to (B-A)x(C-A).
// Inline (every triangle of a mesh passes here): the cross product while the
// edges' squares stay far from under- and overflow, else the scaled sum.
namespace detail {
inline bool finite3(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}
// The fast path of the triangle and the quad: the vector area v of edges or
// diagonals e1, e2 of a face of n corners while their squares stay far from
// under/overflow (NaN fails the range test). False when the caller must take
// the scaled Newell sum.
inline bool cross_normal(const glm::dvec3& e1, const glm::dvec3& e2, double n, FaceNormal& f) {
  const glm::dvec3 v = glm::cross(e1, e2);
  const double vv = glm::dot(v, v);
  const double m = std::max(glm::dot(e1, e1), glm::dot(e2, e2));  // size squared
  if (!(m >= 1e-140 && m <= 1e140)) return false;
  const double tol = kDegenerateUlps * n * std::numeric_limits<double>::epsilon() * m;
  f = FaceNormal{};
  if (vv > tol * tol) {
    f.normal = v * (1.0 / std::sqrt(vv));
    f.degenerate = false;
  }
  return true;
}
FaceNormal triangle_normal_scaled(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);
}  // namespace detail
inline FaceNormal triangle_normal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  FaceNormal f;  // Newell about a: the other two terms vanish
  if (!detail::cross_normal(b - a, c - a, 3.0, f)) return detail::triangle_normal_scaled(a, b, c);
  if (f.degenerate) f.non_finite = !detail::finite3(a) || !detail::finite3(b) || !detail::finite3(c);
  return f;
}

// Newell's normal of a quadrilateral ABCD in double: its four-term sum is
// exactly (C-A)x(D-B), the cross product of the diagonals (expand both). The
// degeneracy test is the triangle's, relative to the longer diagonal squared.
FaceNormal quad_normal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

// One normal per face of the mesh, in face order.
std::vector<FaceNormal> face_normals(const PolygonMesh& mesh,
                                     NormalMethod method = NormalMethod::NewellDouble);

// The number of points of a polygon once a closing point equal to the first
// is dropped.
std::size_t open_point_count(std::span<const glm::dvec3> pts);

// Largest distance of a vertex from the plane (centroid, normal), divided by
// the face's bounding-box diagonal; 0 for degenerate faces.
double polygon_non_planarity(std::span<const glm::dvec3> pts, const glm::dvec3& normal);

// True when the polygon, seen along its normal, turns the same way at every
// vertex (collinear vertices allowed) and winds once: a fan then covers it.
bool polygon_is_convex(std::span<const glm::dvec3> pts, const glm::dvec3& normal);

// Face indices (ascending) of the degenerate, non-planar and concave faces.
struct FaceClassification {
  std::vector<std::uint32_t> degenerate;
  std::vector<std::uint32_t> non_planar;  // non-degenerate faces only
  std::vector<std::uint32_t> concave;     // non-degenerate faces only
};
FaceClassification classify_faces(const PolygonMesh& mesh, std::span<const FaceNormal> normals);

}  // namespace pv
