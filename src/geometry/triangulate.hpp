// Triangulation of polygons for drawing; triangles keep the polygon's normal.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace pv {

// Appends triangles (triples of indices into pts) covering the polygon.
// normal is the polygon's unit normal (defines the plane and the winding).
// Returns the number of triangles appended.
std::size_t triangulate_polygon(std::span<const glm::dvec3> pts, const glm::dvec3& normal,
                                std::vector<std::uint32_t>& out);

}  // namespace pv
