// phongview normals FILE [--json]: per-face flat normals, degenerate,
// non-planar and concave faces, orientation (docs/contract.md, Command line);
// --explain [--face K] walks the lecture's construction per face. A scene's
// objects are reported concatenated, faces numbered in object order.
#include <cstdio>
#include <string>

#include "cli/api.hpp"
#include "cli/cli_args.hpp"
#include "cli/commands.hpp"
#include "cli/usage.hpp"
#include "cli/normals_explain.hpp"
#include "geometry/face_normals.hpp"
#include "geometry/orientation.hpp"
#include "base/input_error.hpp"

namespace pv {
namespace {

void print_summary(const std::string& file, const std::vector<FaceNormal>& n, const FaceClassification& c,
                   const OrientationReport& o, const std::vector<NormalsInput::Part>& parts) {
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
  std::printf("  components  %zu (%zu non-orientable)\n", o.components, o.non_orientable_components);
  const std::string v = orientation_verdict(o);
  std::printf("  orientation %s: %s\n", v.c_str(),
              v == "outward"  ? "closed, consistently oriented, the normals point out"
              : v == "inward" ? "closed, consistently oriented, the normals point in (the mesh is inside out)"
              : v == "open"   ? "consistently oriented, not closed (boundary or non-manifold edges)"
                              : "some edge is used twice in one direction by its two faces");
}

}  // namespace

int run_normals(const Args& args) {
  const CliArgs cli(args, {"--face"}, {"--json", "--explain"});
  if (cli.help()) return print_command_usage("normals");
  const std::string file = cli.required_file("normals");
  const NormalsInput in = normals_input_file(file);
  const auto face = cli.value("--face");
  if (face && !cli.flag("--explain")) throw InputError("", "--face", "needs --explain");
  if (cli.flag("--explain")) {
    const std::optional<std::size_t> k =
        face ? std::optional<std::size_t>(parse_face_option(*face, in.mesh.face_count())) : std::nullopt;
    if (cli.flag("--json")) {
      const std::string out = normals_explain_json_text(in, k);
      std::fwrite(out.data(), 1, out.size(), stdout);
      return kExitOk;
    }
    std::vector<ExplainObject> objects;
    for (const auto& p : in.parts) objects.push_back({p.name, p.first_face});
    print_normals_explain(in.mesh, objects, k, false);
    return kExitOk;
  }
  if (cli.flag("--json")) {
    const std::string out = normals_json_text(in);
    std::fwrite(out.data(), 1, out.size(), stdout);
    return kExitOk;
  }
  const std::vector<FaceNormal> normals = face_normals(in.mesh);
  print_summary(file, normals, classify_faces(in.mesh, normals), analyze_orientation(in.mesh), in.parts);
  return kExitOk;
}

}  // namespace pv
