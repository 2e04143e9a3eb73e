// The normals overlay pass: one line per face from its centroid along its normal.
#pragma once
#include "gl/handles.hpp"
#include "scene/scene.hpp"

namespace pv {

class Renderer;

class NormalsOverlay {
 public:
  // Draws into the bound framebuffer with the renderer's last view-projection.
  void draw(Renderer& renderer, const Scene& scene, const Camera& camera);

 private:
  gl::VertexArray vao_;
  gl::Buffer vbo_;
};

}  // namespace pv
