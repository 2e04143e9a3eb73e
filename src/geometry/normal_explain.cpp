// The lecture's triangle construction of a face normal, compared with Newell's.
#include "geometry/normal_explain.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <cstdio>

#include <glm/geometric.hpp>

#include "geometry/face_normals.hpp"

namespace pv {

const char* explain_verdict_name(ExplainVerdict v) {
  static constexpr const char* kNames[] = {"ok", "collinear", "reflex", "non_planar",
                                           "degenerate"};  // in ExplainVerdict's order
  const auto i = static_cast<std::size_t>(v);
  return i < std::size(kNames) ? kNames[i] : "?";
}

namespace {

void set_verdict(NormalExplanation& e) {
  if (!e.newell_defined) {
    e.verdict = ExplainVerdict::Degenerate;
    e.reason =
        "The polygon has no normal (fewer than three distinct points, zero area or a non-finite "
        "coordinate), so no triangle of it can give one.";
  } else if (!e.triangle_defined) {
    e.verdict = ExplainVerdict::Collinear;
    e.reason =
        "A, B and C lie on one line or coincide (to within rounding, relative to the triangle's "
        "size), so BA x BC is zero and has no direction; pick three vertices that are not collinear.";
  } else if (e.angle_rad > std::acos(0.0)) {
    e.verdict = ExplainVerdict::Reflex;
    e.reason =
        "B is a reflex vertex of the concave polygon: the triangle ABC winds against the polygon, "
        "so the right-hand rule along A, B, C points the normal the other way.";
  } else if (e.non_planarity > kNonPlanarTolerance) {
    e.verdict = ExplainVerdict::NonPlanar;
    e.reason =
        "The polygon is not planar: the plane of ABC is not the plane of the whole polygon, so its "
        "normal leans away from the polygon's vector-area normal.";
  } else {
    e.verdict = ExplainVerdict::Ok;
    e.reason =
        "ABC spans the polygon's plane and winds like the polygon, so BC x BA, normalized, is the "
        "polygon's normal.";
  }
}

}  // namespace

NormalExplanation explain_normal(std::span<const glm::dvec3> all) {
  NormalExplanation e;
  e.points = open_point_count(all);
  const std::span<const glm::dvec3> pts = all.first(e.points);
  const FaceNormal newell = polygon_normal(pts);
  e.newell_defined = !newell.degenerate;
  e.newell = newell.normal;
  if (pts.size() >= 3) {
    e.a = pts[0];
    e.b = pts[1];
    e.c = pts[2];
    e.ba = e.a - e.b;
    e.bc = e.c - e.b;
    const glm::dvec3& u = e.ba;  // the lecture's a
    const glm::dvec3& w = e.bc;  // the lecture's b
    e.p = glm::dvec3(u.y * w.z, w.x * u.z, u.x * w.y);
    e.q = glm::dvec3(w.y * u.z, u.x * w.z, w.x * u.y);
    e.ba_x_bc = e.p - e.q;
    e.bc_x_ba = -e.ba_x_bc;
    // |n| scaled by its largest component, so that it overflows only when that component does.
    const double big = std::max({std::fabs(e.ba_x_bc.x), std::fabs(e.ba_x_bc.y), std::fabs(e.ba_x_bc.z)});
    e.length = big > 0.0 && std::isfinite(big) ? big * glm::length(e.ba_x_bc / big) : glm::length(e.ba_x_bc);
    // phongview's rule for a triangle's normal decides whether ABC has one.
    e.triangle_defined = !triangle_normal(e.a, e.b, e.c).degenerate && e.length > 0.0;
    if (e.triangle_defined) e.unit = e.ba_x_bc / e.length;
  }
  if (e.triangle_defined && e.newell_defined) {
    const double d = glm::dot(e.ba_x_bc / e.length, e.newell);
    e.agrees_with_winding = d > 0.0;
    // acos is ill-conditioned near +-1; atan2 of |cross| and dot is not.
    const double s = glm::length(glm::cross(-e.unit, e.newell));
    e.angle_rad = std::atan2(s, -d);
  }
  if (e.newell_defined) e.non_planarity = polygon_non_planarity(pts, e.newell);
  set_verdict(e);
  return e;
}

std::string determinant_row(const NormalExplanation& e, int axis) {
  static const char* kRows[3] = {"n_x = a_y b_z - b_y a_z", "n_y = b_x a_z - a_x b_z",
                                 "n_z = a_x b_y - b_x a_y"};
  const double q = e.q[axis] + 0.0;  // -0 prints as 0
  char buf[160];
  const char* form = q < 0.0 ? "%s = %.6g - (%.6g) = %.6g" : "%s = %.6g - %.6g = %.6g";
  std::snprintf(buf, sizeof buf, form, kRows[axis], e.p[axis] + 0.0, q, e.ba_x_bc[axis] + 0.0);
  return buf;
}

}  // namespace pv
