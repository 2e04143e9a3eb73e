// The edges overlay: every polygon's own edges (the outline the lecture draws),
// and, when asked, the diagonals that triangulation adds for drawing.
#pragma once
#include <cstdint>
#include <vector>

#include "render/probe_pass.hpp"
#include "scene/scene.hpp"

namespace pv {

// Polygon edges (k, k+1) of every face; with diagonals, the triangle edges that
// are not polygon edges too. Points are lifted towards the eye along their own
// line of sight, which leaves their image unchanged and keeps them in front of
// the face they lie on in the depth test.
void append_polygon_edges(const Scene& scene, const glm::dvec3& eye, const glm::dvec3& origin, bool diagonals,
                          std::vector<OverlayVertex>& lines);

inline const glm::vec3 kEdgeColour(0.95f, 0.95f, 0.95f);  // a polygon's edge
inline const glm::vec3 kDiagonalColour(0.4f, 0.7f,
                                       1.0f);  // a triangulation diagonal

class EdgesOverlay {
 public:
  // Draws into the bound framebuffer, hidden where a face is in front.
  void draw(const OverlayFrame& frame, const Scene& scene, const Camera& camera);

 private:
  LinePass pass_;
};

}  // namespace pv
