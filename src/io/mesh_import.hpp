// Mesh files: OBJ, PLY (ASCII and binary), STL (ASCII and binary), OFF.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "base/parallel.hpp"
#include "geometry/polygon_mesh.hpp"

namespace pv {

// True for the extensions load_mesh_file reads (case-insensitive).
bool is_mesh_path(const std::string& path);

// Reads a mesh file, polygons kept as n-gons, coordinates in double.
// Throws InputError naming the file and the line (or byte offset) at fault.
// Warnings (ignored OBJ statements: one line per file) go to stderr.
// two_thread_min: the elements (vertices, faces, triangles) from which a
// reader splits its work over two threads; the mesh and any error are the
// same either way (tests pass 1 or SIZE_MAX to take one path or the other).
PolygonMesh load_mesh_file(const std::string& path, std::size_t two_thread_min = kTwoThreadMinItems);

// The same from bytes in memory (the fuzzing entry point). ext is the
// format: "obj", "ply", "stl" or "off" (a leading dot and any case are
// accepted); name_for_errors names the input in errors. Warnings are
// appended to *warnings when given, dropped otherwise. A mesh without faces
// is an error ("no faces"); every face index is checked against the vertices.
PolygonMesh load_mesh_memory(std::string_view bytes, const std::string& ext,
                             const std::string& name_for_errors, std::vector<std::string>* warnings = nullptr,
                             std::size_t two_thread_min = kTwoThreadMinItems);

}  // namespace pv
