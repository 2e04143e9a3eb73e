// Orbit camera motions: rotations about the target, pans in the view plane, zoom to a point.
#include "scene/orbit_camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace pv {
namespace {

constexpr double kMinPoleAngle = 0.01;  // radians kept between the view direction and +-up

glm::dvec3 rotate(const glm::dvec3& v, const glm::dvec3& axis, double angle) {
  return glm::dvec3(glm::rotate(glm::dmat4(1.0), angle, axis) * glm::dvec4(v, 0.0));
}

}  // namespace

void OrbitCamera::set(const Camera& cam) {
  cam_ = cam;
  if (glm::length(cam_.up) == 0.0) cam_.up = {0, 1, 0};
  cam_.up = glm::normalize(cam_.up);
  pivot_ = cam_.target;
}

double OrbitCamera::distance() const { return glm::length(cam_.eye - cam_.target); }

void OrbitCamera::orbit(double yaw, double pitch) {
  const glm::dvec3 up = cam_.up;
  glm::dvec3 offset = cam_.eye - cam_.target;  // target -> eye
  const double dist = glm::length(offset);
  if (dist == 0.0) return;
  offset = rotate(offset, up, yaw);
  // Pitch, limited so the angle between offset and up stays in (min, pi - min).
  const double angle_to_up = std::acos(std::clamp(glm::dot(offset / dist, up), -1.0, 1.0));
  const double new_angle = std::clamp(angle_to_up - pitch, kMinPoleAngle, M_PI - kMinPoleAngle);
  glm::dvec3 right =
      glm::cross(offset, up);  // rotating offset about it by a positive angle turns it towards up
  if (glm::length(right) < 1e-12 * dist) right = glm::cross(up, glm::dvec3(1, 0, 0));
  if (glm::length(right) < 1e-12) right = glm::cross(up, glm::dvec3(0, 0, 1));
  right = glm::normalize(right);
  offset = rotate(offset, right, angle_to_up - new_angle);
  if (pivot_ != cam_.target) {
    // The whole rig turns about the pivot by the same rotation, so the pivot's
    // place in the camera's frame, and so on screen, stays.
    const glm::dvec3 t = rotate(rotate(cam_.target - pivot_, up, yaw), right, angle_to_up - new_angle);
    cam_.target = pivot_ + t;
  }
  cam_.eye = cam_.target + glm::normalize(offset) * dist;  // exactly the same distance
}

void OrbitCamera::pan(double dx_px, double dy_px, double height_px) {
  const glm::dvec3 forward = cam_.target - cam_.eye;
  const double dist = glm::length(forward);
  if (dist == 0.0 || height_px <= 0.0) return;
  const glm::dvec3 f = forward / dist;
  const glm::dvec3 right = glm::normalize(glm::cross(f, cam_.up));
  const glm::dvec3 up = glm::cross(right, f);
  // One pixel at the target's depth spans 2 d tan(fov/2) / height world units.
  const double per_px = 2.0 * dist * std::tan(glm::radians(cam_.fov_y_deg) * 0.5) / height_px;
  const glm::dvec3 shift = (-dx_px * right + dy_px * up) * per_px;  // the scene follows the mouse
  cam_.eye += shift;
  cam_.target += shift;
  pivot_ += shift;
}

void OrbitCamera::zoom_towards(double factor, const glm::dvec3& point) {
  if (!(factor > 0.0) || !std::isfinite(factor)) return;
  const double dist = distance();
  // Never closer than a millionth of the distance nor inside the near plane.
  if (dist * factor < std::max(cam_.near_plane, 1e-9)) factor = std::max(cam_.near_plane, 1e-9) / dist;
  cam_.eye = point + (cam_.eye - point) * factor;
  cam_.target = point + (cam_.target - point) * factor;
  pivot_ = point + (pivot_ - point) * factor;
}

void OrbitCamera::frame(const Bounds& b) {
  if (b.empty()) return;
  glm::dvec3 dir = cam_.eye - cam_.target;
  dir = glm::length(dir) > 0.0 ? glm::normalize(dir) : glm::dvec3(0, 0, 1);
  const double r = std::max(b.radius(), 1e-9);
  const double half_fov = glm::radians(cam_.fov_y_deg) * 0.5;
  const double dist = r / std::sin(std::min(half_fov, 1.5));  // the bounding sphere fits vertically
  cam_.target = b.centre();
  cam_.eye = cam_.target + dir * dist;
  cam_.near_plane = std::max(dist - r, dist * 1e-3) * 0.5;
  cam_.far_plane = (dist + r) * 2.0;
  pivot_ = cam_.target;
}

void OrbitCamera::frame(const Bounds& b, const FrameArea& area) {
  if (b.empty()) return;
  glm::dvec3 dir = cam_.eye - cam_.target;
  dir = glm::length(dir) > 0.0 ? glm::normalize(dir) : glm::dvec3(0, 0, 1);
  const glm::dvec3 f = -dir;
  glm::dvec3 right = glm::cross(f, cam_.up);
  if (glm::length(right) < 1e-12) right = glm::cross(f, glm::dvec3(1, 0, 0));
  right = glm::normalize(right);
  const double r = std::max(b.radius(), 1e-9);
  const double half_fov = std::min(glm::radians(cam_.fov_y_deg) * 0.5, 1.5);
  const double t = std::tan(half_fov), aspect = area.aspect > 0.0 ? area.aspect : 1.0;
  // The area's side planes in camera space are x = k * depth, k = (2u - 1) * aspect * tan(fov/2)
  // for u = x0 and x1. A sphere of radius r at depth d and x = kc * d (kc midway) is inside the
  // plane k1 when (k1 - kc) d >= r sqrt(1 + k1^2), inside k0 likewise, and inside the top and
  // bottom planes when d >= r / sin(fov/2).
  const double x0 = std::clamp(area.x0, 0.0, 1.0), x1 = std::clamp(area.x1, x0, 1.0);
  const double k0 = (2.0 * x0 - 1.0) * aspect * t, k1 = (2.0 * x1 - 1.0) * aspect * t;
  const double kc = 0.5 * (k0 + k1), half_width = 0.5 * (k1 - k0);
  double dist = r / std::sin(half_fov);
  if (half_width > 0.0) dist = std::max(dist, r * std::sqrt(1.0 + std::max(k0 * k0, k1 * k1)) / half_width);
  const glm::dvec3 centre = b.centre();
  cam_.target = centre - right * (kc * dist);  // the centre sits at x = kc * dist, off the axis
  cam_.eye = cam_.target + dir * dist;
  cam_.near_plane = std::max(dist - r, dist * 1e-3) * 0.5;
  cam_.far_plane = (dist + r) * 2.0;
  pivot_ = centre;
}

glm::dvec3 OrbitCamera::target_plane_point(const Ray& ray) const {
  const glm::dvec3 n = glm::normalize(cam_.target - cam_.eye);
  const double denom = glm::dot(ray.direction, n);
  if (std::abs(denom) < 1e-12) return cam_.target;
  const double t = glm::dot(cam_.target - ray.origin, n) / denom;
  return t > 0.0 ? ray.origin + ray.direction * t : cam_.target;
}

}  // namespace pv
