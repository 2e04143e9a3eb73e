// The Phong lighting contract on the CPU, in double (docs/contract.md, Lighting).
#include "lighting/phong.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace pv {

double specular_power(double cos_vr, double shininess) {
  if (shininess == 0.0) return 1.0;  // pow(0, 0) is undefined in GLSL: branch
  return std::pow(std::max(cos_vr, 0.0), shininess);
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

rgb phong_shade(const PhongMaterial& m, std::span<const PhongLight> lights,
                const glm::dvec3& point, const glm::dvec3& normal, const glm::dvec3& eye,
                bool two_sided, const PhongTerms& terms, PhongDetail* detail) {
  const glm::dvec3 V = safe_normalize(eye - point);          // to the viewer
  glm::dvec3 N = normal;                                      // unit or zero
  if (two_sided && glm::dot(N, V) < 0.0) N = -N;              // face the viewer
  const bool has_normal = glm::dot(N, N) > 0.0;
  if (detail) {
    detail->normal = N;
    detail->to_viewer = V;
    detail->lights.assign(lights.size(), {});
  }
  rgb total(0.0);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const PhongLight& l = lights[i];
    PhongLightTerms t;
    if (terms.ambient) t.ambient = m.ambient * l.ambient;    // I_a = m_a * l_a
    t.to_light = safe_normalize(l.position - point);          // L; zero at the light
    const bool lit_geometry = has_normal && glm::dot(t.to_light, t.to_light) > 0.0;
    if (lit_geometry) {
      t.cos_nl = glm::dot(N, t.to_light);                     // cos(N, L)
      t.reflected = 2.0 * t.cos_nl * N - t.to_light;          // R = reflect L about N
      t.cos_vr = std::max(glm::dot(t.reflected, V), 0.0);     // cos(V, R) clamped
      const double diffuse_factor = std::max(t.cos_nl, 0.0);
      const bool gate = t.cos_nl > 0.0 || terms.ungated_specular;
      const double specular_factor = gate ? specular_power(t.cos_vr, m.shininess) : 0.0;
      if (terms.diffuse) t.diffuse = m.diffuse * l.diffuse * diffuse_factor;     // I_d
      if (terms.specular) t.specular = m.specular * l.specular * specular_factor;  // I_s
    }
    total += t.ambient + t.diffuse + t.specular;
    if (detail) detail->lights[i] = t;
  }
  return total;
}

}  // namespace pv
