// The lighting equation on the CPU, in double (docs/contract.md, Lighting;
// Light casters and shadows).
#include "lighting/phong.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace pv {

double specular_power(double cos_vr, double shininess) {
  if (shininess == 0.0) return 1.0;  // pow(0, 0) is undefined in GLSL: branch
  return std::pow(std::max(cos_vr, 0.0), shininess);
}

double spot_factor(const PhongLight& l, double s) {
  if (l.type != LightType::Spot) return 1.0;
  if (!(s >= std::cos(glm::radians(l.cutoff_deg)))) return 0.0;        // outside the cone
  return l.spot_exponent == 0.0 ? 1.0 : std::pow(s, l.spot_exponent);  // s >= cos(90 deg) > 0 here
}

std::uint8_t to_rgb8(double c) {
  if (!(c > 0.0)) return 0;  // also NaN
  if (c >= 1.0) return 255;
  return static_cast<std::uint8_t>(std::lround(255.0 * c));
}

static glm::dvec3 safe_normalize(const glm::dvec3& v) {
  const double len = glm::length(v);
  if (!(len > 0.0) || !std::isfinite(len)) return glm::dvec3(0.0);
  return v / len;
}

// L, d, att and the spot factor of light l at O; L is zero when the light is at O.
static void light_ray(const PhongLight& l, const glm::dvec3& point, PhongLightTerms& t) {
  if (l.type == LightType::Directional) {
    t.to_light = -safe_normalize(l.direction);  // L = -normalize(direction), att = 1
    return;
  }
  t.distance = glm::length(l.position - point);  // d
  t.to_light = safe_normalize(l.position - point);
  const glm::dvec3 k = l.attenuation;  // [k_c, k_l, k_q]
  const double denom = k.x + k.y * t.distance + k.z * t.distance * t.distance;
  const bool at_light = !(t.distance > 0.0);  // then denom = k_c
  t.attenuation = denom > 0.0 ? std::min(1.0 / denom, kMaxAttenuation)
                  : at_light  ? 0.0              // k_c = 0 at the light: 0
                              : kMaxAttenuation;  // d^2 underflowed: as near as it gets
  if (l.type == LightType::Spot && glm::dot(t.to_light, t.to_light) > 0.0) {
    t.spot_cos = glm::dot(-t.to_light, safe_normalize(l.direction));  // s
    t.spot = spot_factor(l, t.spot_cos);
  }  // at O: spot = 1
}

rgb phong_shade(const PhongMaterial& m, std::span<const PhongLight> lights, const SceneLighting& scene,
                const glm::dvec3& point, const glm::dvec3& normal, const glm::dvec3& eye,
                const PhongTerms& terms, PhongDetail* detail, std::span<const double> visibility) {
  const glm::dvec3 V = safe_normalize(eye - point);     // to the viewer
  glm::dvec3 N = normal;                                // unit or zero
  if (scene.two_sided && glm::dot(N, V) < 0.0) N = -N;  // face the viewer
  const bool has_normal = glm::dot(N, N) > 0.0;
  const rgb scene_ambient = terms.ambient ? m.ambient * scene.ambient : rgb(0.0);  // m_a * g_a
  if (detail) {
    detail->normal = N;
    detail->to_viewer = V;
    detail->emission = m.emission;
    detail->scene_ambient = scene_ambient;
    detail->lights.assign(lights.size(), {});
  }
  rgb total = m.emission + scene_ambient;  // m_e + m_a * g_a
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const PhongLight& l = lights[i];
    PhongLightTerms t;
    light_ray(l, point, t);                                      // L, att, spot
    const double k = t.attenuation * t.spot;                     // att * spot
    if (terms.ambient) t.ambient = k * (m.ambient * l.ambient);  // I_a = m_a * l_a: never shadowed
    if (i < visibility.size()) t.visibility = visibility[i];
    const double kv = k * t.visibility;  // att * spot * vis
    const bool lit_geometry = has_normal && glm::dot(t.to_light, t.to_light) > 0.0;
    if (lit_geometry) {
      t.cos_nl = glm::dot(N, t.to_light);                    // cos(N, L)
      t.reflected = 2.0 * t.cos_nl * N - t.to_light;         // R = reflect L about N
      t.cos_vr = std::max(glm::dot(t.reflected, V), 0.0);    // cos(V, R) clamped
      t.half_vector = safe_normalize(t.to_light + V);        // H; zero when L + V = 0
      t.cos_nh = std::max(glm::dot(N, t.half_vector), 0.0);  // cos(N, H) clamped
      const bool blinn = scene.specular_model == SpecularModel::Blinn;
      const double diffuse_factor = std::max(t.cos_nl, 0.0);
      const bool gate = (t.cos_nl > 0.0 || terms.ungated_specular) &&
                        (!blinn || glm::dot(t.half_vector, t.half_vector) > 0.0);  // L + V = 0: no H
      const double specular_factor = gate ? specular_power(blinn ? t.cos_nh : t.cos_vr, m.shininess) : 0.0;
      if (terms.diffuse) t.diffuse = kv * (m.diffuse * l.diffuse * diffuse_factor);       // I_d
      if (terms.specular) t.specular = kv * (m.specular * l.specular * specular_factor);  // I_s
    }
    total += t.ambient + t.diffuse + t.specular;
    if (detail) detail->lights[i] = t;
  }
  return total;
}

}  // namespace pv
