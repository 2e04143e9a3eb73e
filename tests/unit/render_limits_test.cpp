// The drawing ranges (scene/render_limits.hpp): scenes at the bounds are
// accepted and every probe value over their pixels is finite; one step past a
// bound is refused naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "reference/probe.hpp"
#include "base/input_error.hpp"
#include "scene/render_limits.hpp"

namespace pv {
namespace render_limits_test {
namespace {

// A triangle spanning the coordinate range, 8 lights, every colour at its bound.
Scene scene_at_bounds(double shininess, double light_z) {
  Scene s;
  s.has_camera = true;
  s.camera.eye = {0, 0, 5e14};
  s.camera.target = {0, 0, 0};
  s.camera.fov_y_deg = 90;
  s.camera.near_plane = kMinNearPlane;
  s.camera.far_plane = kMaxFarPlane;
  s.background = rgb(kMaxColour);
  SceneObject o;
  const glm::dvec3 tri[] = {
      {-kMaxCoordinate, -kMaxCoordinate, 0}, {kMaxCoordinate, -kMaxCoordinate, 0}, {0, kMaxCoordinate, 0}};
  o.mesh.add_polygon(tri);
  o.material = {rgb(kMaxColour), rgb(kMaxColour), rgb(kMaxColour), shininess};
  s.objects.push_back(o);
  for (int i = 0; i < 8; ++i) {
    PhongLight l;
    l.position = {i == 0 ? -kMaxCoordinate : 0.0, 0.0, i == 1 ? 0.0 : light_z};  // light 1 lies on the face
    l.ambient = l.diffuse = l.specular = rgb(kMaxColour);
    s.lights.push_back(l);
  }
  return s;
}

// Every number in the probe's JSON, recursively.
void expect_finite(const nlohmann::json& j, const std::string& where) {
  if (j.is_number()) {
    EXPECT_TRUE(std::isfinite(j.get<double>())) << where << " = " << j.dump();
  }
  for (auto it = j.begin(); j.is_structured() && it != j.end(); ++it)
    expect_finite(*it, where + "/" + (j.is_object() ? it.key() : "[]"));
}

TEST(RenderLimits, EveryProbeValueIsFiniteAcrossTheRange) {
  for (const double a : {0.0, 1.0, 0.5, kMaxShininess})
    for (const double light_z : {kMaxCoordinate, 1.0, -kMaxCoordinate}) {
      const Scene s = scene_at_bounds(a, light_z);
      ASSERT_NO_THROW(check_render_ranges(s));
      const SceneRaycaster rc(s);
      int hits = 0;
      for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 12; ++x) {
          const PixelProbe p = probe_pixel(s, rc, 12, 12, x, y);
          hits += p.hit.has_value();
          for (int c = 0; c < 3; ++c)
            ASSERT_TRUE(std::isfinite(p.total[c])) << "a=" << a << " pixel " << x << "," << y;
          expect_finite(probe_json(s, p), "a=" + std::to_string(a) + " z=" + std::to_string(light_z));
        }
      EXPECT_GT(hits, 20) << "the triangle should cover much of the view";
    }
}

std::string refusal(const Scene& s) {
  try {
    check_render_ranges(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RenderLimits, OneStepPastABoundIsRefusedNamingTheKey) {
  const double over_colour = std::nextafter(kMaxColour, 1e300);
  const double over_coord = std::nextafter(kMaxCoordinate, 1e300);
  Scene s = scene_at_bounds(1, 1);
  s.file = "s.json";
  s.lights[3].diffuse.g = over_colour;
  EXPECT_NE(refusal(s).find("s.json: lights[3].diffuse[1]: must be <= 1e6"), std::string::npos) << refusal(s);
  s = scene_at_bounds(1, 1);
  s.objects[0].material.shininess = std::nextafter(kMaxShininess, 1e300);
  EXPECT_NE(refusal(s).find("objects[0].material.shininess: must be <= 1e6"), std::string::npos)
      << refusal(s);
  s = scene_at_bounds(1, 1);
  s.objects[0].mesh.positions[2].y = -over_coord;
  EXPECT_NE(refusal(s).find("objects[0]: vertex 2 "), std::string::npos) << refusal(s);
  s = scene_at_bounds(1, 1);
  s.objects[0].mesh.positions[1].x = std::nan("");
  EXPECT_NE(refusal(s).find("outside the coordinate range"), std::string::npos) << refusal(s);
  s = scene_at_bounds(1, 1);
  s.lights[0].position.x = -over_coord;
  EXPECT_NE(refusal(s).find("lights[0].position"), std::string::npos) << refusal(s);
  s = scene_at_bounds(1, 1);
  s.camera.far_plane = std::nextafter(kMaxFarPlane, 1e300);
  EXPECT_NE(refusal(s).find("camera.far: must be <= 1e15"), std::string::npos) << refusal(s);
  s = scene_at_bounds(1, 1);
  s.camera.near_plane = std::nextafter(kMinNearPlane, 0.0);
  EXPECT_NE(refusal(s).find("camera.near"), std::string::npos) << refusal(s);
}

}  // namespace
}  // namespace render_limits_test
}  // namespace pv
