// Scene objects: inline polygons or mesh files, with transform and material.
#include <filesystem>

#include "base/input_error.hpp"
#include "io/input_file.hpp"
#include "io/mesh_import.hpp"
#include "io/scene_json_build.hpp"
#include "scene/scene_limits.hpp"
#include "scene/scene_transform.hpp"

namespace pv::scene_json {
namespace fs = std::filesystem;

void Budget::add(const ErrorSite& site, const std::string& path, std::size_t v, std::size_t f) {
  if (v > kMaxSceneVertices - vertices)
    site.fail(path, "the scene would have more than " + std::to_string(kMaxSceneVertices) +
                        " vertices (the limit)");
  if (f > kMaxSceneFaces - faces)
    site.fail(path,
              "the scene would have more than " + std::to_string(kMaxSceneFaces) + " faces (the limit)");
  vertices += v;
  faces += f;
}

namespace {

PhongMaterial read_material(const ErrorSite& site, const json& j, const std::string& path) {
  check_object(site, j, path, schema_material());
  PhongMaterial m;
  read_opt(site, j, path, "ambient", m.ambient, read_colour);
  read_opt(site, j, path, "diffuse", m.diffuse, read_colour);
  read_opt(site, j, path, "specular", m.specular, read_colour);
  if (const json* v = member(j, "shininess")) m.shininess = read_min(site, *v, path + ".shininess", 0, true);
  read_opt(site, j, path, "emission", m.emission, read_colour);
  return m;
}

glm::dvec3 read_scale(const ErrorSite& site, const json& j, const std::string& path) {
  const glm::dvec3 s = j.is_number() ? glm::dvec3(read_number(site, j, path)) : read_vec3(site, j, path);
  for (int i = 0; i < 3; ++i)
    if (s[i] == 0) site.fail(j.is_number() ? path : index_path(path, i), "must be nonzero, got 0");
  return s;
}

Transform read_transform(const ErrorSite& site, const json& j, const std::string& path) {
  check_object(site, j, path, schema_transform());
  Transform t;
  read_opt(site, j, path, "translate", t.translate, read_vec3);
  read_opt(site, j, path, "rotate_deg", t.rotate_deg, read_vec3);
  read_opt(site, j, path, "scale", t.scale, read_scale);
  return t;
}

// Checks shapes and counts first, then allocates once.
PolygonMesh read_polygons(const ErrorSite& site, const json& j, const std::string& path, Budget& budget) {
  if (!j.is_array()) site.fail(path, "expected a list of polygons, got " + describe(j));
  std::size_t points = 0;
  for (std::size_t f = 0; f < j.size(); ++f) {
    const json& poly = j[f];
    const std::string fp = index_path(path, f);
    if (!poly.is_array())
      site.fail(fp, "expected a polygon (a list of [x, y, z] points), got " + describe(poly));
    if (poly.size() < 3)
      site.fail(fp, "a polygon needs at least 3 points, got " + std::to_string(poly.size()));
    if (poly.size() > kMaxPolygonVertices)
      site.fail(fp, "a polygon of " + std::to_string(poly.size()) + " points exceeds the limit of " +
                        std::to_string(kMaxPolygonVertices));
    points += poly.size();
  }
  budget.add(site, path, points, j.size());
  PolygonMesh mesh;
  mesh.positions.reserve(points);
  mesh.face_indices.reserve(points);
  mesh.face_offsets.reserve(j.size() + 1);
  std::vector<glm::dvec3> pts;
  for (std::size_t f = 0; f < j.size(); ++f) {
    pts.clear();
    for (std::size_t i = 0; i < j[f].size(); ++i)
      pts.push_back(read_vec3(site, j[f][i], index_path(index_path(path, f), i)));
    mesh.add_polygon(pts);
  }
  return mesh;
}

PolygonMesh read_mesh_file(const ErrorSite& site, const std::string& rel, const std::string& path,
                           const std::string& base_dir, std::string& resolved, Budget& budget) {
  if (rel.empty()) site.fail(path, "expected a mesh file path, got an empty string");
  const fs::path p(rel);
  resolved = (p.is_absolute() || base_dir.empty() ? p : fs::path(base_dir) / p).lexically_normal().string();
  if (!is_mesh_path(resolved))
    site.fail(path, "'" + printable(rel) + "' is not a mesh file (expected .obj, .ply, .stl or .off)");
  check_readable(resolved, site.file, path, &site);
  PolygonMesh mesh = load_mesh_file(resolved);
  budget.add(site, path, mesh.positions.size(), mesh.face_count());
  return mesh;
}

// The same polygons with each face's points stored contiguously in face order,
// as scene_to_json writes them and the loader reads them back.
PolygonMesh renumbered(const PolygonMesh& m) {
  PolygonMesh out;
  out.positions.reserve(m.face_indices.size());
  std::vector<glm::dvec3> pts;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    m.face_points(f, pts);
    out.add_polygon(pts);
  }
  return out;
}

}  // namespace

void check_readable(const std::string& resolved, const std::string& file, const std::string& key,
                    const ErrorSite* site) {
  auto fail = [&](const std::string& msg) {
    if (site && !key.empty()) site->fail(key, msg);
    throw InputError(file, key, msg);
  };
  if (const std::string why = input_file_problem(resolved); !why.empty()) fail(why);
}

SceneObject read_object(const ErrorSite& site, const json& j, const std::string& path, std::size_t index,
                        const std::string& base_dir, Budget& budget) {
  check_object(site, j, path, schema_object());
  SceneObject o;
  o.name = "object" + std::to_string(index);
  read_opt(site, j, path, "name", o.name, read_string);
  if (const json* t = member(j, "transform")) o.transform = read_transform(site, *t, path + ".transform");
  if (const json* m = member(j, "material")) o.material = read_material(site, *m, path + ".material");
  const json* polys = member(j, "polygons");
  const json* mesh = member(j, "mesh");
  if (polys && mesh) site.fail(path, "has both 'polygons' and 'mesh'; give one of them");
  if (!polys && !mesh) site.fail(path, "needs 'polygons' (inline faces) or 'mesh' (a mesh file path)");
  if (polys) {
    o.mesh = read_polygons(site, *polys, path + ".polygons", budget);
  } else {
    o.mesh_path = read_string(site, *mesh, path + ".mesh");
    o.mesh = read_mesh_file(site, o.mesh_path, path + ".mesh", base_dir, o.mesh_file, budget);
  }
  apply_transform(o.mesh, o.transform);
  if (polys && o.transform.scale.x * o.transform.scale.y * o.transform.scale.z < 0)
    o.mesh = renumbered(o.mesh);  // reversed faces: points stored in drawing order again
  return o;
}

}  // namespace pv::scene_json
