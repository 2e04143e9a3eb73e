// The normals overlay pass: one arrow per face from its centroid along its
// normal, coloured by facing; degenerate faces marked, faces on inconsistent
// edges outlined.
#pragma once
#include <cstdint>
#include <vector>

#include "render/gpu_mesh.hpp"
#include "render/probe_pass.hpp"
#include "scene/scene.hpp"

namespace pv {

inline const glm::vec3 kVertexNormalFront(0.2f, 0.8f, 1.0f);  // a face's normal drawn at its vertices
inline const glm::vec3 kVertexNormalBack(1.0f, 0.6f, 0.1f);

class NormalsOverlay {
 public:
  // Draws into the bound framebuffer an arrow per face of the uploaded meshes
  // (after their ensure_face_data) and the scene's meshes they came from.
  void draw(const OverlayFrame& frame, const std::vector<GpuMesh>& meshes, const Scene& scene,
            const Camera& camera);
  // Forget the cached orientation analysis (the meshes' windings changed).
  void invalidate() {
    inconsistent_.clear();
    analysed_ = false;
  }

 private:
  void analyse(const Scene& scene);
  void append_outlines(const Scene& scene, const glm::dvec3& origin, std::vector<OverlayVertex>& lines) const;

  LinePass pass_;
  bool analysed_ = false;
  std::size_t analysed_faces_ = 0;                        // cheap check that the scene is the analysed one
  std::vector<std::vector<std::uint32_t>> inconsistent_;  // per object: faces on an inconsistent edge
};

}  // namespace pv
