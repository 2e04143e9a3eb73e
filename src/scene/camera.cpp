// Camera rays and matrices.
#include "scene/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace pv {

Ray pixel_ray(const Camera& cam, int width, int height, double x, double y) {
  const glm::dvec3 f = glm::normalize(cam.target - cam.eye);     // forward
  const glm::dvec3 r = glm::normalize(glm::cross(f, cam.up));    // right
  const glm::dvec3 u = glm::cross(r, f);                         // true up
  const double t = std::tan(glm::radians(cam.fov_y_deg) * 0.5);  // half-height at distance 1
  const double aspect = static_cast<double>(width) / height;
  const double sx = (2.0 * x / width - 1.0) * t * aspect;  // NDC x, left = -1
  const double sy = (1.0 - 2.0 * y / height) * t;          // NDC y, top = +1
  return {cam.eye, glm::normalize(f + sx * r + sy * u)};
}

glm::dmat4 view_matrix(const Camera& cam, const glm::dvec3& origin) {
  return glm::lookAtRH(cam.eye - origin, cam.target - origin, cam.up);
}

glm::dmat4 projection_matrix(const Camera& cam, double aspect, DepthMapping mapping) {
  if (mapping == DepthMapping::Classic)
    return glm::perspectiveRH_NO(glm::radians(cam.fov_y_deg), aspect, cam.near_plane, cam.far_plane);
  // Clip (x, y) as glm::perspective; clip w = d = -z_eye; clip z = n(f - d) / (f - n), so
  // z / w is 1 at d = n and 0 at d = f (ZERO_TO_ONE: window depth = z / w).
  const double n = cam.near_plane, f = cam.far_plane;
  const double t = std::tan(glm::radians(cam.fov_y_deg) * 0.5);
  glm::dmat4 p(0.0);  // column-major: p[column][row]
  p[0][0] = 1.0 / (aspect * t);
  p[1][1] = 1.0 / t;
  p[2][2] = n / (f - n);  // z_clip = n z_eye / (f - n) + n f / (f - n)
  p[3][2] = n * f / (f - n);
  p[2][3] = -1.0;  // w_clip = -z_eye
  return p;
}

double window_depth(const Camera& cam, DepthMapping mapping, double d) {
  const double n = cam.near_plane, f = cam.far_plane;
  return mapping == DepthMapping::Classic ? f * (d - n) / (d * (f - n)) : n * (f - d) / (d * (f - n));
}

Camera frame_bounds(const Bounds& b, double fov_y_deg) {
  Camera cam;
  cam.fov_y_deg = fov_y_deg;
  const glm::dvec3 c = b.centre();
  const double r = std::max(b.radius(), 1e-6 * std::max(1.0, glm::length(c)));
  const double dist = r / std::sin(glm::radians(fov_y_deg) * 0.5) * 1.05;
  cam.target = c;
  cam.eye = c + glm::dvec3(0.0, 0.0, dist);
  cam.up = {0.0, 1.0, 0.0};
  cam.near_plane = std::max(dist - r * 1.5, dist * 1e-3);
  cam.far_plane = dist + r * 1.5;
  return cam;
}

}  // namespace pv
