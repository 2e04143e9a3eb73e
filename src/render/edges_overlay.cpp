// The edges overlay pass: polygon outlines, triangulation diagonals on request.
#include "render/edges_overlay.hpp"

#include <algorithm>
#include <set>
#include <utility>

#include <glm/geometric.hpp>

#include "geometry/face_normals.hpp"
#include "geometry/triangulate.hpp"

namespace pv {
namespace {

constexpr double kLift = 2e-3;  // of the distance to the eye: far above a float
                                // depth buffer's resolution

glm::vec3 lifted(const glm::dvec3& p, const glm::dvec3& eye, const glm::dvec3& origin) {
  return glm::vec3(p + (eye - p) * kLift - origin);
}

}  // namespace

void append_polygon_edges(const Scene& scene, const glm::dvec3& eye, const glm::dvec3& origin, bool diagonals,
                          std::vector<OverlayVertex>& lines) {
  std::vector<glm::dvec3> pts;
  std::vector<std::uint32_t> tris;
  for (const SceneObject& o : scene.objects) {
    const PolygonMesh& mesh = o.mesh;
    for (std::size_t f = 0; f < mesh.face_count(); ++f) {
      const auto idx = mesh.face(f);
      const std::size_t n = idx.size();
      for (std::size_t k = 0; k < n; ++k) {
        lines.push_back({lifted(mesh.positions[idx[k]], eye, origin), kEdgeColour});
        lines.push_back({lifted(mesh.positions[idx[(k + 1) % n]], eye, origin), kEdgeColour});
      }
      if (!diagonals || n <= 3) continue;
      // The triangles' edges between corners that are not neighbours on the
      // polygon.
      mesh.face_points(f, pts);
      tris.clear();
      triangulate_polygon(pts, polygon_normal(pts).normal, tris);
      std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
      for (std::size_t t = 0; t + 2 < tris.size(); t += 3)
        for (int e = 0; e < 3; ++e) {
          std::uint32_t a = tris[t + e], b = tris[t + (e + 1) % 3];
          if (a > b) std::swap(a, b);
          if (b - a == 1 || (a == 0 && b == n - 1) || !seen.insert({a, b}).second) continue;
          lines.push_back({lifted(pts[a], eye, origin), kDiagonalColour});
          lines.push_back({lifted(pts[b], eye, origin), kDiagonalColour});
        }
    }
  }
}

void EdgesOverlay::draw(const OverlayFrame& frame, const Scene& scene, const Camera& camera) {
  std::vector<OverlayVertex> lines;
  append_polygon_edges(scene, camera.eye, frame.origin, scene.render.edges_diagonals, lines);
  pass_.draw(frame.programs, frame.view_projection, lines, true);
}

}  // namespace pv
