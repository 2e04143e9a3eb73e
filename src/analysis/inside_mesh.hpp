// Where a point lies relative to a closed polygon mesh: generalised winding
// number and distance to the surface, in double. No GL.
#pragma once
#include <glm/vec3.hpp>

#include "geometry/polygon_mesh.hpp"

namespace pv {

struct PointMeshRelation {
  double winding = 0;       // sum of signed solid angles / 4 pi: 0 outside a closed outward mesh, 1 inside
  double min_distance = 0;  // Euclidean distance from the point to the nearest face (fanned triangles)
  bool finite = true;       // false when a coordinate or the sum is NaN/Inf: nothing is proven
};

// Both quantities over every face, each fanned about its first vertex. For a
// closed mesh the winding number is an integer up to rounding; |w| < 0.5 means outside.
PointMeshRelation relate_point_to_mesh(const PolygonMesh& mesh, const glm::dvec3& point);

// Signed solid angle of triangle abc seen from the origin (Van Oosterom and
// Strackee): positive when the origin lies behind abc (its right-hand normal
// points away from the origin), so a point inside an outward mesh sums to +4 pi.
double triangle_solid_angle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// Distance from p to the closest point of triangle abc (degenerate triangles allowed).
double point_triangle_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                               const glm::dvec3& c);

}  // namespace pv
