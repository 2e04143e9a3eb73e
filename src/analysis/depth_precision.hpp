// What a depth buffer can tell apart: its format and mapping, and the smallest
// view-depth step it resolves at a distance, in world units. No GL here.
#pragma once
#include <string>
#include <utility>

#include <vector>

#include "analysis/coincident_faces.hpp"
#include "base/depth_format.hpp"
#include "geometry/polygon_mesh.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace pv {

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

// What decides visibility in a frame, as --stats and the stats panel show it.
struct DepthReport {
  bool buffer = false;                                     // the target has a depth buffer
  DepthSetup setup;                                        // its format and the mapping in use
  std::string note;                                        // why the mapping is classic, when it is
  double nearest = 0, farthest = 0;                        // view depth of the scene's box within [near, far]
  double nearest_resolution = 0, farthest_resolution = 0;  // world units there (depth_resolution)
  std::vector<std::string> warnings;  // near-parallel faces of two objects closer than can be told apart
};

// Fills the depth range and resolutions from the scene's box, and a warning for each
// close pair whose gap is below the resolution at its depth or below 1e-5 of it
// (what the contract separates).
void fill_depth_report(DepthReport& r, const Scene& scene, const Camera& cam,
                       const std::vector<ClosePair>& close);

// "32-bit float, reversed (near 1, far 0): resolves 3.6e-06 at depth 50, 0.0012 at 1e+04" style.
std::string depth_summary(const DepthReport& r);

}  // namespace pv
