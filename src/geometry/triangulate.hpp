// Triangulation of polygons for drawing; triangles keep the polygon's normal.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace pv {

// Appends triangles (triples of indices into pts) covering the polygon, each
// wound like the polygon about normal (its unit normal: plane and winding).
// Convex polygons are fanned; others are ear-clipped in the plane seen along
// the normal, so concave polygons keep their notches. Repeated and collinear
// vertices add no triangles; a degenerate face (zero normal) is fanned.
// Returns the number of triangles appended.
std::size_t triangulate_polygon(std::span<const glm::dvec3> pts, const glm::dvec3& normal,
                                std::vector<std::uint32_t>& out);

}  // namespace pv
