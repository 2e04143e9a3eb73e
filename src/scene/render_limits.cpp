// Range checks for drawing: every colour, exponent and coordinate.
#include "scene/render_limits.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "base/input_error.hpp"

namespace pv {
namespace {

std::string num(double v) {  // the shortest text that reads back as v
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void check_colour(const Scene& s, const glm::dvec3& c, const std::string& key) {
  for (int i = 0; i < 3; ++i)
    if (!(c[i] <= kMaxColour))
      throw InputError(s.file, key + "[" + std::to_string(i) + "]",
                       "must be <= 1e6 (the colour range phongview draws), got " + num(c[i]));
}

bool in_range(const glm::dvec3& p) {
  return std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate &&
         std::abs(p.z) <= kMaxCoordinate;
}

void check_point(const Scene& s, const glm::dvec3& p, const std::string& key, const std::string& what) {
  if (!in_range(p))
    throw InputError(s.file, key,
                     what + " (" + num(p.x) + ", " + num(p.y) + ", " + num(p.z) +
                         ") is outside the coordinate range +-1e15 that phongview draws");
}

}  // namespace

void check_render_ranges(const Scene& s) {
  check_colour(s, s.background, "background");
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    const std::string k = "lights[" + std::to_string(i) + "]";
    check_point(s, s.lights[i].position, k + ".position", "the position");
    check_colour(s, s.lights[i].ambient, k + ".ambient");
    check_colour(s, s.lights[i].diffuse, k + ".diffuse");
    check_colour(s, s.lights[i].specular, k + ".specular");
  }
  for (std::size_t o = 0; o < s.objects.size(); ++o) {
    const std::string k = "objects[" + std::to_string(o) + "]";
    const PhongMaterial& m = s.objects[o].material;
    check_colour(s, m.ambient, k + ".material.ambient");
    check_colour(s, m.diffuse, k + ".material.diffuse");
    check_colour(s, m.specular, k + ".material.specular");
    if (!(m.shininess <= kMaxShininess))
      throw InputError(s.file, k + ".material.shininess", "must be <= 1e6, got " + num(m.shininess));
    const auto& pos = s.objects[o].mesh.positions;
    for (std::size_t v = 0; v < pos.size(); ++v)  // after the object's transform
      if (!in_range(pos[v])) check_point(s, pos[v], k, "vertex " + std::to_string(v));  // throws
  }
  if (!s.has_camera) return;
  check_point(s, s.camera.eye, "camera.eye", "the eye");
  check_point(s, s.camera.target, "camera.target", "the target");
  if (!(s.camera.near_plane >= kMinNearPlane))
    throw InputError(s.file, "camera.near", "must be >= 1e-9, got " + num(s.camera.near_plane));
  if (!(s.camera.far_plane <= kMaxFarPlane))
    throw InputError(s.file, "camera.far", "must be <= 1e15, got " + num(s.camera.far_plane));
}

}  // namespace pv
