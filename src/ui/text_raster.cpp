// CPU text with ImGui's default font: glyph quads read from its alpha atlas.
#include "ui/text_raster.hpp"

#include <algorithm>
#include <cmath>

#include <imgui.h>

namespace pv::ui {
namespace {

struct Atlas {
  ImFontAtlas atlas;
  ImFont* font = nullptr;
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  Atlas() {
    font = atlas.AddFontDefault();
    atlas.GetTexDataAsAlpha8(&pixels, &w, &h);
  }
};

const Atlas& atlas() {
  static const Atlas a;  // built once, on first use
  return a;
}

}  // namespace

int text_line_height() { return int(std::ceil(atlas().font->FontSize)); }

int text_width(const std::string& s) {
  float x = 0.0f;
  for (const char c : s)
    if (const ImFontGlyph* g = atlas().font->FindGlyph(ImWchar(static_cast<unsigned char>(c))))
      x += g->AdvanceX;
  return int(std::ceil(x));
}

void draw_text_rgb8(std::vector<std::uint8_t>& img, int w, int h, int x, int y, const std::string& s,
                    std::array<std::uint8_t, 3> colour, int x_max) {
  const Atlas& a = atlas();
  float pen = float(x);
  for (const char ch : s) {
    const ImFontGlyph* g = a.font->FindGlyph(ImWchar(static_cast<unsigned char>(ch)));
    if (!g) continue;
    // ProggyClean is a bitmap font: its glyphs map texel to pixel one to one.
    const int gx = int(std::lround(pen + g->X0)), gy = y + int(std::lround(g->Y0));
    const int gw = int(std::lround(g->X1 - g->X0)), gh = int(std::lround(g->Y1 - g->Y0));
    const int u0 = int(std::lround(g->U0 * a.w)), v0 = int(std::lround(g->V0 * a.h));
    if (gx + gw > x_max) break;
    for (int j = 0; j < gh; ++j)
      for (int i = 0; i < gw; ++i) {
        const int px = gx + i, py = gy + j;
        if (px < 0 || py < 0 || px >= w || py >= h || u0 + i >= a.w || v0 + j >= a.h) continue;
        const int alpha = a.pixels[std::size_t(v0 + j) * std::size_t(a.w) + std::size_t(u0 + i)];
        std::uint8_t* p = &img[(std::size_t(py) * std::size_t(w) + std::size_t(px)) * 3];
        for (int k = 0; k < 3; ++k)
          p[k] = std::uint8_t((colour[k] * alpha + p[k] * (255 - alpha) + 127) / 255);  // blend, rounded
      }
    pen += g->AdvanceX;
  }
}

}  // namespace pv::ui
