// The preset table. Values: the classic OpenGL material table published in
// T. McReynolds and D. Blythe, "Advanced Graphics Programming Using OpenGL"
// (Morgan Kaufmann, 2005), the same numbers as the OpenGL teapots sample
// (M. Kilgard). That table gives shininess as a fraction of 128; the exponent
// a here is that fraction times 128, as glMaterialf(GL_SHININESS) took it.
#include "ui/material_presets.hpp"

#include <array>

namespace pv::ui {
namespace {

PhongMaterial mat(rgb a, rgb d, rgb s, double shininess_fraction) {
  return PhongMaterial{a, d, s, shininess_fraction * 128.0};
}

const std::array<MaterialPreset, 10> kPresets{{
    {"brass", mat({0.329412, 0.223529, 0.027451}, {0.780392, 0.568627, 0.113725},
                  {0.992157, 0.941176, 0.807843}, 0.21794872)},
    {"bronze", mat({0.2125, 0.1275, 0.054}, {0.714, 0.4284, 0.18144}, {0.393548, 0.271906, 0.166721}, 0.2)},
    {"chrome", mat({0.25, 0.25, 0.25}, {0.4, 0.4, 0.4}, {0.774597, 0.774597, 0.774597}, 0.6)},
    {"copper",
     mat({0.19125, 0.0735, 0.0225}, {0.7038, 0.27048, 0.0828}, {0.256777, 0.137622, 0.086014}, 0.1)},
    {"gold",
     mat({0.24725, 0.1995, 0.0745}, {0.75164, 0.60648, 0.22648}, {0.628281, 0.555802, 0.366065}, 0.4)},
    {"jade", mat({0.135, 0.2225, 0.1575}, {0.54, 0.89, 0.63}, {0.316228, 0.316228, 0.316228}, 0.1)},
    {"pearl", mat({0.25, 0.20725, 0.20725}, {1.0, 0.829, 0.829}, {0.296648, 0.296648, 0.296648}, 0.088)},
    {"ruby",
     mat({0.1745, 0.01175, 0.01175}, {0.61424, 0.04136, 0.04136}, {0.727811, 0.626959, 0.626959}, 0.6)},
    {"red plastic", mat({0.0, 0.0, 0.0}, {0.5, 0.0, 0.0}, {0.7, 0.6, 0.6}, 0.25)},
    {"black rubber", mat({0.02, 0.02, 0.02}, {0.01, 0.01, 0.01}, {0.4, 0.4, 0.4}, 0.078125)},
}};

}  // namespace

std::span<const MaterialPreset> material_presets() { return kPresets; }

}  // namespace pv::ui
