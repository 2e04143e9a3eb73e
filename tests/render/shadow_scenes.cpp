// The shadow render tests' shared scenes and masks (shadow_scenes.hpp).
#include "shadow_scenes.hpp"

#include <array>
#include <cstdlib>

#include <glm/geometric.hpp>

#include "reference/image_compare.hpp"
#include "reference/shadow_rays.hpp"

namespace pv::test {

SceneObject square(const char* name, glm::dvec3 c, double h, rgb diffuse) {
  SceneObject o;
  o.name = name;
  const std::array<glm::dvec3, 4> q{c + glm::dvec3{-h, -h, 0}, c + glm::dvec3{h, -h, 0},
                                    c + glm::dvec3{h, h, 0}, c + glm::dvec3{-h, h, 0}};
  o.mesh.add_polygon(q);
  o.material.ambient = rgb(0.15);
  o.material.diffuse = diffuse;
  o.material.specular = rgb(0.3);
  o.material.shininess = 12;
  return o;
}

SceneObject box(const char* name, glm::dvec3 lo, glm::dvec3 hi) {
  SceneObject o;
  o.name = name;
  for (int i = 0; i < 8; ++i)
    o.mesh.positions.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) o.mesh.add_face(f);
  o.material.ambient = rgb(0.2, 0.1, 0.1);
  o.material.diffuse = rgb(0.7, 0.3, 0.2);
  o.material.specular = rgb(0.4);
  o.material.shininess = 20;
  return o;
}

PhongLight point_light(glm::dvec3 p) {
  PhongLight l;
  l.position = p;
  l.ambient = rgb(0.2);
  l.diffuse = rgb(1, 0.95, 0.9);
  l.specular = rgb(1);
  return l;
}

Scene plate_and_box() {
  Scene s;
  s.has_camera = true;
  s.camera.eye = {0.5, -5, 4};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.camera.fov_y_deg = 50;
  s.camera.near_plane = 0.1;
  s.camera.far_plane = 50;
  s.background = rgb(0.05, 0.1, 0.15);
  s.render.shadows = true;
  s.objects.push_back(square("floor", {0, 0, 0}, 3, rgb(0.6, 0.7, 0.8)));
  s.objects.push_back(square("plate", {-0.6, 0.2, 0.8}, 0.6, rgb(0.3, 0.8, 0.3)));
  s.objects.push_back(box("box", {1.0, 0.3, 0.0}, {1.8, 1.1, 0.9}));
  s.lights.push_back(point_light({0.3, -0.4, 3}));
  return s;
}

Scene grazing_directional() {
  Scene s = plate_and_box();
  PhongLight sun = point_light({0, 0, 0});
  sun.type = LightType::Directional;
  sun.direction = {-1, -0.3, -0.0524};  // about 87 degrees from the floor's normal
  s.lights = {sun};
  return s;
}

Scene light_at_89_degrees() {
  Scene s = plate_and_box();
  s.objects.erase(s.objects.begin() + 1);      // floor and box: the box's shadow runs far along +x
  s.lights = {point_light({-3000, 0, 52.4})};  // 89 degrees from the normal at the origin
  s.lights[0].diffuse = rgb(40);               // bright enough that a wrongly shadowed pixel shows
  return s;
}

Scene light_close_to_a_face() {
  Scene s = plate_and_box();
  s.lights = {point_light({-0.6, 0.2, 0.81})};  // 0.01 above the plate: its shadow covers most of the floor
  return s;
}

Scene thin_wall(glm::dvec3 light) {
  Scene s = plate_and_box();
  s.objects.resize(1);
  SceneObject wall;
  wall.name = "wall";
  const std::array<glm::dvec3, 4> q{glm::dvec3{0, -1, 0.2}, {0, 1, 0.2}, {0, 1, 1.2}, {0, -1, 1.2}};
  wall.mesh.add_polygon(q);  // a single polygon in the plane x = 0
  wall.material = s.objects[0].material;
  s.objects.push_back(wall);
  s.lights = {point_light(light)};
  return s;
}

Scene coplanar_neighbours() {
  Scene s = plate_and_box();
  s.objects.erase(s.objects.begin() + 2);  // floor and plate
  const std::array<glm::dvec3, 4> left{glm::dvec3{-3, -3, 0}, {0.1, -3, 0}, {0.1, 3, 0}, {-3, 3, 0}};
  const std::array<glm::dvec3, 4> right{glm::dvec3{0.1, -3, 0}, {3, -3, 0}, {3, 3, 0}, {0.1, 3, 0}};
  s.objects[0].mesh = PolygonMesh{};
  s.objects[0].mesh.add_polygon(left);
  SceneObject other = s.objects[0];
  other.name = "floor, right";
  other.mesh = PolygonMesh{};
  other.mesh.add_polygon(right);
  s.objects.push_back(other);
  s.lights = {point_light({-3000, 0, 52.4})};
  s.lights[0].diffuse = rgb(40);
  return s;
}

Scene coincident_patch() {
  Scene s = plate_and_box();
  s.objects.push_back(square("patch", {-0.5, 0.3, 0}, 1.2, rgb(0.9, 0.2, 0.1)));
  return s;
}

std::vector<std::uint8_t> away_from_shadow_edges(const Scene& s, const ReferenceImage& ref, int kW, int kH,
                                                 std::size_t& shadowed) {
  const SceneRaycaster caster(s);
  const Camera cam = effective_camera(s);
  std::vector<std::int64_t> key(std::size_t(kW) * kH, -1);  // face id * 2^8 + vis bits
  shadowed = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const Ray ray = pixel_ray(cam, kW, kH, x + 0.5, y + 0.5);
      const auto [t0, t1] = view_depth_range(cam, ray, true);
      const auto hit = caster.intersect(ray, t0, t1);
      if (!hit) continue;
      std::int64_t bits = 0;
      const auto vis = light_visibility(s, caster, *hit);
      for (std::size_t i = 0; i < vis.size(); ++i) bits |= std::int64_t(vis[i] > 0.0) << i;
      key[std::size_t(y) * kW + x] = caster.global_face_id(hit->object, hit->face) * 256 + bits;
    }
  std::vector<std::uint8_t> mask = interior_mask(ref.face_id, kW, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      std::uint8_t& m = mask[std::size_t(y) * kW + x];
      const std::int64_t k = key[std::size_t(y) * kW + x];
      for (int dy = -2; dy <= 2 && m; ++dy)
        for (int dx = -2; dx <= 2 && m; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= kW || yy >= kH || key[std::size_t(yy) * kW + xx] != k) m = 0;
        }
      if (m && k >= 0 && (k & 255) != (std::int64_t(1) << s.lights.size()) - 1) ++shadowed;
    }
  return mask;
}

ShadowViewCount check_shadow_view(const Scene& s, int light, const std::vector<std::uint8_t>& rgb8,
                                  const std::vector<std::uint8_t>& mask, int w, int h) {
  const SceneRaycaster caster(s);
  const Camera cam = effective_camera(s);
  const PhongLight& l = s.lights[std::size_t(light)];
  static const int kColour[3][3] = {{255, 217, 153}, {0, 51, 153}, {77, 77, 77}};
  ShadowViewCount n;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!mask[std::size_t(y) * w + x]) continue;
      const auto hit = caster.intersect(pixel_ray(cam, w, h, x + 0.5, y + 0.5));
      if (!hit) continue;
      const glm::dvec3 L = l.type == LightType::Directional ? -glm::normalize(l.direction)
                                                            : glm::normalize(l.position - hit->point);
      const bool facing = glm::dot(caster.face_normal(hit->object, hit->face), L) > 0.0;
      const bool vis = trace_shadow_ray(caster, l, *hit).visible;
      const int kind = !facing ? 2 : vis ? 0 : 1;  // lit, shadowed, away
      ++(kind == 0 ? n.lit : kind == 1 ? n.shadowed : n.away);
      const std::uint8_t* px = &rgb8[(std::size_t(y) * w + x) * 3];
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(px[c]) - kColour[kind][c]) > 1) {
          ++n.wrong;
          n.wrongly_shadowed += kind == 0;
          break;
        }
    }
  return n;
}

}  // namespace pv::test
