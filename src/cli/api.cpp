// What render, probe and normals compute (see api.hpp).
#include "cli/api.hpp"

#include <cstdint>
#include <cstring>

#include "base/input_error.hpp"
#include "cli/json_out.hpp"
#include "cli/normals_explain.hpp"
#include "geometry/face_normals.hpp"
#include "geometry/orientation.hpp"
#include "io/mesh_import.hpp"
#include "reference/probe.hpp"
#include "scene/scene_transform.hpp"

namespace pv {

// ---- Scenes given otherwise than as a file.

Scene mesh_memory_scene(PolygonMesh mesh, const std::string& name,
                        const std::vector<SceneOverride>& overrides) {
  Scene s = scene_of_mesh(std::move(mesh), name, "");
  if (overrides.empty()) return s;
  for (const auto& ov : overrides)
    if (ov.path.rfind("objects[0].polygons", 0) == 0 || ov.path.rfind("objects[0].mesh", 0) == 0 ||
        ov.path == "objects" || ov.path == "objects[0]")
      throw InputError("", ov.path, "the geometry of a mesh given as arrays cannot be set");
  // The overrides go through the scene-file path as for any scene
  // (apply_overrides), with a stand-in triangle in place of the mesh, which
  // the text need not hold; the mesh then takes the object's transform.
  PolygonMesh real = std::move(s.objects[0].mesh);
  s.objects[0].mesh = PolygonMesh{};
  const glm::dvec3 stand_in[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  s.objects[0].mesh.add_polygon(stand_in);
  Scene out = apply_overrides(s, overrides);
  out.objects[0].mesh = std::move(real);
  apply_transform(out.objects[0].mesh, out.objects[0].transform);
  return out;
}

// ---- render: one frame.

SingleFrameAnalysis start_single_frame_analysis(const Scene& scene, int width, int height,
                                                OffscreenBackend backend) {
  SingleFrameAnalysis a;
  a.target = one_frame_target(width, height, drawn_in_bands(width, height));
  a.kind =
      plan_analysis(scene_face_count(scene), scene.render.shadows, a.target, expected_driver(backend)).kind;
  a.job = start_analysis(a.kind, scene);
  return a;
}

void prepare_single_frame(OffscreenSession& session, SingleFrameAnalysis analysis) {
  Renderer& renderer = session.renderer();
  renderer.set_target(analysis.target);
  renderer.adopt_analysis(analysis.kind, std::move(analysis.job));
}

OffscreenImage render_single_frame(OffscreenSession& session, Scene&& scene) {
  const int w = session.width(), h = session.height();
  const FrameOptions opt = scene_frame_options(scene);
  if (!drawn_in_bands(w, h)) return session.render_once(std::move(scene), opt);  // as render_png decides
  const std::size_t row_bytes = std::size_t(w) * 3;
  std::vector<std::uint8_t> rgb8(row_bytes * std::size_t(h));
  OffscreenImage img = session.render_bands(
      scene, band_rows_for(w),
      [&](const std::uint8_t* band, int first_row, int rows) {
        std::memcpy(rgb8.data() + row_bytes * std::size_t(first_row), band, row_bytes * std::size_t(rows));
      },
      opt);
  img.rgb8 = std::move(rgb8);
  return img;
}

nlohmann::json render_stats_json(const OffscreenImage& img, const DriverProfile& profile,
                                 const CommandTimings& t) {
  const RenderStats& s = img.stats;
  nlohmann::json skipped = nlohmann::json::array();
  for (const auto& k : s.effects.skipped) skipped.push_back({{"effect", k.effect}, {"reason", k.reason}});
  // docs/contract.md, Light casters and shadows: each light's shadow pass, simulated or skipped.
  nlohmann::json shadow_passes = nlohmann::json::array();
  for (std::size_t i = 0; i < s.effects.shadow_passes.size(); ++i) {
    const ShadowPassDecision& d = s.effects.shadow_passes[i];
    nlohmann::json light{{"light", i}, {"simulated", d.simulate}, {"pass", describe_shadow_pass(d)}};
    if (d.simulate) light["method"] = describe_shadow_method(d);  // which method ran, and why
    shadow_passes.push_back(light);
  }
  // The frame's plan (analysis/frame_plan.hpp), and the driver profile it followed.
  nlohmann::json plan = nlohmann::json::object(), driver = nlohmann::json::object();
  for (const auto& [decision, why] : s.plan) plan[decision] = why;
  for (const auto& [field, value] : describe_profile(profile)) driver[field] = value;
  return {
      {"backend", img.backend},
      {"driver", driver},
      {"plan", plan},
      {"gl", img.gl_description},
      {"size", {img.width, img.height}},
      {"effects", s.effects.needed},
      {"skipped", skipped},
      {"variant", s.variant},
      {"lights", s.effects.light_count},
      {"depth_test", s.effects.depth_test},
      {"depth_reason", s.effects.depth_reason},
      {"cull_back_faces", s.effects.cull_back_faces},
      {"cull_reason", s.effects.cull_reason},
      {"coincident_faces", s.effects.coincident_priority},
      {"coincident_reason", s.effects.coincident_reason},
      {"shadow_passes", shadow_passes},
      // docs/contract.md, Visibility: the depth buffer, its mapping and what it resolves in world units.
      {"depth",
       {{"buffer", s.depth.buffer},
        {"format", s.depth.setup.format == DepthFormat::Float32 ? "float32" : "fixed24"},
        {"mapping", s.depth.setup.mapping == DepthMapping::Reversed ? "reversed" : "classic"},
        {"summary", depth_summary(s.depth)},
        {"note", s.depth.note},
        {"nearest", s.depth.nearest},
        {"farthest", s.depth.farthest},
        {"nearest_resolution", s.depth.nearest_resolution},
        {"farthest_resolution", s.depth.farthest_resolution},
        {"warnings", s.depth.warnings}}},
      {"faces", s.faces},
      {"triangles", s.triangles},
      {"programs_compiled", s.programs_compiled},
      // Triangles the frame draws nothing of whatever the rounding, left out of the upload.
      {"not_sent", {{"back_faces", s.not_sent_back_faces}, {"no_pixel_centre", s.not_sent_no_centre}}},
      // compile: glCompileShader + glLinkProgram; jit: llvmpipe's code generation,
      // which it defers to the first draw (a one-triangle warm-up draw, cleared);
      // first_frame: the frame itself up to glFinish. analysis (orientation, for the
      // culling proof) runs beside normals and upload; analysis_wait is what the frame waited.
      {"timings_ms",
       {{"load", t.load_ms},
        {"context", t.context_ms},
        {"normals", s.normals_ms},
        {"upload", s.upload_ms},
        {"not_sent", s.undrawn_ms},
        {"analysis", s.analysis_ms},
        {"analysis_wait", s.analysis_wait_ms},
        {"shadow_analysis", s.shadow_analysis_ms},
        {"compile", s.program_ms},
        {"jit", s.jit_ms},
        {"first_frame", img.draw_ms},
        {"readback", img.readback_ms},
        {"encode", t.encode_ms},
        {"total", t.total_ms}}},
  };
}

// ---- probe.

void check_probe_pixel(const std::string& text, int x, int y, int width, int height) {
  if (x < 0 || y < 0 || x >= width || y >= height)
    throw InputError(
        "", "--pixel",
        "(" + text + ") is outside the " + std::to_string(width) + "x" + std::to_string(height) + " image");
}

nlohmann::json probe_pixel_json(OffscreenSession& session, const Scene& scene, int x, int y) {
  const int width = session.width(), height = session.height();
  const SceneRaycaster raycaster(scene);
  PixelProbe p = probe_pixel(scene, raycaster, width, height, x, y);
  // The renderer as a new session's: frames of a scene it keeps, not one frame of a scene handed over.
  session.renderer().set_target(FrameTarget{});
  const OffscreenImage img = session.render(scene);
  const std::size_t i = (std::size_t(y) * width + x) * 3;
  p.rendered_rgb8 = std::array<std::uint8_t, 3>{img.rgb8[i], img.rgb8[i + 1], img.rgb8[i + 2]};
  nlohmann::json j = probe_json(scene, p);
  j["backend"] = img.backend;
  return j;
}

// ---- normals.

namespace {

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

}  // namespace

NormalsInput normals_input_file(const std::string& file) {
  if (!is_mesh_path(file)) return normals_input_scene(load_scene_file(file));
  NormalsInput in;
  in.mesh = load_mesh_file(file);
  in.parts.push_back({file, 0, in.mesh.face_count()});
  return in;
}

NormalsInput normals_input_scene(const Scene& scene) {
  NormalsInput in;
  for (const auto& obj : scene.objects) {
    in.parts.push_back({obj.name, in.mesh.face_count(), obj.mesh.face_count()});
    append(in.mesh, obj.mesh);
  }
  return in;
}

namespace {

// The orientation of faces first .. first + count - 1 on their own.
OrientationReport part_orientation(const PolygonMesh& mesh, std::size_t first, std::size_t count) {
  PolygonMesh part;
  std::vector<std::uint32_t> index(mesh.positions.size(), UINT32_MAX);  // the part's number of each vertex
  for (std::size_t f = first; f < first + count; ++f) {
    for (const std::uint32_t v : mesh.face(f)) {
      if (index[v] == UINT32_MAX) {
        index[v] = static_cast<std::uint32_t>(part.positions.size());
        part.positions.push_back(mesh.positions[v]);
      }
      part.face_indices.push_back(index[v]);
    }
    part.face_offsets.push_back(static_cast<std::uint32_t>(part.face_indices.size()));
  }
  return analyze_orientation(part);
}

void put_verdict(std::string& out, const OrientationReport& o) {
  out += std::string(",\"closed\":") + (orientation_closed(o) ? "true" : "false");
  out += std::string(",\"orientation\":\"") + orientation_verdict(o) + "\"";
}

}  // namespace

std::string normals_json_text(const NormalsInput& in) {
  const std::vector<FaceNormal> n = face_normals(in.mesh);
  const FaceClassification c = classify_faces(in.mesh, n);
  const OrientationReport o = analyze_orientation(in.mesh);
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
  put_verdict(out, o);
  out += ",\"objects\":[";
  for (std::size_t i = 0; i < in.parts.size(); ++i) {
    const auto& p = in.parts[i];
    // One object of the whole file is the file's report; others are analysed on their own.
    const OrientationReport po = p.first_face == 0 && p.faces == in.mesh.face_count()
                                     ? o
                                     : part_orientation(in.mesh, p.first_face, p.faces);
    out += i ? ",{" : "{";
    out += "\"name\":" + json_string(p.name) + ",\"first_face\":" + std::to_string(p.first_face) +
           ",\"faces\":" + std::to_string(p.faces);
    put_verdict(out, po);
    out += ",\"boundary_edges\":" + std::to_string(po.boundary_edges) +
           ",\"non_manifold_edges\":" + std::to_string(po.non_manifold_edges) + "}";
  }
  out += "]}\n";
  return out;
}

std::string normals_explain_json_text(const NormalsInput& in, std::optional<std::size_t> face) {
  std::vector<ExplainObject> objects;
  for (const auto& p : in.parts) objects.push_back({p.name, p.first_face});
  return normals_explain_json(in.mesh, objects, face);
}

// ---- The reference.

ReferenceImage scene_reference_image(const Scene& scene, int width, int height) {
  ReferenceOptions opt;
  opt.terms = scene_frame_options(scene).terms;
  return render_reference(scene, width, height, opt);
}

}  // namespace pv
