// The probe's pass: coloured line segments in world space drawn over the
// image (the N, L, V, R arrows from O; the light markers use it too).
#pragma once
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "gl/handles.hpp"
#include "gl/program_cache.hpp"

namespace pv {

struct OverlayVertex {
  glm::vec3 position;  // relative to the renderer's origin(), like the meshes
  glm::vec3 colour;
};

// What an overlay draws with: the renderer's programs, the view-projection
// of its last draw, the origin its positions are relative to, and the
// scene's radius (which sizes arrows and markers).
struct OverlayFrame {
  gl::ProgramCache& programs;
  const glm::mat4& view_projection;
  glm::dvec3 origin{0.0};
  double scene_radius = 1.0;
};

// Appends an arrow from `from` along `dir` (length len), with a small head.
void append_arrow(std::vector<OverlayVertex>& out, const glm::dvec3& from, const glm::dvec3& dir, double len,
                  const glm::vec3& colour, const glm::dvec3& origin);

class LinePass {
 public:
  // Draws pairs of vertices as lines into the bound framebuffer with the
  // renderer's view-projection: on top of everything, or (depth_test) hidden
  // where the surface is in front of them.
  void draw(gl::ProgramCache& programs, const glm::mat4& view_projection,
            std::span<const OverlayVertex> lines, bool depth_test = false);

 private:
  gl::VertexArray vao_;
  gl::Buffer vbo_;
};

}  // namespace pv
