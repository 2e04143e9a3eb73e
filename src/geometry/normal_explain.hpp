// The lecture's construction of a polygon's normal, step by step: triangle
// ABC from the first three vertices, BA and BC from B, their cross product by
// the determinant, its length and unit vector, both orders, and how it
// compares with Newell's normal (the one phongview uses). GL-free.
#pragma once
#include <span>
#include <string>

#include <glm/vec3.hpp>

namespace pv {

// What the triangle method gives for this polygon (docs/contract.md, Normals).
enum class ExplainVerdict {
  Ok,          // ABC's right-hand normal is the polygon's normal
  Collinear,   // A, B, C collinear or coincident: BA x BC has no direction
  Reflex,      // B is a reflex vertex: ABC winds against the polygon
  NonPlanar,   // the polygon is not planar: ABC's plane is not the polygon's
  Degenerate,  // the polygon itself has no normal
};

const char* explain_verdict_name(ExplainVerdict v);  // "ok", "collinear", ...

struct NormalExplanation {
  std::size_t points = 0;             // polygon points, a closing repeat of the first dropped
  glm::dvec3 a{0.0}, b{0.0}, c{0.0};  // the first three points (zero when fewer)
  glm::dvec3 ba{0.0}, bc{0.0};        // A - B and C - B: the lecture's vectors a and b
  // The determinant expansion n = p - q per axis, with a = BA, b = BC:
  // n_x = a_y b_z - b_y a_z,  n_y = b_x a_z - a_x b_z,  n_z = a_x b_y - b_x a_y.
  glm::dvec3 p{0.0}, q{0.0};
  glm::dvec3 ba_x_bc{0.0};        // p - q
  glm::dvec3 bc_x_ba{0.0};        // -(ba_x_bc): the right-hand normal of A -> B -> C
  double length = 0.0;            // |ba_x_bc|
  bool triangle_defined = false;  // ABC has a normal (not collinear, finite)
  glm::dvec3 unit{0.0};           // ba_x_bc / length, when defined
  bool newell_defined = false;    // the polygon has a normal
  glm::dvec3 newell{0.0};         // Newell's unit normal, oriented by the winding
  // Angle between the right-hand normal of A -> B -> C (BC x BA) and Newell's,
  // in [0, pi]; defined when both are.
  double angle_rad = 0.0;
  // BA x BC points the polygon's way (dot with Newell's > 0); when false and
  // both are defined, BC x BA is the order that agrees.
  bool agrees_with_winding = false;
  double non_planarity = 0.0;  // as polygon_non_planarity: distance / diameter
  ExplainVerdict verdict = ExplainVerdict::Degenerate;
  const char* reason = "";  // one sentence
};

// A B C are pts[0], pts[1], pts[2] (the lecture's "first three vertices").
NormalExplanation explain_normal(std::span<const glm::dvec3> pts);

// One row of the determinant with its numbers (%.6g), axis 0..2, e.g.
// "n_y = b_x a_z - a_x b_z = 0 - (-1.6) = 1.6".
std::string determinant_row(const NormalExplanation& e, int axis);

}  // namespace pv
