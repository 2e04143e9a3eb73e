// phongview normals FILE --explain [--face K] [--json]: the lecture's
// construction of each face's normal, step by step (docs/contract.md, Normals).
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "geometry/polygon_mesh.hpp"

namespace pv {

struct ExplainObject {
  std::string name;
  std::size_t first_face = 0;
};

// Prints every face, or only `face` (already checked to be in range), of the
// concatenated mesh; objects name the face ranges in order.
void print_normals_explain(const PolygonMesh& mesh, const std::vector<ExplainObject>& objects,
                           std::optional<std::size_t> face, bool json);

// The same as the JSON text that prints (a newline at its end).
std::string normals_explain_json(const PolygonMesh& mesh, const std::vector<ExplainObject>& objects,
                                 std::optional<std::size_t> face);

// Parses --face K against the face count; throws InputError naming --face.
std::size_t parse_face_option(const std::string& text, std::size_t faces);

}  // namespace pv
