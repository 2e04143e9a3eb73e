// Pixel probes: ray through the pixel centre, nearest hit, the contract at O.
#include "reference/probe.hpp"

#include <glm/geometric.hpp>

namespace pv {

PixelProbe probe_pixel(const Scene& scene, const SceneRaycaster& raycaster, int width, int height, int x,
                       int y, const PhongTerms& terms) {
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
    shade_probe_hit(scene, raycaster, cam.eye, terms, p);
    return p;
  }
  p.total = scene.background;
  for (int c = 0; c < 3; ++c) p.expected_rgb8[c] = to_rgb8(p.total[c]);
  return p;
}

void shade_probe_hit(const Scene& scene, const SceneRaycaster& raycaster, const glm::dvec3& eye,
                     const PhongTerms& terms, PixelProbe& p) {
  const SurfaceHit& hit = *p.hit;
  const SceneObject& o = scene.objects[hit.object];
  p.shadows.clear();
  const std::vector<double> vis = light_visibility(scene, raycaster, hit, &p.shadows);
  p.total = phong_shade(o.material, scene.lights, scene_lighting(scene), hit.point,
                        raycaster.face_normal(hit.object, hit.face), eye, terms, &p.detail, vis);
  for (int c = 0; c < 3; ++c) p.expected_rgb8[c] = to_rgb8(p.total[c]);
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
    for (std::size_t i = 0; i < p.detail.lights.size(); ++i) {
      const PhongLightTerms& t = p.detail.lights[i];
      const LightType type = i < scene.lights.size() ? scene.lights[i].type : LightType::Point;
      nlohmann::json l = {{"type", light_type_name(type)},
                          {"to_light", vec(t.to_light)},
                          {"reflected", vec(t.reflected)},
                          {"half_vector", vec(t.half_vector)},
                          {"cos_nl", t.cos_nl},
                          {"cos_vr", t.cos_vr},
                          {"cos_nh", t.cos_nh},
                          {"distance", t.distance},
                          {"attenuation", t.attenuation}};
      l["spot"] = t.spot;
      if (type == LightType::Spot) l["spot_cos"] = t.spot_cos;  // s = dot(-L, axis)
      l["ambient"] = vec(t.ambient);
      l["diffuse"] = vec(t.diffuse);
      l["specular"] = vec(t.specular);
      // docs/contract.md, Light casters and shadows: vis and the occluder nearest to O.
      l["visible"] = t.visibility > 0.0;
      if (i < p.shadows.size() && p.shadows[i].blocker) {
        const SurfaceHit& b = *p.shadows[i].blocker;
        l["blocked_by"] = {{"object", b.object}, {"face", b.face}, {"point", vec(b.point)}};
      } else {
        l["blocked_by"] = nullptr;
      }
      lights.push_back(std::move(l));
    }
    j["lights"] = lights;
    j["emission"] = vec(p.detail.emission);
    j["scene_ambient"] = vec(p.detail.scene_ambient);
    j["specular_model"] = scene.render.specular_model == SpecularModel::Blinn ? "blinn" : "phong";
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
  if (p.rendered_rgb8)
    j["rendered_rgb8"] = {(*p.rendered_rgb8)[0], (*p.rendered_rgb8)[1], (*p.rendered_rgb8)[2]};
  else j["rendered_rgb8"] = nullptr;
  return j;
}

}  // namespace pv
