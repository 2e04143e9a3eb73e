// Prints the lecture's normal construction per face, as text or one JSON object.
#include "cli/normals_explain.hpp"

#include <charconv>
#include <cstdio>

#include "cli/json_out.hpp"
#include "geometry/normal_explain.hpp"
#include "base/input_error.hpp"

namespace pv {
namespace {

void put_vec(std::string& out, const glm::dvec3& v) {
  out += '[';
  for (int k = 0; k < 3; ++k) {
    if (k) out += ',';
    put_json_number(out, v[k]);
  }
  out += ']';
}

void put_key(std::string& out, const char* key) {
  out += ",\"";
  out += key;
  out += "\":";
}

const std::string& object_of(const std::vector<ExplainObject>& objects, std::size_t f) {
  static const std::string none;
  const std::string* name = &none;
  for (const auto& o : objects)
    if (o.first_face <= f) name = &o.name;
  return *name;
}

void face_json(std::string& out, const PolygonMesh& mesh, std::size_t f, const std::string& object,
               const NormalExplanation& e) {
  const auto idx = mesh.face(f);
  out += "{\"face\":" + std::to_string(f) + ",\"object\":" + json_string(object) +
         ",\"points\":" + std::to_string(e.points);
  put_key(out, "triangle");
  if (e.points >= 3)
    out += "[" + std::to_string(idx[0]) + "," + std::to_string(idx[1]) + "," + std::to_string(idx[2]) + "]";
  else out += "null";
  const std::pair<const char*, const glm::dvec3*> vecs[] = {{"a", &e.a},
                                                            {"b", &e.b},
                                                            {"c", &e.c},
                                                            {"ba", &e.ba},
                                                            {"bc", &e.bc},
                                                            {"ba_x_bc", &e.ba_x_bc},
                                                            {"bc_x_ba", &e.bc_x_ba}};
  for (const auto& [key, v] : vecs) {
    put_key(out, key);
    put_vec(out, *v);
  }
  put_key(out, "determinant");  // per axis [p, q] with n = p - q
  out += '[';
  for (int k = 0; k < 3; ++k) {
    out += k ? ",[" : "[";
    put_json_number(out, e.p[k]);
    out += ',';
    put_json_number(out, e.q[k]);
    out += ']';
  }
  out += ']';
  put_key(out, "length");
  put_json_number(out, e.length);
  put_key(out, "unit");
  if (e.triangle_defined) put_vec(out, e.unit);
  else out += "null";
  put_key(out, "newell");
  if (e.newell_defined) put_vec(out, e.newell);
  else out += "null";
  const bool both = e.triangle_defined && e.newell_defined;
  put_key(out, "angle_rad");
  if (both) put_json_number(out, e.angle_rad);
  else out += "null";
  put_key(out, "agrees_with_winding");
  out += !both ? "null" : e.agrees_with_winding ? "true" : "false";
  put_key(out, "agreeing_order");
  out += !both ? "null" : e.agrees_with_winding ? "\"ba_x_bc\"" : "\"bc_x_ba\"";
  put_key(out, "non_planarity");
  put_json_number(out, e.non_planarity);
  put_key(out, "verdict");
  out += json_string(explain_verdict_name(e.verdict));
  put_key(out, "reason");
  out += json_string(e.reason) + "}";
}

void print_vec(const char* label, const glm::dvec3& v) {
  std::printf("%s(%.6g, %.6g, %.6g)", label, v.x + 0.0, v.y + 0.0, v.z + 0.0);
}

void face_text(const PolygonMesh& mesh, std::size_t f, const std::string& object,
               const NormalExplanation& e) {
  std::printf("face %zu (object %s, %zu points): %s\n", f, object.c_str(), e.points,
              explain_verdict_name(e.verdict));
  if (e.points >= 3) {
    const auto idx = mesh.face(f);
    std::printf("  triangle ABC: the first three vertices, %u %u %u\n", idx[0], idx[1], idx[2]);
    print_vec("  A = ", e.a);
    print_vec("  B = ", e.b);
    print_vec("  C = ", e.c);
    print_vec("\n  a = BA = A - B = ", e.ba);
    print_vec("\n  b = BC = C - B = ", e.bc);
    for (int k = 0; k < 3; ++k) std::printf("\n  %s", determinant_row(e, k).c_str());
    print_vec("\n  BA x BC = ", e.ba_x_bc);
    std::printf(", length %.6g", e.length);
    if (e.triangle_defined) print_vec(", unit ", e.unit);
    print_vec("\n  BC x BA = ", e.bc_x_ba);
    std::printf("\n");
  }
  if (e.newell_defined) {
    print_vec("  Newell's normal (what phongview uses) = ", e.newell);
    std::printf("\n");
  }
  if (e.triangle_defined && e.newell_defined)
    std::printf("  %s agrees with the winding; angle between BC x BA and Newell's: %.6g rad\n",
                e.agrees_with_winding ? "BA x BC" : "BC x BA", e.angle_rad);
  std::printf("  %s\n", e.reason);
}

}  // namespace

std::size_t parse_face_option(const std::string& text, std::size_t faces) {
  std::size_t k = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), k);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || k >= faces)
    throw InputError("", "--face",
                     "expects a face index in [0, " + std::to_string(faces) + "), got '" + text + "'");
  return k;
}

std::string normals_explain_json(const PolygonMesh& mesh, const std::vector<ExplainObject>& objects,
                                 std::optional<std::size_t> face) {
  const std::size_t lo = face ? *face : 0, hi = face ? *face + 1 : mesh.face_count();
  std::string out = "{\"faces\":" + std::to_string(mesh.face_count()) + ",\"explain\":[";
  std::vector<glm::dvec3> pts;
  for (std::size_t f = lo; f < hi; ++f) {
    mesh.face_points(f, pts);
    if (f != lo) out += ',';
    face_json(out, mesh, f, object_of(objects, f), explain_normal(pts));
  }
  return out + "]}\n";
}

void print_normals_explain(const PolygonMesh& mesh, const std::vector<ExplainObject>& objects,
                           std::optional<std::size_t> face, bool json) {
  if (json) {
    const std::string out = normals_explain_json(mesh, objects, face);
    std::fwrite(out.data(), 1, out.size(), stdout);
    return;
  }
  const std::size_t lo = face ? *face : 0, hi = face ? *face + 1 : mesh.face_count();
  std::vector<glm::dvec3> pts;
  for (std::size_t f = lo; f < hi; ++f) {
    mesh.face_points(f, pts);
    face_text(mesh, f, object_of(objects, f), explain_normal(pts));
  }
}

}  // namespace pv
