// An orbit camera for the viewer: orbit about the target, pan, zoom towards a
// point, frame bounds. GL-free; the mouse-to-motion mapping lives in the UI.
#pragma once
#include <glm/vec3.hpp>

#include "scene/camera.hpp"

namespace pv {

// The part of the viewport that framing may use: the columns from x0 to x1,
// as fractions of the viewport's width (the rest is covered by a panel), of a
// viewport whose width / height is aspect.
struct FrameArea {
  double aspect = 1.0;
  double x0 = 0.0, x1 = 1.0;
};

class OrbitCamera {
 public:
  OrbitCamera() = default;
  explicit OrbitCamera(const Camera& cam) { set(cam); }

  void set(const Camera& cam);  // eye, target, up and lens from a scene camera
  void set_fov(double fov_y_deg) { cam_.fov_y_deg = fov_y_deg; }  // in (0, 180)
  const Camera& camera() const { return cam_; }
  double distance() const;  // |eye - target|

  // Turns the eye about the pivot: yaw about the up axis, pitch about the
  // camera's right axis (radians). The pivot is the target unless framing into
  // an area put it elsewhere; the pivot keeps its place on screen, the distance
  // to the target does not change, and the pitch stops short of the poles so
  // the view never flips.
  void orbit(double yaw, double pitch);
  // Moves eye and target together by (dx, dy) pixels of a viewport
  // height_px tall, so that the point at the target's depth follows the mouse.
  void pan(double dx_px, double dy_px, double height_px);
  // Scales the distance to the target by factor (< 1: closer), moving both eye
  // and target towards (or away from) point, which stays where it is on screen.
  void zoom_towards(double factor, const glm::dvec3& point);
  // Looks at the bounds' centre from the current direction, all of it in view.
  void frame(const Bounds& b);
  // Looks at the bounds from the current direction so that their bounding
  // sphere lies inside the area's columns and the full height, its centre in
  // the middle of the area: the target moves sideways, off the centre, and the
  // centre becomes the pivot that orbiting turns about.
  void frame(const Bounds& b, const FrameArea& area);
  // What orbit turns about (the target, or the framed centre).
  const glm::dvec3& pivot() const { return pivot_; }

  // The point where the pixel ray meets the plane through the target facing
  // the camera (what the mouse points at when nothing is hit).
  glm::dvec3 target_plane_point(const Ray& ray) const;

 private:
  Camera cam_;
  glm::dvec3 pivot_{0.0};  // moves with pans and zooms like the target
};

}  // namespace pv
