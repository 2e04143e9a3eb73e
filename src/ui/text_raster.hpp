// Text drawn into an RGB8 image on the CPU with Dear ImGui's built-in font
// (ProggyClean, 13 px, from its font atlas; no GL, no ImGui context).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pv::ui {

int text_line_height();                // pixels
int text_width(const std::string& s);  // pixels, one line, ASCII

// Blends s (ASCII) in colour over img (w x h x 3, rows from the top) with its
// top-left corner at (x, y); what falls outside the image, or right of x_max, is clipped.
void draw_text_rgb8(std::vector<std::uint8_t>& img, int w, int h, int x, int y, const std::string& s,
                    std::array<std::uint8_t, 3> colour, int x_max);

}  // namespace pv::ui
