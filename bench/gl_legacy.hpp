// The seed's method as a benchmark baseline: immediate mode, fixed-function
// per-vertex lighting, compatibility profile (OSMesa). No GL types leak out.
#pragma once
#include <memory>
#include <vector>

#include "scene/scene.hpp"

namespace pv::bench {

class LegacyRenderer {
 public:
  LegacyRenderer(int width, int height);  // an OSMesa compatibility context of its own
  ~LegacyRenderer();
  LegacyRenderer(const LegacyRenderer&) = delete;
  LegacyRenderer& operator=(const LegacyRenderer&) = delete;
  // One frame of every object of the scene, glFinish-bounded: glBegin(GL_TRIANGLES),
  // glNormal3d per triangle, glVertex3d per corner; returns milliseconds.
  double draw(const Scene& scene);
  // The last frame, RGBA, rows from the bottom (as OSMesa keeps them).
  const std::vector<unsigned char>& rgba() const;
  // GL_LIGHT_MODEL_LOCAL_VIEWER: false is the fixed-function default, V = (0,0,1) in eye space.
  void set_local_viewer(bool local);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace pv::bench
