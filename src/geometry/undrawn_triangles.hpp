// Triangles of which a GL rasteriser draws no fragment whatever its
// rounding, found on the CPU, so that a single frame need not send them
// (render's consuming upload): the rasteriser would have shaded their
// corners and set them up only to drop them. Two kinds:
//   - back faces, when the frame culls them (front faces counter-clockwise);
//   - triangles whose box holds no pixel centre, in a single-sampled frame:
//     a fragment is made only where a pixel centre is covered.
//
// Both tests start from the corners' window coordinates, computed here in
// double from the float matrix and float positions the vertex shader reads.
// The rasteriser's corners differ from these by at most d per coordinate:
// its float arithmetic (bounded from the operands' magnitudes, twice over)
// and its snap to the subpixel grid (2^-(bits-1) pixels, twice
// GL_SUBPIXEL_BITS' step).
//   - Back face: with u = (X1 - X0, Y1 - Y0), v = (X2 - X0, Y2 - Y0) and
//     A = u.x v.y - u.y v.x, the rasteriser's A differs from this one by at
//     most 2d (|u.x| + |u.y| + |v.x| + |v.y|) + 8 d^2 (A is bilinear in u and
//     v; each moves by at most 2d a component), plus the rounding of A
//     itself. A triangle goes when A is below minus that: the rasteriser's A
//     is negative too, so it culls the triangle.
//   - No pixel centre: the corners' box, widened by d on every side, holds
//     no point (i + 1/2, j + 1/2); the rasteriser's triangle lies inside it.
// A triangle with a corner outside the clip volume (or too near its planes,
// or too near the eye for the bound) stays. So do all the others, in their
// order: the frame's image is the same, bit for bit.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace pv {

// How the vertex shader's gl_Position = clip_from_position * vec4(p, 1) reaches the window.
struct WindowMapping {
  glm::mat4 clip_from_position{1.0f};  // float, as the shader has it
  int width = 0, height = 0;           // the viewport, at the window's origin
  bool zero_to_one_depth = false;      // clip depth 0 <= z <= w (glClipControl), else -w <= z <= w
  int subpixel_bits = 4;               // GL_SUBPIXEL_BITS (GL asks for at least 4; 1 to 16 are honoured)
  bool culls_back_faces = false;       // the frame culls back faces (GL_BACK, GL_CCW front)
  bool single_sample = false;          // one sample per pixel, at its centre (no multisampling)
};

// The snap part of the bound, in pixels (2^-(bits-1)).
double snap_error_px(const WindowMapping& w);

struct UndrawnCount {
  std::size_t kept = 0;        // the triangles left at the front of the array
  std::size_t back_faces = 0;  // dropped as back faces
  std::size_t no_centre = 0;   // dropped as holding no pixel centre (and not back faces; a quad
                               // left out whole counts both its triangles here, UndrawnTest::quad)
};

// The corners of one mesh in one frame, in window coordinates, and the tests
// above on them: what keep_possibly_drawn runs, for a caller that makes its
// triangles as it tests them (the polygon cut, geometry/face_cut.hpp).
class UndrawnTest {
 public:
  enum class Verdict { Kept, BackFace, NoCentre };
  struct Tests {
    double d = 0;           // the bound on a corner's error, per coordinate, in pixels
    double ox = 0, oy = 0;  // pixel centres, relative to the viewport's centre, lie at these plus integers
    bool back_faces = false, centres = false;
  };
  // positions[i] relative to origin, rounded to float, is what the shader reads.
  UndrawnTest(const glm::vec3* positions, std::size_t count, const glm::dvec3& origin,
              const WindowMapping& w);
  UndrawnTest(const glm::dvec3* positions, std::size_t count, const glm::dvec3& origin,
              const WindowMapping& w);
  // False when no test applies (no culling, multisampled, no viewport): every triangle is kept.
  bool active() const { return win_ != nullptr; }
  // The triangle's verdict (a back face first); an index past the positions: kept.
  Verdict triangle(std::uint32_t i0, std::uint32_t i1, std::uint32_t i2) const;
  // Not Kept only when every triangle of either cut of the quad c[0..3] goes
  // (each is three of its corners in their order, the triangle at the middle
  // one): BackFace when all four of those are back faces from whichever corner
  // they are listed, else NoCentre when
  // the box of the four corners holds no pixel centre. Kept otherwise, its
  // triangles then tested one by one.
  Verdict quad(const std::uint32_t* c) const;

 private:
  template <class P>
  void init(const P* positions, std::size_t count, const glm::dvec3& origin, const WindowMapping& w);
  std::unique_ptr<glm::vec2[]> win_;  // NaN: a corner that keeps its triangles
  std::size_t count_ = 0;
  Tests t_;
};

// Moves the triangles of `indices` (three corners each, `triangles` of them)
// that might be drawn to its front, in their order; the rest of the array is
// left in no particular order (the caller drops it). positions[i] relative to origin, rounded to float, is
// what the shader reads (as render uploads them). An index past `count` stays, unread.
UndrawnCount keep_possibly_drawn(const glm::vec3* positions, std::size_t count, const glm::dvec3& origin,
                                 std::uint32_t* indices, std::size_t triangles, const WindowMapping& w);
UndrawnCount keep_possibly_drawn(const glm::dvec3* positions, std::size_t count, const glm::dvec3& origin,
                                 std::uint32_t* indices, std::size_t triangles, const WindowMapping& w);

}  // namespace pv
