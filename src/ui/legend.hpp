// The colour legend of the false-colour views: a bar with its values for
// cos(N,L), cos(V,R) (Blinn: cos(N,H)) and cos^a, and the saturation view's
// swatches, drawn with ImGui only in those views.
#pragma once
#include <glm/vec3.hpp>

#include "ui/ui_state.hpp"

namespace pv::ui {

// The false-colour ramp of shaders/lit.frag, on the CPU: v < 0 blue (0.1, 0.3,
// 1) times min(-v, 1), v >= 0 from black to white-yellow (1, 0.95, 0.6) by
// min(v, 1).
glm::vec3 false_colour(float v);

// The values the view's bar spans: [-1, 1] for cos(N,L) (signed), [0, 1] for
// the others; lo == hi for the lit and saturation views (no bar).
struct LegendRange {
  float lo = 0, hi = 0;
};
LegendRange legend_range(ViewMode view);

// Draws the legend window for ui.view (nothing in the lit view) at the bottom of
// the window, its left edge at x (window coordinates: beside the left panel);
// blinn names cos(N,H) instead of cos(V,R). Records the bar's rectangle under
// note_item("legend bar") for tests.
void legend(const UiState& ui, bool blinn, int light, float x);

}  // namespace pv::ui
