// Explaining one pixel: the surface point O under it, the vectors N, L, V, R
// and each term of the formula, as the CPU contract computes them.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "lighting/phong.hpp"
#include "reference/reference_renderer.hpp"
#include "reference/shadow_rays.hpp"
#include "scene/scene.hpp"

namespace pv {

struct PixelProbe {
  int x = 0, y = 0;
  std::optional<SurfaceHit> hit;   // nothing: background
  PhongDetail detail;              // N, V and per-light terms (when hit)
  std::vector<ShadowRay> shadows;  // one per light when the scene's shadows are on (when hit)
  rgb total{0.0};                  // unclamped I (background colour when no hit)
  std::array<std::uint8_t, 3> expected_rgb8{};
  std::optional<std::array<std::uint8_t, 3>> rendered_rgb8;  // read back from the GPU image
};

// The contract at p.hit (which must hold a hit) seen from eye: each light's
// shadow ray (p.shadows), the sum with its terms (p.total, p.detail) and the
// 8-bit pixel it predicts.
void shade_probe_hit(const Scene& scene, const SceneRaycaster& raycaster, const glm::dvec3& eye,
                     const PhongTerms& terms, PixelProbe& p);

// Evaluates pixel (x, y) of a width x height image on the CPU.
PixelProbe probe_pixel(const Scene& scene, const SceneRaycaster& raycaster, int width, int height, int x,
                       int y, const PhongTerms& terms = {});

// The JSON of docs/contract.md, Command line.
nlohmann::json probe_json(const Scene& scene, const PixelProbe& p);

}  // namespace pv
