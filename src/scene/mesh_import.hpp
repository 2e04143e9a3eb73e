// Mesh files: OBJ, PLY (ASCII and binary), STL (ASCII and binary), OFF.
#pragma once
#include <string>

#include "geometry/polygon_mesh.hpp"

namespace pv {

// True for the extensions load_mesh_file reads (case-insensitive).
bool is_mesh_path(const std::string& path);

// Reads a mesh file, polygons kept as n-gons, coordinates in double.
// Throws InputError naming the file and the line (or byte offset) at fault.
PolygonMesh load_mesh_file(const std::string& path);

}  // namespace pv
