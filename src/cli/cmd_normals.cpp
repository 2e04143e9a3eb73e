// phongview normals FILE [--json]: per-face flat normals, degenerate,
// non-planar and concave faces, orientation (docs/contract.md, Command line);
// --explain [--face K] walks the lecture's construction per face. A scene's
// objects are reported concatenated, faces numbered in object order.
#include <cstdio>
#include <string>

#include "cli/cli_args.hpp"
#include "cli/commands.hpp"
#include "cli/json_out.hpp"
#include "cli/usage.hpp"
#include "cli/normals_explain.hpp"
#include "geometry/face_normals.hpp"
#include "geometry/orientation.hpp"
#include "base/input_error.hpp"
#include "io/mesh_import.hpp"
#include "io/scene_json.hpp"

namespace pv {
namespace {

struct Part {
  std::string name;
  std::size_t first_face = 0, faces = 0;
};

void append(PolygonMesh& all, const PolygonMesh& m) {
  const auto base = static_cast<std::uint32_t>(all.positions.size());
  all.positions.insert(all.positions.end(), m.positions.begin(), m.positions.end());
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    for (const auto i : m.face(f)) all.face_indices.push_back(i + base);
    all.face_offsets.push_back(static_cast<std::uint32_t>(all.face_indices.size()));
  }
}

void put_list(std::string& out, const char* key, const std::vector<std::uint32_t>& v) {
  out += ",\"";
  out += key;
  out += "\":[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ',';
    out += std::to_string(v[i]);
  }
  out += ']';
}

void print_json(const std::vector<FaceNormal>& n, const FaceClassification& c, const OrientationReport& o,
                const std::vector<Part>& parts) {
  std::string out = "{\"faces\":" + std::to_string(n.size()) + ",\"normals\":[";
  out.reserve(n.size() * 60 + 256);
  for (std::size_t f = 0; f < n.size(); ++f) {
    out += f ? ",[" : "[";
    for (int k = 0; k < 3; ++k) {
      if (k) out += ',';
      put_json_number(out, n[f].normal[k]);
    }
    out += ']';
  }
  out += ']';
  put_list(out, "degenerate", c.degenerate);
  put_list(out, "non_planar", c.non_planar);
  put_list(out, "concave", c.concave);
  out += ",\"inconsistent_edges\":" + std::to_string(o.inconsistent_edges);
  out += ",\"components\":" + std::to_string(o.components);
  out += ",\"boundary_edges\":" + std::to_string(o.boundary_edges);
  out += ",\"non_manifold_edges\":" + std::to_string(o.non_manifold_edges);
  out += ",\"non_orientable_components\":" + std::to_string(o.non_orientable_components);
  out += ",\"objects\":[";
  for (std::size_t i = 0; i < parts.size(); ++i) {
    out += i ? ",{" : "{";
    out += "\"name\":" + json_string(parts[i].name) +
           ",\"first_face\":" + std::to_string(parts[i].first_face) +
           ",\"faces\":" + std::to_string(parts[i].faces) + "}";
  }
  out += "]}\n";
  std::fwrite(out.data(), 1, out.size(), stdout);
}

void print_summary(const std::string& file, const std::vector<FaceNormal>& n, const FaceClassification& c,
                   const OrientationReport& o, const std::vector<Part>& parts) {
  std::printf("%s: %zu faces in %zu object(s), flat normals by %s\n", file.c_str(), n.size(), parts.size(),
              normal_method_name(NormalMethod::NewellDouble));
  auto list = [](const char* what, const std::vector<std::uint32_t>& v) {
    std::printf("  %-11s %zu", what, v.size());
    for (std::size_t i = 0; i < v.size() && i < 10; ++i) std::printf("%s%u", i ? ", " : " (faces ", v[i]);
    std::printf("%s\n", v.empty() ? "" : v.size() > 10 ? ", ...)" : ")");
  };
  list("degenerate", c.degenerate);
  list("non-planar", c.non_planar);
  list("concave", c.concave);
  std::printf("  edges       %zu: %zu inconsistent, %zu boundary, %zu non-manifold\n", o.edges,
              o.inconsistent_edges, o.boundary_edges, o.non_manifold_edges);
  std::printf("  components  %zu (%zu non-orientable); %s\n", o.components, o.non_orientable_components,
              o.closed_consistent_outward ? "closed, consistently oriented, outward"
              : o.closed_and_consistent   ? "closed and consistently oriented, inward"
                                          : "not closed and consistently oriented");
}

}  // namespace

int run_normals(const Args& args) {
  const CliArgs cli(args, {"--face"}, {"--json", "--explain"});
  if (cli.help()) return print_command_usage("normals");
  const std::string file = cli.required_file("normals");
  PolygonMesh mesh;
  std::vector<Part> parts;
  if (is_mesh_path(file)) {
    mesh = load_mesh_file(file);
    parts.push_back({file, 0, mesh.face_count()});
  } else {
    const Scene scene = load_scene_file(file);
    for (const auto& obj : scene.objects) {
      parts.push_back({obj.name, mesh.face_count(), obj.mesh.face_count()});
      append(mesh, obj.mesh);
    }
  }
  const auto face = cli.value("--face");
  if (face && !cli.flag("--explain")) throw InputError("", "--face", "needs --explain");
  if (cli.flag("--explain")) {
    std::vector<ExplainObject> objects;
    for (const auto& p : parts) objects.push_back({p.name, p.first_face});
    const std::optional<std::size_t> k =
        face ? std::optional<std::size_t>(parse_face_option(*face, mesh.face_count())) : std::nullopt;
    print_normals_explain(mesh, objects, k, cli.flag("--json"));
    return kExitOk;
  }
  const std::vector<FaceNormal> normals = face_normals(mesh);
  const FaceClassification cls = classify_faces(mesh, normals);
  const OrientationReport orient = analyze_orientation(mesh);
  if (cli.flag("--json")) print_json(normals, cls, orient, parts);
  else print_summary(file, normals, cls, orient, parts);
  return kExitOk;
}

}  // namespace pv
