// Cameras the tests set up, and where a world point lands in the image by
// glm's own look-at and perspective: an independent computation of the
// pinhole projection (docs/contract.md, Camera and pixels).
#pragma once
#include <glm/gtc/matrix_transform.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scene/camera.hpp"

namespace pv::test {

// A camera at eye aimed at the origin, y up, near plane 0.1.
inline Camera aimed_at_origin(const glm::dvec3& eye, double fov_y_deg, double far_plane) {
  Camera c;
  c.eye = eye;
  c.target = {0, 0, 0};
  c.up = {0, 1, 0};
  c.fov_y_deg = fov_y_deg;
  c.near_plane = 0.1;
  c.far_plane = far_plane;
  return c;
}

// An oblique view, off every axis, that the orbit tests start from.
inline Camera oblique_camera() {
  Camera c;
  c.eye = {1, 2, 5};
  c.target = {0.5, 0, -1};
  c.up = {0, 1, 0};
  c.fov_y_deg = 50;
  return c;
}

// The pixel of world point p in a w x h image, y from the top.
inline glm::dvec2 glm_pixel(const Camera& c, int w, int h, const glm::dvec3& p) {
  const glm::dmat4 m = glm::perspective(glm::radians(c.fov_y_deg), double(w) / h, c.near_plane, c.far_plane) *
                       glm::lookAt(c.eye, c.target, c.up);
  const glm::dvec4 clip = m * glm::dvec4(p, 1.0);
  return {(clip.x / clip.w + 1.0) * 0.5 * w, (1.0 - clip.y / clip.w) * 0.5 * h};
}

}  // namespace pv::test
