// Scene version 2's lighting keys: light casters (type, direction, cone,
// attenuation) and the specular model (docs/contract.md, Light casters and shadows).
#include <cmath>

#include <glm/geometric.hpp>

#include "io/scene_json_build.hpp"

namespace pv::scene_json {
namespace {

// One of names, or a failure listing them with the nearest as a suggestion.
std::size_t read_choice(const ErrorSite& site, const json& j, const std::string& path,
                        const std::vector<std::string>& names) {
  const std::string s = read_string(site, j, path);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (s == names[i]) return i;
  const std::string near = closest_name(s, names);
  site.fail(path, "expected " + quoted_list(names) + ", got \"" + printable(s) + "\"" +
                      (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

glm::dvec3 read_direction(const ErrorSite& site, const json& j, const std::string& path) {
  const glm::dvec3 d = read_vec3(site, j, path);
  if (!(glm::length(d) > 0.0) || !std::isfinite(glm::length(d)))
    site.fail(path, "must be a nonzero vector (the way the light travels), got [" + format_number(d.x) +
                        ", " + format_number(d.y) + ", " + format_number(d.z) + "]");
  return d;
}

double read_cutoff(const ErrorSite& site, const json& j, const std::string& path) {
  const double c = read_number(site, j, path);
  if (!(c > 0.0 && c <= 90.0)) site.fail(path, "must be in (0, 90], got " + format_number(c));
  return c;
}

// [k_c, k_l, k_q], each >= 0 and not all 0 (att = 1 / (k_c + k_l d + k_q d^2)).
glm::dvec3 read_attenuation(const ErrorSite& site, const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 3)
    site.fail(path, "expected [k_c, k_l, k_q] (three numbers >= 0), got " + describe(j));
  glm::dvec3 k;
  for (int i = 0; i < 3; ++i) k[i] = read_min(site, j[i], index_path(path, i), 0, true);
  if (k == glm::dvec3(0.0))
    site.fail(path, "must not be [0, 0, 0]: att = 1 / (k_c + k_l*d + k_q*d^2) would divide by 0");
  return k;
}

const std::vector<std::string>& type_names() {
  static const std::vector<std::string> n{"point", "directional", "spot"};
  return n;
}

}  // namespace

void read_light_caster(const ErrorSite& site, const json& j, const std::string& path, PhongLight& l) {
  if (const json* t = member(j, "type"))
    l.type = static_cast<LightType>(read_choice(site, *t, path + ".type", type_names()));
  read_opt(site, j, path, "direction", l.direction, read_direction);
  read_opt(site, j, path, "cutoff_deg", l.cutoff_deg, read_cutoff);
  if (const json* e = member(j, "spot_exponent"))
    l.spot_exponent = read_min(site, *e, path + ".spot_exponent", 0, true);
  read_opt(site, j, path, "attenuation", l.attenuation, read_attenuation);
  // Keys another type uses are accepted and kept (the viewer switches types);
  // the keys this type cannot do without are required.
  const std::string name = type_names()[static_cast<std::size_t>(l.type)];
  const std::string at = site.is_overridden(path + ".type") ? path + ".type" : path;  // blame --set's type
  if (l.type != LightType::Point && !member(j, "direction"))
    site.fail(at, "a " + name + " light needs \"direction\": the way the light travels, e.g. [0, 0, -1]");
  if (l.type == LightType::Spot && !member(j, "cutoff_deg"))
    site.fail(at, "a spot light needs \"cutoff_deg\": the cone's half-angle in (0, 90] degrees");
}

SpecularModel read_specular_model(const ErrorSite& site, const json& j, const std::string& path) {
  return read_choice(site, j, path, {"phong", "blinn"}) == 0 ? SpecularModel::Phong : SpecularModel::Blinn;
}

namespace {

// render.shadow_map.size: a power of two, so the map's texel grid halves and doubles cleanly.
int read_map_size(const ErrorSite& site, const json& j, const std::string& path) {
  const double v = read_number(site, j, path);
  for (int size = 256; size <= 8192; size *= 2)
    if (v == size) return size;
  site.fail(path, "must be a power of two in [256, 8192] (texels a side), got " + format_number(v));
}

int read_pcf(const ErrorSite& site, const json& j, const std::string& path) {
  const double v = read_number(site, j, path);
  for (int ok : {1, 3, 5})
    if (v == ok) return ok;
  site.fail(path, "must be 1 (no filter), 3 or 5 (the filter's width in texels), got " + format_number(v));
}

}  // namespace

void read_shadow_settings(const ErrorSite& site, const json& render, RenderSettings& r) {
  if (const json* m = member(render, "shadow_method"))
    r.shadow_method =
        static_cast<ShadowMethod>(read_choice(site, *m, "render.shadow_method", {"exact", "map", "auto"}));
  if (const json* m = member(render, "shadow_map")) {
    check_object(site, *m, "render.shadow_map", schema_shadow_map());
    read_opt(site, *m, "render.shadow_map", "size", r.shadow_map_size, read_map_size);
    read_opt(site, *m, "render.shadow_map", "pcf", r.shadow_map_pcf, read_pcf);
  }
}

}  // namespace pv::scene_json
