// The reference renderer against direct phong_shade on random planar scenes,
// with the hit point found independently by ray-plane intersection.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

#include "reference/reference_renderer.hpp"

namespace pv {
namespace reference_random_test {
namespace {

struct PlanarCase {
  Scene scene;
  glm::dvec3 centre, u, v;  // the polygon: centre + radius (cos, sin) in the basis u, v
  double radius = 1;
  int sides = 3;
  glm::dvec3 normal;  // from the construction: u x v, negated when wound clockwise
};

glm::dvec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  glm::dvec3 d(g(rng), g(rng), g(rng));
  return glm::normalize(d);
}

PlanarCase random_case(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  PlanarCase c;
  const glm::dvec3 n = random_unit(rng);
  c.u = glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  c.v = glm::cross(n, c.u);  // u x v = n
  c.centre = 4.0 * (glm::dvec3(U(rng), U(rng), U(rng)) - 0.5);
  c.radius = 1.0 + 3.0 * U(rng);
  c.sides = 3 + static_cast<int>(U(rng) * 6);
  const bool clockwise = U(rng) < 0.5;
  c.normal = clockwise ? -n : n;
  std::vector<glm::dvec3> pts;
  for (int k = 0; k < c.sides; ++k) {
    const double a = 2 * std::numbers::pi * (clockwise ? -k : k) / c.sides;
    pts.push_back(c.centre + c.radius * (std::cos(a) * c.u + std::sin(a) * c.v));
  }
  Scene& s = c.scene;
  s.has_camera = true;
  s.camera.target = c.centre + 0.5 * (U(rng) - 0.5) * c.u;
  s.camera.eye = c.centre + (3.0 + 6.0 * U(rng)) * random_unit(rng);
  s.camera.fov_y_deg = 30 + 60 * U(rng);
  s.render.two_sided = U(rng) < 0.5;
  for (int i = 0; i < 1 + static_cast<int>(U(rng) * 3); ++i) {
    PhongLight l;
    l.position = c.centre + (1.0 + 5.0 * U(rng)) * random_unit(rng);
    l.ambient = rgb(0.3 * U(rng));
    l.diffuse = rgb(U(rng), U(rng), U(rng));
    l.specular = rgb(U(rng));
    s.lights.push_back(l);
  }
  SceneObject o;
  o.mesh.add_polygon(pts);
  o.material.ambient = rgb(0.3 * U(rng));
  o.material.diffuse = rgb(U(rng), U(rng), U(rng));
  o.material.specular = rgb(U(rng));
  const double shininess[] = {0, 1, 8, 64, 500};
  o.material.shininess = shininess[static_cast<int>(U(rng) * 5)];
  s.objects.push_back(std::move(o));
  return c;
}

// Distance from the in-plane point (a, b) to outside the regular polygon:
// positive inside, negative outside (each edge at apothem distance from the centre).
double inside_margin(const PlanarCase& c, double a, double b) {
  const double apothem = c.radius * std::cos(std::numbers::pi / c.sides);
  double m = 1e300;
  for (int k = 0; k < c.sides; ++k) {
    const double mid = 2 * std::numbers::pi * (k + 0.5) / c.sides;  // outward edge normal angle
    m = std::min(m, apothem - (a * std::cos(mid) + b * std::sin(mid)));
  }
  return m;
}

TEST(ReferenceRandom, AgreesWithDirectPhongOnRandomPlanarScenes) {
  std::mt19937_64 rng(20240617);
  std::uniform_int_distribution<int> pix(0, 47);
  int hits = 0, misses = 0;
  for (int scene_i = 0; scene_i < 40; ++scene_i) {
    const PlanarCase c = random_case(rng);
    const Camera& cam = c.scene.camera;
    const ReferenceImage img = render_reference(c.scene, 48, 48);
    for (int k = 0; k < 60; ++k) {
      const int x = pix(rng), y = pix(rng);
      const std::size_t p = static_cast<std::size_t>(y) * 48 + x;
      const Ray r = pixel_ray(cam, 48, 48, x + 0.5, y + 0.5);
      const double denom = glm::dot(r.direction, c.normal);
      const double t = glm::dot(c.centre - r.origin, c.normal) / denom;  // ray-plane
      const glm::dvec3 O = r.origin + t * r.direction;
      const double margin = inside_margin(c, glm::dot(O - c.centre, c.u), glm::dot(O - c.centre, c.v));
      const double depth = t * glm::dot(r.direction, glm::normalize(cam.target - cam.eye));
      const bool expect_hit = t > 0 && margin > 0 && depth >= cam.near_plane && depth <= cam.far_plane;
      if (std::abs(margin) < 1e-6 || std::abs(denom) < 1e-6) continue;  // on an edge or grazing
      ASSERT_EQ(img.face_id[p], expect_hit ? 0 : -1) << "scene " << scene_i << " pixel " << x << "," << y;
      const rgb I = expect_hit ? phong_shade(c.scene.objects[0].material, c.scene.lights,
                                             scene_lighting(c.scene), O, c.normal, cam.eye)
                               : c.scene.background;
      (expect_hit ? hits : misses)++;
      for (int ch = 0; ch < 3; ++ch) {
        EXPECT_NEAR(img.linear[p][ch], I[ch], 1e-6 * std::max(1.0, I[ch])) << "scene " << scene_i;
        const double level = 255.0 * std::clamp(I[ch], 0.0, 1.0);
        if (std::abs(level - std::floor(level) - 0.5) > 1e-6) {  // not on a rounding boundary
          EXPECT_EQ(img.rgb8[3 * p + ch], to_rgb8(I[ch])) << "scene " << scene_i;
        }
      }
    }
  }
  EXPECT_GT(hits, 200);  // the cases must exercise both outcomes
  EXPECT_GT(misses, 50);
}

}  // namespace
}  // namespace reference_random_test
}  // namespace pv
