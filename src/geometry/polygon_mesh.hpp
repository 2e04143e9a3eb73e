// A polygon mesh in double precision: positions plus variable-size faces (CSR).
#pragma once
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

namespace pv {

struct PolygonMesh {
  std::vector<glm::dvec3> positions;           // world or object space, double
  std::vector<std::uint32_t> face_offsets{0};  // face f is indices[offsets[f] .. offsets[f+1])
  std::vector<std::uint32_t> face_indices;

  std::size_t face_count() const { return face_offsets.size() - 1; }
  std::span<const std::uint32_t> face(std::size_t f) const {
    return {face_indices.data() + face_offsets[f], face_offsets[f + 1] - face_offsets[f]};
  }
  // Appends a face given by vertex indices.
  void add_face(std::span<const std::uint32_t> idx) {
    face_indices.insert(face_indices.end(), idx.begin(), idx.end());
    face_offsets.push_back(static_cast<std::uint32_t>(face_indices.size()));
  }
  // Appends a polygon given by its points (new vertices, not shared).
  void add_polygon(std::span<const glm::dvec3> pts) {
    const auto base = static_cast<std::uint32_t>(positions.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      positions.push_back(pts[i]);
      face_indices.push_back(base + static_cast<std::uint32_t>(i));
    }
    face_offsets.push_back(static_cast<std::uint32_t>(face_indices.size()));
  }
  // Gathers the points of face f.
  void face_points(std::size_t f, std::vector<glm::dvec3>& out) const {
    out.clear();
    for (auto i : face(f)) out.push_back(positions[i]);
  }
};

struct Bounds {
  glm::dvec3 lo{1e300}, hi{-1e300};
  bool empty() const { return lo.x > hi.x; }
  // Inline: every position of a mesh passes here (the bounds of 10M-triangle meshes).
  void add(const glm::dvec3& p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  glm::dvec3 centre() const { return empty() ? glm::dvec3(0.0) : (lo + hi) * 0.5; }
  double radius() const;  // half the diagonal; 0 when empty
};

Bounds mesh_bounds(const PolygonMesh& mesh);

// Whether every face is a triangle (offsets 0, 3, 6, ...).
bool all_triangles(const PolygonMesh& mesh);

}  // namespace pv
