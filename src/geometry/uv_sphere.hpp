// The UV sphere used by the benchmarks and the accuracy report: closed,
// outward-oriented (counter-clockwise seen from outside), indexed, one vertex
// per pole. bench/make_sphere_obj.py writes the same mesh as an OBJ file.
#pragma once
#include <cstddef>

#include "geometry/polygon_mesh.hpp"

namespace pv {

// rings >= 1 circles of latitude strictly between the poles (at theta =
// pi*i/(rings+1)), slices >= 3 points each: 2*slices*rings triangles.
PolygonMesh uv_sphere(std::size_t rings, std::size_t slices);

// About `triangles` triangles, rings ~ sqrt(triangles / 4), slices ~ 2 rings.
PolygonMesh uv_sphere_of_about(std::size_t triangles);

}  // namespace pv
