// What a depth buffer can tell apart: its format and mapping, and the smallest
// view-depth step it resolves at a distance, in world units. No GL here.
#pragma once
#include <string>
#include <utility>

#include "geometry/polygon_mesh.hpp"
#include "scene/camera.hpp"

namespace pv {

enum class DepthFormat { Fixed24, Float32 };  // GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32F

struct DepthSetup {
  DepthFormat format = DepthFormat::Float32;
  DepthMapping mapping = DepthMapping::Reversed;
};

// "32-bit float, reversed (near 1, far 0)" style.
std::string describe_depth(const DepthSetup& setup);

// The spacing of stored depth values at window depth w: 1 / (2^24 - 1) for
// fixed point, the float spacing above w (2^(floor(log2 w) - 23)) for float.
double depth_step(DepthFormat format, double w);

// The smallest change of view depth d (near <= d <= far) that changes the stored
// depth: one step over |dw/dd| = n f / (d^2 (f - n)), the same slope for both mappings.
double depth_resolution(const Camera& cam, const DepthSetup& setup, double d);

// View depths of the nearest and farthest points of a box, clipped to [near, far]
// (first > second when the box lies outside that range).
std::pair<double, double> visible_depth_range(const Camera& cam, const Bounds& box);

}  // namespace pv
