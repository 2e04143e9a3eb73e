// Mesh file import (placeholder until the import work lands).
#include "scene/mesh_import.hpp"

#include "scene/input_error.hpp"

namespace pv {

bool is_mesh_path(const std::string& path) {
  auto ends = [&](const char* e) {
    const std::string s(e);
    return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
  };
  return ends(".obj") || ends(".ply") || ends(".stl") || ends(".off");
}

PolygonMesh load_mesh_file(const std::string& path) {
  throw InputError(path, "", "mesh import is not available yet");
}

}  // namespace pv
