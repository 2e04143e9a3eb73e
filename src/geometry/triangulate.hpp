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

// True when the quad p[0..3] turns strictly the same way about normal at all
// four corners: then it is convex and triangulate_polygon fans it as
// (0,1,2), (0,2,3).
bool quad_is_convex(std::span<const glm::dvec3, 4> p, const glm::dvec3& normal);

}  // namespace pv
