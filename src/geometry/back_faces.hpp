// Triangles that a GL rasteriser culls as back-facing whatever its rounding,
// found on the CPU, so that a single frame with back-face culling need not
// send them (render's consuming upload): the rasteriser would have dropped
// them after shading their corners and setting them up.
//
// The test, for a triangle whose corners lie inside the clip volume:
//   A = (X1 - X0) x (Y2 - Y0) - (X2 - X0) x (Y1 - Y0)
// in window coordinates, computed here in double from the float matrix and
// float positions the vertex shader reads. The rasteriser's corners differ
// from these by at most d per coordinate: its float arithmetic (bounded
// below from the operands' magnitudes, twice over) and its snap to the
// subpixel grid (2^-(bits-1) pixels, twice GL_SUBPIXEL_BITS' step). With
// u = (X1 - X0, Y1 - Y0) and v = (X2 - X0, Y2 - Y0), A moves by at most
//   2d (|u.x| + |u.y| + |v.x| + |v.y|) + 8 d^2   (A is bilinear in u and v;
// each moves by at most 2d a component), plus the float rounding of A itself. A triangle goes only when A is
// below minus that bound: the rasteriser's A is then negative too, so it
// is back-facing (front faces counter-clockwise) and culled. Every other
// triangle stays, in its order: the frame's image is the same, bit for bit.
#pragma once
#include <cstddef>
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace pv {

// How the vertex shader's gl_Position = clip_from_position * vec4(p, 1) reaches the window.
struct WindowMapping {
  glm::mat4 clip_from_position{1.0f};  // float, as the shader has it
  int width = 0, height = 0;           // the viewport, at the window's origin
  bool zero_to_one_depth = false;      // clip depth 0 <= z <= w (glClipControl), else -w <= z <= w
  int subpixel_bits = 4;               // GL_SUBPIXEL_BITS (GL asks for at least 4)
};

// The bound on one window coordinate's error that `keep_possibly_front_facing` assumes, in pixels,
// beside the largest float error its vertices showed.
double snap_error_px(const WindowMapping& w);

// Moves the triangles of `indices` (three corners each, `triangles` of them)
// that might not be culled as back-facing to its front, in their order, and
// returns their count; the rest of the array is left as it is. positions[i]
// relative to origin, rounded to float, is what the shader reads (as
// render uploads them). A triangle with a corner outside the clip volume
// (or too near its planes, or too near the eye for the bound above) stays.
std::size_t keep_possibly_front_facing(const glm::vec3* positions, std::size_t count,
                                       const glm::dvec3& origin, std::uint32_t* indices,
                                       std::size_t triangles, const WindowMapping& w);
std::size_t keep_possibly_front_facing(const glm::dvec3* positions, std::size_t count,
                                       const glm::dvec3& origin, std::uint32_t* indices,
                                       std::size_t triangles, const WindowMapping& w);

}  // namespace pv
