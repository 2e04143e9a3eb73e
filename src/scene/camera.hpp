// Perspective camera, the pixel convention (docs/contract.md, Camera and pixels) and auto-framing.
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "geometry/polygon_mesh.hpp"
#include "geometry/ray.hpp"

namespace pv {

struct Camera {
  glm::dvec3 eye{0.0, 0.0, 5.0};
  glm::dvec3 target{0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fov_y_deg = 45.0;  // vertical field of view, in (0, 180)
  double near_plane = 0.01;
  double far_plane = 1000.0;
};

// The ray through the centre of pixel (x, y) of a width x height image;
// x from the left, y from the top, sample at (x + 0.5, y + 0.5).
Ray pixel_ray(const Camera& cam, int width, int height, double x, double y);

// How view depth d in [near, far] becomes window depth (docs/contract.md, Visibility).
// Classic: glm::perspective's mapping, clip z in [-w, w], window depth f(d - n) / (d(f - n)),
// near -> 0, far -> 1, tested with GL_LESS. Reversed: for glClipControl(GL_LOWER_LEFT,
// GL_ZERO_TO_ONE), window depth n(f - d) / (d(f - n)), near -> 1, far -> 0, tested with GL_GREATER:
// a float depth buffer then resolves every distance to about the same relative precision.
enum class DepthMapping { Classic, Reversed };

// Right-handed view and projection matrices (as glm::lookAt / glm::perspective),
// with the eye and target taken relative to origin.
glm::dmat4 view_matrix(const Camera& cam, const glm::dvec3& origin);
glm::dmat4 projection_matrix(const Camera& cam, double aspect, DepthMapping mapping = DepthMapping::Classic);

// Window depth in [0, 1] of view depth d under a mapping (the formulas above, in double).
double window_depth(const Camera& cam, DepthMapping mapping, double d);

// A rectangle of a larger image, rows from the top (tiled rendering).
struct ImageTile {
  int full_width = 0, full_height = 0;  // the whole image; 0: the frame is the whole image
  int x = 0, y = 0;                     // the tile's top-left pixel in the whole image
};

// A camera looking down -Z at the bounding box, the whole box in view.
Camera frame_bounds(const Bounds& b, double fov_y_deg = 45.0);

}  // namespace pv
