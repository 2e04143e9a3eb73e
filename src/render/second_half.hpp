// A large frame drawn by two contexts at once. llvmpipe shades vertices and
// sets up triangles on the thread that issues the draw, so one draw of a
// 10M-triangle mesh keeps one core busy. A second context, sharing the first
// one's buffers, textures and programs, draws the last triangles (a little
// under half) on a helper thread into a framebuffer of its own while the main
// context draws the first ones; the two images are then merged by depth.
//
// The merge is the image of the single draw. With a strict depth test
// (GL_LESS, or GL_GREATER reversed) a single draw keeps at each pixel the
// first fragment of the nearest depth. The main context's triangles come
// first, so a pixel takes the helper's fragment only where its depth is
// strictly nearer than the main image's (the clear depth where the main
// context drew nothing, which no fragment that passed the test can equal).
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

#include "context/gl_context.hpp"
#include "gl/handles.hpp"

namespace pv {

// The pulled draw the main context hands over (render/gpu_mesh.cpp): its
// program, its three buffer textures and their units, and the triangles
// [first, first + count) in calls of chunk triangles.
struct PulledDraw {
  gl::Id program = 0;
  gl::Id normals = 0, corners = 0, vertices = 0;  // on texture units 0, corner_unit and vertex_unit
  int corner_unit = 0, vertex_unit = 0;
  std::size_t first = 0, count = 0, chunk = 0;
};

class SecondHalf {
 public:
  explicit SecondHalf(GlContext& main) : main_(main) {}
  ~SecondHalf();
  SecondHalf(const SecondHalf&) = delete;
  SecondHalf& operator=(const SecondHalf&) = delete;

  // From this many triangles a frame is drawn in two halves (below it the
  // helper's own costs, its framebuffer, its code generation and the merge,
  // take what it saves: README "Speed"). Tests lower it.
  static std::size_t min_triangles();
  static void set_min_triangles(std::size_t n);
  // Where a pulled draw of n triangles in chunks of `chunk` hands over: the
  // first of the helper's triangles, on a chunk boundary, or n (no split)
  // below min_triangles(). The helper starts about 30 ms later (its
  // framebuffer, its own code generation), so it takes fewer than half, at
  // least a quarter.
  static std::size_t split_point(std::size_t n, std::size_t chunk);

  // In the main context, with the pass's state set and its framebuffer bound:
  // copies that state and starts the helper on d's triangles. False, with
  // nothing started, when the frame cannot be split: the backend has no
  // shared context, the depth test is off or not strict, blending or the
  // stencil or scissor test is on, the framebuffer is multisampled.
  bool start(const PulledDraw& d);
  // Waits for the helper. False when it failed: the caller then draws its
  // triangles itself, after its own, and there is nothing to merge.
  bool finish();
  // After finish() and the main context's glFinish: takes the helper's pixel
  // wherever its depth is strictly nearer than the main image's (rgb8 and
  // depth, the main framebuffer's, rows from the top). Returns how many.
  std::size_t merge_into(std::vector<std::uint8_t>& rgb8, const std::vector<float>& depth);

 private:
  struct State;                                    // the main context's pass state, as copied at start()
  void draw(const PulledDraw& d, const State& s);  // on the helper thread
  GlContext& main_;
  std::unique_ptr<GlContext> context_;  // made at the first start()
  bool no_context_ = false;             // the backend gave none: never tried again
  std::thread helper_;
  bool failed_ = false;
  bool greater_ = false;            // the depth test: GL_GREATER (reversed), else GL_LESS
  std::vector<std::uint8_t> rgb8_;  // the helper's image and depth, rows from the top
  std::vector<float> depth_;
};

}  // namespace pv
