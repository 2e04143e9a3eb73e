// Classic Phong material presets (brass, chrome, jade, plastic, ...).
#pragma once
#include <span>

#include "lighting/phong.hpp"

namespace pv::ui {

struct MaterialPreset {
  const char* name;
  PhongMaterial material;
};

std::span<const MaterialPreset> material_presets();

}  // namespace pv::ui
