// A frame drawn by the full shader, to compare with the specialised variant the
// renderer picks: a variant leaves out only terms that are zero for the scene,
// so the two agree within rounding.
#pragma once
#include "render/offscreen_render.hpp"

namespace pv::test {

inline OffscreenImage render_full_shader(OffscreenSession& session, const Scene& s) {
  FrameOptions full;
  full.full_shader = true;
  return session.render(s, full);
}

}  // namespace pv::test
