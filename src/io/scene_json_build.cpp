// Scene JSON v1 document -> Scene: version, camera, lights, render settings.
#include "io/scene_json_build.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "scene/render_limits.hpp"
#include "scene/scene_limits.hpp"

namespace pv::scene_json {
namespace {

constexpr int kVersion = 2;  // version 1 files read as before: every version 2 key has a v1 default

void check_version(const ErrorSite& site, const json& j) {
  const double v = read_number(site, j, "version");
  if (v > kVersion && v == std::floor(v))
    site.fail("version", "version " + format_number(v) + " is newer than this phongview reads (" +
                             std::to_string(kVersion) + "); upgrade phongview");
  if (v != 1 && v != kVersion) site.fail("version", "must be 1 or 2, got " + format_number(v));
}

Camera read_camera(const ErrorSite& site, const json& j) {
  const std::string path = "camera";
  check_object(site, j, path, schema_camera());
  Camera c;
  read_opt(site, j, path, "eye", c.eye, read_vec3);
  read_opt(site, j, path, "target", c.target, read_vec3);
  read_opt(site, j, path, "up", c.up, read_vec3);
  if (const json* v = member(j, "fov_y_deg")) {
    c.fov_y_deg = read_number(site, *v, "camera.fov_y_deg");
    if (!(c.fov_y_deg > 0 && c.fov_y_deg < 180))
      site.fail("camera.fov_y_deg", "must be in (0, 180) degrees, got " + format_number(c.fov_y_deg));
  }
  if (const json* v = member(j, "near")) c.near_plane = read_min(site, *v, "camera.near", 0, false);
  if (const json* v = member(j, "far")) c.far_plane = read_number(site, *v, "camera.far");
  if (!(c.far_plane > c.near_plane))
    site.fail(member(j, "far") ? "camera.far" : "camera.near", "camera.far (" + format_number(c.far_plane) +
                                                                   ") must be > camera.near (" +
                                                                   format_number(c.near_plane) + ")");
  const glm::dvec3 view = c.target - c.eye;
  const std::string at =
      site.is_overridden("camera.eye") || !member(j, "target") ? "camera.eye" : "camera.target";
  if (glm::length(view) == 0)
    site.fail(at, "camera.eye equals camera.target: the camera has no view direction");
  const double cross = glm::length(glm::cross(view, c.up));
  if (!(cross > 1e-12 * glm::length(view) * glm::length(c.up)))
    site.fail(member(j, "up") ? "camera.up" : at,
              "camera.up must not be zero or parallel to the view direction (target - eye)");
  return c;
}

std::vector<PhongLight> read_lights(const ErrorSite& site, const json& j) {
  if (!j.is_array()) site.fail("lights", "expected a list of lights, got " + describe(j));
  if (j.size() > kMaxLights)
    site.fail("lights", "has " + std::to_string(j.size()) + " lights; at most " + std::to_string(kMaxLights) +
                            " are supported");
  std::vector<PhongLight> lights;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string path = index_path("lights", i);
    check_object(site, j[i], path, schema_light());
    PhongLight l;
    read_opt(site, j[i], path, "position", l.position, read_vec3);
    read_opt(site, j[i], path, "ambient", l.ambient, read_colour);
    read_opt(site, j[i], path, "diffuse", l.diffuse, read_colour);
    read_opt(site, j[i], path, "specular", l.specular, read_colour);
    read_light_caster(site, j[i], path, l);
    lights.push_back(l);
  }
  return lights;
}

ShadingFrequency read_shading(const ErrorSite& site, const json& j, const std::string& path) {
  const std::string s = read_string(site, j, path);
  if (s == "fragment") return ShadingFrequency::Fragment;
  if (s == "vertex") return ShadingFrequency::Vertex;
  if (s == "face") return ShadingFrequency::Face;
  const std::vector<std::string> names{"fragment", "vertex", "face"};
  const std::string near = closest_name(s, names);
  site.fail(path, "expected " + quoted_list(names) + ", got \"" + printable(s) + "\"" +
                      (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

int read_msaa(const ErrorSite& site, const json& j, const std::string& path) {
  const double v = read_number(site, j, path);
  for (int ok : {0, 1, 2, 4, 8})
    if (v == ok) return ok;
  site.fail(path, "must be one of 0, 1, 2, 4, 8 (samples per pixel), got " + format_number(v));
}

ViewMode read_view(const ErrorSite& site, const json& j, const std::string& path) {
  const std::string s = read_string(site, j, path);
  const std::vector<std::string> names{"lit", "cos_nl", "cos_vr", "specular_factor", "saturation", "shadow"};
  for (std::size_t i = 0; i < names.size(); ++i)
    if (s == names[i]) return ViewMode(int(i));
  const std::string near = closest_name(s, names);
  site.fail(path, "expected " + quoted_list(names) + ", got \"" + printable(s) + "\"" +
                      (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

int read_view_light(const ErrorSite& site, const json& j, const std::string& path) {
  const double v = read_number(site, j, path);
  if (!(v >= 0 && v < double(kMaxLights)) || v != double(int(v)))
    site.fail(path, "must be a light's index, a whole number in [0, " + std::to_string(kMaxLights - 1) +
                        "], got " + format_number(v));
  return int(v);
}

RenderSettings read_render(const ErrorSite& site, const json& j) {
  check_object(site, j, "render", schema_render());
  RenderSettings r;
  read_opt(site, j, "render", "two_sided", r.two_sided, read_bool);
  read_opt(site, j, "render", "shading", r.shading, read_shading);
  read_opt(site, j, "render", "msaa", r.msaa_samples, read_msaa);
  read_opt(site, j, "render", "specular_model", r.specular_model, read_specular_model);
  read_opt(site, j, "render", "shadows", r.shadows, read_bool);
  read_shadow_settings(site, j, r);
  if (const json* n = member(j, "normals")) {
    check_object(site, *n, "render.normals", schema_normals());
    read_opt(site, *n, "render.normals", "show", r.show_normals, read_bool);
    if (const json* len = member(*n, "length"))
      r.normals_length = read_min(site, *len, "render.normals.length", 0, false);
    read_opt(site, *n, "render.normals", "at_vertices", r.normals_at_vertices, read_bool);
  }
  read_opt(site, j, "render", "view", r.view, read_view);
  read_opt(site, j, "render", "view_light", r.view_light, read_view_light);
  if (const json* t = member(j, "terms")) {
    check_object(site, *t, "render.terms", schema_terms());
    read_opt(site, *t, "render.terms", "ambient", r.term_ambient, read_bool);
    read_opt(site, *t, "render.terms", "diffuse", r.term_diffuse, read_bool);
    read_opt(site, *t, "render.terms", "specular", r.term_specular, read_bool);
  }
  if (const json* e = member(j, "edges")) {
    check_object(site, *e, "render.edges", schema_edges());
    read_opt(site, *e, "render.edges", "show", r.show_edges, read_bool);
    read_opt(site, *e, "render.edges", "diagonals", r.edges_diagonals, read_bool);
  }
  return r;
}

std::vector<SceneObject> read_objects(const ErrorSite& site, const json& j, const std::string& base_dir) {
  if (!j.is_array()) site.fail("objects", "expected a list of objects, got " + describe(j));
  if (j.size() > kMaxObjects)
    site.fail("objects",
              "has " + std::to_string(j.size()) + " objects; the limit is " + std::to_string(kMaxObjects));
  std::vector<SceneObject> objects;
  Budget budget;
  for (std::size_t i = 0; i < j.size(); ++i)
    objects.push_back(read_object(site, j[i], index_path("objects", i), i, base_dir, budget));
  return objects;
}

}  // namespace

Scene build_scene(const ErrorSite& site, const json& root, const std::string& base_dir) {
  if (!root.is_object()) site.fail("", "a scene must be a JSON object {...}, got " + describe(root));
  check_object(site, root, "", schema_root());
  if (const json* v = member(root, "version")) check_version(site, *v);
  Scene s;
  if (const json* c = member(root, "camera")) {
    s.camera = read_camera(site, *c);
    s.has_camera = true;
  }
  read_opt(site, root, "", "background", s.background, read_colour);
  read_opt(site, root, "", "ambient", s.ambient, read_colour);
  if (const json* r = member(root, "render")) s.render = read_render(site, *r);
  if (const json* o = member(root, "objects")) s.objects = read_objects(site, *o, base_dir);
  if (const json* l = member(root, "lights")) s.lights = read_lights(site, *l);
  else s.lights.push_back(default_light(s));
  if (s.render.view_light > 0 && std::size_t(s.render.view_light) >= s.lights.size())
    site.fail("render.view_light", "light " + std::to_string(s.render.view_light) +
                                       " does not exist: the scene has " + std::to_string(s.lights.size()) +
                                       " light" + (s.lights.size() == 1 ? "" : "s"));
  return s;
}

PhongLight default_light(const Scene& scene) {
  PhongLight light;
  const Bounds b = scene_bounds(scene);
  if (b.empty()) return light;
  const Camera cam = effective_camera(scene, b);
  const glm::dvec3 back = glm::normalize(cam.eye - cam.target);       // towards the viewer
  const glm::dvec3 right = glm::normalize(glm::cross(cam.up, back));  // screen right
  const glm::dvec3 up = glm::cross(back, right);
  const double r = std::max(b.radius(), 1e-3);
  light.position = b.centre() + 2.0 * r * (right + up + 1.5 * back);
  // A mesh near the edge of the coordinate range would put it past the edge,
  // where the range check refuses a key the user never wrote: kept inside.
  for (int a = 0; a < 3; ++a)
    light.position[a] = std::clamp(light.position[a], -kMaxCoordinate, kMaxCoordinate);
  return light;
}

}  // namespace pv::scene_json
