// The normals overlay pass: an arrow per face, drawn only when shown.
#include "render/normals_overlay.hpp"

#include <vector>

#include <glm/geometric.hpp>

#include "geometry/orientation.hpp"

namespace pv {

void NormalsOverlay::analyse(const Scene& scene) {
  const std::size_t faces = scene_face_count(scene);
  if (analysed_ && faces == analysed_faces_ && inconsistent_.size() == scene.objects.size()) return;
  inconsistent_.clear();
  for (const auto& o : scene.objects) inconsistent_.push_back(analyze_orientation(o.mesh).inconsistent_faces);
  analysed_ = true;
  analysed_faces_ = faces;
}

void NormalsOverlay::append_outlines(const Scene& scene, const glm::dvec3& origin,
                                     std::vector<OverlayVertex>& lines) const {
  const glm::vec3 magenta(1.0f, 0.2f, 1.0f);  // a face whose winding disagrees with a neighbour's
  for (std::size_t i = 0; i < inconsistent_.size() && i < scene.objects.size(); ++i) {
    const PolygonMesh& mesh = scene.objects[i].mesh;
    for (std::uint32_t f : inconsistent_[i]) {
      const auto idx = mesh.face(f);
      for (std::size_t k = 0; k < idx.size(); ++k) {
        lines.push_back({glm::vec3(mesh.positions[idx[k]] - origin), magenta});
        lines.push_back({glm::vec3(mesh.positions[idx[(k + 1) % idx.size()]] - origin), magenta});
      }
    }
  }
}

void NormalsOverlay::draw(const OverlayFrame& frame, const std::vector<GpuMesh>& meshes, const Scene& scene,
                          const Camera& camera) {
  // One line per face from its centroid along its normal; green when the face
  // turns its front to the camera, red when its back; a degenerate face (no
  // normal) gets a yellow cross at its centroid.
  std::vector<OverlayVertex> lines;
  const double len = scene.render.normals_length * frame.scene_radius;
  const glm::dvec3 origin = frame.origin;
  const glm::dvec3 cam_right = glm::normalize(glm::cross(camera.target - camera.eye, camera.up));
  const glm::dvec3 cam_up = glm::normalize(camera.up);
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const GpuMesh& m = meshes[i];
    const PolygonMesh* poly = i < scene.objects.size() ? &scene.objects[i].mesh : nullptr;
    for (std::size_t f = 0; f < m.face_count(); ++f) {
      const glm::dvec3 c = m.face_centroids()[f];
      const FaceNormal& fn = m.face_normals()[f];
      if (fn.degenerate) {
        const glm::vec3 yellow(1.0f, 0.9f, 0.1f);
        const double s = len * 0.25;
        for (const glm::dvec3& d : {cam_right + cam_up, cam_right - cam_up}) {
          lines.push_back({glm::vec3(c - d * s - origin), yellow});
          lines.push_back({glm::vec3(c + d * s - origin), yellow});
        }
        continue;
      }
      const glm::vec3 colour = glm::dot(fn.normal, camera.eye - c) >= 0.0 ? glm::vec3(0.2f, 0.9f, 0.3f)
                                                                          : glm::vec3(0.95f, 0.2f, 0.2f);
      lines.push_back({glm::vec3(c - origin), colour});
      lines.push_back({glm::vec3(c + fn.normal * len - origin), colour});
      if (!scene.render.normals_at_vertices || !poly || f >= poly->face_count()) continue;
      // The lecture's step 3: the polygon's one normal at each of its vertices
      // (what the flat vertex buffer gives every vertex); cyan front, orange back.
      const glm::vec3 at_vertex = colour.g > 0.5f ? kVertexNormalFront : kVertexNormalBack;
      for (const std::uint32_t v : poly->face(f)) {
        const glm::dvec3 p = poly->positions[v];
        lines.push_back({glm::vec3(p - origin), at_vertex});
        lines.push_back({glm::vec3(p + fn.normal * len - origin), at_vertex});
      }
    }
  }
  analyse(scene);
  append_outlines(scene, origin, lines);
  // Depth-tested: an arrow behind the surface is hidden like the face it belongs to.
  pass_.draw(frame.programs, frame.view_projection, lines, true);
}

}  // namespace pv
