// Small ImGui widgets for Phong parameters: colours with a linked grey
// slider, the exponent on a logarithmic slider with a typed field.
#pragma once
#include <optional>
#include <string>

#include "lighting/phong.hpp"

namespace pv::ui {

// A colour editor plus a grey slider: moving the slider sets all three
// channels to it; editing the colour shows the channels' mean. Returns true
// when the value changed. max: the slider's top (colours may exceed 1).
bool colour_with_grey(const char* label, rgb& value, float max = 1.0f);

// Exponent a in [0, 10000] on a logarithmic slider and a typed field.
bool exponent_slider(const char* label, double& a);

// A 3D position dragged in the panel (speed in world units per pixel).
bool position_drag(const char* label, glm::dvec3& p, float speed);

// Where widgets were drawn in the last frame, by a key such as
// "m_d (diffuse)/grey": lets tests aim synthetic mouse input at the real panels.
struct ItemRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // window coordinates
};
// Records ImGui's last item under key; frame_width > 0: only its frame (a
// slider's track without the label).
void note_item(const std::string& key, float frame_width = 0);
std::optional<ItemRect> item_rect(const std::string& key);

}  // namespace pv::ui
