// Ranges that keep every value the GPU computes finite in 32-bit float: a
// colour times a colour, a coordinate difference squared, an exponent (docs/
// contract.md, Errors and limits). Checked when a scene is loaded for drawing.
#pragma once
#include "scene/scene.hpp"

namespace pv {

inline constexpr double kMaxColour = 1e6;       // each channel of every colour: m * l <= 1e12
inline constexpr double kMaxShininess = 1e6;    // the exponent a: never inf in float
inline constexpr double kMaxCoordinate = 1e15;  // |x|, |y|, |z| of vertices, lights, eye and target
inline constexpr double kMinNearPlane = 1e-9;   // camera.near
inline constexpr double kMaxFarPlane = 1e15;    // camera.far

// Throws InputError(scene.file, key path, ...) for the first value out of
// range: vertices after their transform, light positions, the camera and
// every colour and exponent.
void check_render_ranges(const Scene& scene);

}  // namespace pv
