// An orbit camera for the viewer: orbit about the target, pan, zoom towards a
// point, frame bounds. GL-free; the mouse-to-motion mapping lives in the UI.
#pragma once
#include <glm/vec3.hpp>

#include "scene/camera.hpp"

namespace pv {

class OrbitCamera {
 public:
  OrbitCamera() = default;
  explicit OrbitCamera(const Camera& cam) { set(cam); }

  void set(const Camera& cam);  // eye, target, up and lens from a scene camera
  const Camera& camera() const { return cam_; }
  double distance() const;  // |eye - target|

  // Turns the eye about the target: yaw about the up axis, pitch about the
  // camera's right axis (radians). Target and distance do not change; the
  // pitch stops short of the poles so the view never flips.
  void orbit(double yaw, double pitch);
  // Moves eye and target together by (dx, dy) pixels of a viewport
  // height_px tall, so that the point at the target's depth follows the mouse.
  void pan(double dx_px, double dy_px, double height_px);
  // Scales the distance to the target by factor (< 1: closer), moving both eye
  // and target towards (or away from) point, which stays where it is on screen.
  void zoom_towards(double factor, const glm::dvec3& point);
  // Looks at the bounds' centre from the current direction, all of it in view.
  void frame(const Bounds& b);

  // The point where the pixel ray meets the plane through the target facing
  // the camera (what the mouse points at when nothing is hit).
  glm::dvec3 target_plane_point(const Ray& ray) const;

 private:
  Camera cam_;
};

}  // namespace pv
