// Pixel probes: ray through the pixel centre, nearest hit, the contract at O.
#include "reference/probe.hpp"

#include <glm/geometric.hpp>

namespace pv {

PixelProbe probe_pixel(const Scene& scene, const SceneRaycaster& raycaster, int width, int height, int x, int y,
                       const PhongTerms& terms) {
  PixelProbe p;
  p.x = x;
  p.y = y;
  const Camera cam = effective_camera(scene);
  const Ray ray = pixel_ray(cam, width, height, x + 0.5, y + 0.5);  // the pixel centre
  auto hit = raycaster.intersect(ray);
  if (hit) {
    // GL clips outside [near, far] measured along the view axis, not the ray.
    const double depth = glm::dot(hit->point - cam.eye, glm::normalize(cam.target - cam.eye));
    if (depth < cam.near_plane || depth > cam.far_plane) hit.reset();
  }
  p.hit = hit;
  if (hit) {
    const SceneObject& o = scene.objects[hit->object];
    p.total = phong_shade(o.material, scene.lights, hit->point, raycaster.face_normal(hit->object, hit->face),
                          cam.eye, scene.render.two_sided, terms, &p.detail);
  } else {
    p.total = scene.background;
  }
  for (int c = 0; c < 3; ++c) p.expected_rgb8[c] = to_rgb8(p.total[c]);
  return p;
}

static nlohmann::json vec(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

nlohmann::json probe_json(const Scene& scene, const PixelProbe& p) {
  nlohmann::json j;
  j["pixel"] = {p.x, p.y};
  j["hit"] = p.hit.has_value();
  if (p.hit) {
    j["object"] = p.hit->object;
    j["object_name"] = scene.objects[p.hit->object].name;
    j["face"] = p.hit->face;
    j["point"] = vec(p.hit->point);
    j["normal"] = vec(p.detail.normal);
    j["to_viewer"] = vec(p.detail.to_viewer);
    nlohmann::json lights = nlohmann::json::array();
    for (const auto& t : p.detail.lights)
      lights.push_back({{"to_light", vec(t.to_light)}, {"reflected", vec(t.reflected)}, {"cos_nl", t.cos_nl},
                        {"cos_vr", t.cos_vr}, {"ambient", vec(t.ambient)}, {"diffuse", vec(t.diffuse)},
                        {"specular", vec(t.specular)}});
    j["lights"] = lights;
  } else {
    j["object"] = nullptr;
    j["face"] = nullptr;
    j["point"] = nullptr;
    j["normal"] = nullptr;
    j["to_viewer"] = nullptr;
    j["lights"] = nlohmann::json::array();
  }
  j["total"] = vec(p.total);
  j["expected_rgb8"] = {p.expected_rgb8[0], p.expected_rgb8[1], p.expected_rgb8[2]};
  if (p.rendered_rgb8) j["rendered_rgb8"] = {(*p.rendered_rgb8)[0], (*p.rendered_rgb8)[1], (*p.rendered_rgb8)[2]};
  else j["rendered_rgb8"] = nullptr;
  return j;
}

}  // namespace pv
