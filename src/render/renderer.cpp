// The renderer carries out the frame's plan (analysis/frame_plan.hpp): lit
// geometry with the Phong variant the scene needs (depth test and back-face
// culling only where the effect analysis allows; the coincident-faces pass
// only where coplanar faces overlap), the shadow passes, then the overlays.
#include "render/renderer.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>

#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"
#include "lighting/phong.hpp"

namespace pv::shaders {
extern const std::string_view phong_glsl, lit_vert, lit_frag, shadow_map_glsl;
}

namespace pv {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

const gl::ProgramSource& lit_source() {
  static const gl::ProgramSource src{"lit",
                                     {shaders::phong_glsl, shaders::lit_vert},
                                     {shaders::phong_glsl, shaders::shadow_map_glsl, shaders::lit_frag}};
  return src;
}

void set_vec3(GLuint prog, const std::string& name, const glm::dvec3& v) {
  glUniform3f(glGetUniformLocation(prog, name.c_str()), float(v.x), float(v.y), float(v.z));
}

}  // namespace

gl::ShaderVariantKey lit_variant_key(const EffectSet& e, ViewMode view, bool normal_buffer, int priority,
                                     ShadowMapKind shadow_map, bool rgb32_positions) {
  auto b = [](bool v) { return std::string(v ? "1" : "0"); };
  return {{"PV_LIGHT_COUNT", std::to_string(e.light_count)},
          {"PV_AMBIENT", b(e.ambient)},
          {"PV_DIFFUSE", b(e.diffuse)},
          {"PV_SPECULAR", b(e.specular)},
          {"PV_UNGATED_SPECULAR", b(e.ungated_specular)},
          {"PV_TWO_SIDED", b(e.two_sided)},
          {"PV_EMISSION", b(e.emission)},
          {"PV_SCENE_AMBIENT", b(e.scene_ambient)},
          {"PV_ATTENUATION", b(e.attenuation)},
          {"PV_SPOT", b(e.spot)},
          {"PV_DIRECTIONAL", b(e.directional)},
          {"PV_SPECULAR_MODEL", std::to_string(e.specular_model)},
          {"PV_SHADING", std::to_string(static_cast<int>(e.shading))},
          {"PV_NORMAL_BUFFER", b(normal_buffer)},
          {"PV_PULL_RGB32", b(normal_buffer && rgb32_positions)},
          {"PV_VIEW", std::to_string(static_cast<int>(view))},
          {"PV_PRIORITY", std::to_string(priority)},
          {"PV_SHADOWS", b(e.shadows)},
          {"PV_SHADOW_MAP", std::to_string(static_cast<int>(shadow_map))}};
}

Renderer::Renderer(GlLoader loader) {
  if (!gl::load(reinterpret_cast<GLADloadfunc>(loader)))
    throw GlContextError("could not load GL 3.3 core entry points");
  gl_description_ = gl::describe_context();
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  driver_ = DriverProfile::for_renderer(renderer ? renderer : "");
  draw_chunk_ = driver_.draw_chunk;
  clip_control_ = gl::has_clip_control();
  glGetIntegerv(GL_SUBPIXEL_BITS, &subpixel_bits_);
}

Renderer::~Renderer() = default;

void Renderer::upload(const Scene& scene) { upload(scene, false); }

void Renderer::upload(const Scene& scene, bool handed_over) {
  for (DrawChunkTuner& t : chunk_tuners_) t = DrawChunkTuner{driver_.tuning};  // a new scene: timed afresh
  bounds_ = scene_bounds(scene);
  origin_ = bounds_.centre();  // double; every float position is relative to it
  scene_radius_ = bounds_.empty() ? 1.0 : std::max(bounds_.radius(), 1e-30);
  if (geometry_job_.valid()) geometry_job_.wait();  // it reads the previous geometry
  geometry_ = {};
  stats_.analysis_ms = stats_.analysis_wait_ms = 0;
  const std::size_t faces = scene_face_count(scene);
  analysis_ = plan_analysis(faces, scene.render.shadows, target_, driver_);
  if (started_kind_ == analysis_.kind) {
    geometry_job_ = std::move(started_job_);
  } else {
    if (started_job_.valid()) started_job_.wait();  // another kind than the plan's
    started_job_ = {};
    geometry_job_ = start_analysis(analysis_.kind, scene);
  }
  started_kind_.reset();
  if (analysis_.kind == GeometryAnalysisKind::None) geometry_.not_analysed = analysis_.reason;
  meshes_.clear();
  sent_for_one_frame_ = false;
  stats_.not_sent_back_faces = stats_.not_sent_no_centre = 0;
  meshes_.reserve(scene.objects.size());
  stats_.faces = stats_.triangles = 0;
  stats_.upload_in_frame = handed_over;
  UploadFacts facts;
  facts.handed_over = handed_over;
  facts.shading = scene.render.shading;
  facts.show_normals = scene.render.show_normals;
  facts.show_edges = scene.render.show_edges;
  facts.all_indexable = handed_over && std::all_of(scene.objects.begin(), scene.objects.end(),
                                                   [](auto& o) { return GpuMesh::can_index_cut(o.mesh); });
  upload_ = plan_upload(facts, driver_);
  consume_pending_ = upload_.consume;
  if (consume_pending_) {
    // Every object goes up indexed, a face of k corners as k - 2 triangles: known now.
    stats_.faces = faces;
    for (const SceneObject& o : scene.objects)
      stats_.triangles += o.mesh.face_indices.size() - 2 * o.mesh.face_count();
    stats_.normals_ms = stats_.upload_ms = stats_.undrawn_ms = 0;
    return;  // the draw uploads, once its plan has read what it needs of the meshes
  }
  UploadTimings t;
  const MeshUploadOptions options{upload_.index_polygons, upload_.rgb32_positions};
  for (const SceneObject& o : scene.objects) {
    meshes_.emplace_back(o.mesh, origin_, t, options);
    stats_.faces += meshes_.back().face_count();
    stats_.triangles += meshes_.back().triangle_count();
  }
  finish_upload(t);
}

void Renderer::upload_consuming(Scene& scene, const WindowMapping* frame) {
  consume_pending_ = false;
  UploadTimings t;
  stats_.triangles = 0;  // as counted in upload(), unless a polygon mesh went flat after all
  const MeshUploadOptions options{upload_.index_polygons, upload_.rgb32_positions};
  for (SceneObject& o : scene.objects) {
    meshes_.emplace_back(std::move(o.mesh), origin_, t, options, frame);
    const GpuMesh& m = meshes_.back();
    stats_.triangles += m.triangle_count() + m.not_sent().back_faces + m.not_sent().no_centre;
    stats_.not_sent_back_faces += m.not_sent().back_faces;
    stats_.not_sent_no_centre += m.not_sent().no_centre;
  }
  sent_for_one_frame_ = stats_.not_sent_back_faces + stats_.not_sent_no_centre > 0;
  finish_upload(t);
}

void Renderer::finish_upload(const UploadTimings& t) {
  const auto t0 = std::chrono::steady_clock::now();
  glFinish();
  stats_.normals_ms = t.normals_ms;
  stats_.undrawn_ms = t.undrawn_ms;
  stats_.upload_ms = t.upload_ms + ms_since(t0);
}

void Renderer::set_state(const EffectSet& e) {
  glDisable(GL_BLEND);
  if (e.depth_test) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(mapping_ == DepthMapping::Reversed ? GL_GREATER : GL_LESS);
  } else {
    glDisable(GL_DEPTH_TEST);
  }
  if (e.cull_back_faces) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
  } else {
    glDisable(GL_CULL_FACE);
  }
}

void Renderer::collect_analysis() {
  if (!geometry_job_.valid()) return;
  const auto t0 = std::chrono::steady_clock::now();
  auto [facts, ms] = geometry_job_.get();
  geometry_ = std::move(facts);
  stats_.analysis_ms = ms;
  stats_.analysis_wait_ms = ms_since(t0);
}

FrameFacts Renderer::frame_facts(const Scene& scene, const Camera& camera, int width, int height,
                                 const FrameOptions& opt, bool handed_over) const {
  FrameFacts f{.scene = scene,
               .camera = camera,
               .terms = opt.terms,
               .full_shader = opt.full_shader,
               .geometry = geometry_};
  f.analysis = analysis_;
  f.upload = upload_;
  f.origin = origin_;
  f.triangles = stats_.triangles;
  f.upload_pending = consume_pending_;
  f.all_indexed = std::all_of(meshes_.begin(), meshes_.end(), [](const GpuMesh& m) { return m.indexed(); });
  f.handed_over = handed_over;
  f.width = width;
  f.height = height;
  f.tile = opt.tile;
  f.clears = opt.clear;
  f.clip_control = clip_control_;
  f.subpixel_bits = subpixel_bits_;
  GLint sample_buffers = 0;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &sample_buffers);
  f.multisampled_context = sample_buffers > 0;
  const gl::BoundDepth bound = gl::bound_depth();
  f.depth = {.present = bound.present,
             .format = bound.format,
             .samples = bound.samples,
             .stencil_bits = bound.stencil_bits,
             .window = bound.framebuffer == 0};
  return f;
}

// Where the context can clip, the plan's mapping: [0, 1] for reversed depth, GL's default otherwise.
void Renderer::apply_depth_mapping() {
  mapping_ = plan_.depth.setup.mapping;
  if (clip_control_)
    glClipControl(GL_LOWER_LEFT,
                  mapping_ == DepthMapping::Reversed ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
}

bool Renderer::choose_draw_chunk() {
  const ChunkChoice& c = plan_.chunk;
  DrawChunkTuner& tuner = chunk_tuners_[stats_.effects.cull_back_faces ? 1 : 0];
  bool measure = false;
  if (c.policy == ChunkPolicy::Fixed) {
    draw_chunk_ = c.triangles;
  } else if (c.policy == ChunkPolicy::Kept) {
    draw_chunk_ = tuner.chosen();
  } else {
    // Counting only the triangles drawn in chunks (indexed, per fragment).
    std::size_t chunked = 0;
    for (const GpuMesh& m : meshes_)
      if (m.uses_normal_buffer(stats_.effects.shading)) chunked += m.triangle_count();
    const DrawChunkTuner::Plan chunk = tuner.next(chunked);
    draw_chunk_ = chunk.chunk;
    measure = chunk.measure;
  }
  stats_.draw_chunk = draw_chunk_;
  return measure;
}

void Renderer::draw(const Scene& scene, const Camera& camera, int width, int height,
                    const FrameOptions& opt) {
  draw(scene, camera, width, height, opt, nullptr);
}

void Renderer::draw_once(Scene&& scene, const Camera& camera, int width, int height,
                         const FrameOptions& opt) {
  upload(scene, true);
  draw(scene, camera, width, height, opt, &scene);
}

void Renderer::draw(const Scene& scene, const Camera& camera, int width, int height, const FrameOptions& opt,
                    Scene* handed_over) {
  // A tile keeps the whole image's viewport, shifted by whole pixels so the
  // tile's rectangle falls on the framebuffer (GL clips the rest): every
  // sample point and edge is the whole image's, bit for bit.
  const ImageTile& t = opt.tile;
  if (t.full_width > 0) glViewport(-t.x, -(t.full_height - t.y - height), t.full_width, t.full_height);
  else glViewport(0, 0, width, height);
  collect_analysis();
  const auto t_plan = std::chrono::steady_clock::now();
  plan_ =
      plan_frame(frame_facts(scene, camera, width, height, opt, handed_over != nullptr), target_, driver_);
  stats_.effects = plan_.effects;
  stats_.depth = plan_.depth;
  stats_.shadow_analysis_ms = geometry_.shadow.ms + (scene.render.shadows ? ms_since(t_plan) : 0.0);
  stats_.driver = driver_.name;
  stats_.plan = describe_plan(plan_);
  apply_depth_mapping();
  view_projection_ = plan_.view_projection;
  // The plan has read what it needs of the scene's meshes: they can go up and leave the CPU.
  if (consume_pending_) {
    if (!handed_over) throw std::logic_error("Renderer::draw: a consuming upload waits for draw_once");
    upload_consuming(*handed_over, plan_.leave_out ? &*plan_.leave_out : nullptr);
  } else if (sent_for_one_frame_) {
    throw std::logic_error("Renderer::draw: the meshes went up without what one frame does not draw");
  }
  if (handed_over && plan_.release_meshes) release_cpu_meshes(*handed_over);
  set_shadow_gains(scene, -1);
  set_state(stats_.effects);
  stats_.program_ms = stats_.jit_ms = 0;
  const int compiled_before = programs_.compile_count();
  if (meshes_.empty()) stats_.variant = gl::describe_key(lit_variant_key(stats_.effects, opt.view));
  for (const auto& m : meshes_) program_for(m, opt);  // compile (or fetch) every variant this frame uses
  const bool measure = choose_draw_chunk();
  if (programs_.compile_count() != compiled_before && plan_.warm_up) warm_up(scene, camera, opt);
  if (opt.clear) {
    // k / 255 for k = round(255 c): the driver's own float-to-unorm rounding
    // then cannot differ from the contract's round(255 c).
    auto level = [](double c) { return float(to_rgb8(c)) / 255.0f; };
    glClearColor(level(scene.background.r), level(scene.background.g), level(scene.background.b), 1.0f);
    glClearDepth(mapping_ == DepthMapping::Reversed ? 0.0 : 1.0);
    glClear(stats_.effects.depth_test ? GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT);
  }
  if (measure) glFinish();
  const auto t_lit = std::chrono::steady_clock::now();
  if (stats_.effects.coincident_priority) draw_coincident(scene, camera, opt, width, height);
  else draw_lit(scene, camera, opt);
  if (measure) {
    glFinish();
    chunk_tuners_[stats_.effects.cull_back_faces ? 1 : 0].record(ms_since(t_lit));
  }
  if (stats_.effects.shadows) draw_shadow_passes(scene, camera, opt);
  const OverlayFrame overlay{programs_, view_projection_, origin_, scene_radius_};
  if (stats_.effects.normals_overlay) {
    for (std::size_t i = 0; i < meshes_.size() && i < scene.objects.size(); ++i)
      meshes_[i].ensure_face_data(scene.objects[i].mesh);
    normals_overlay_.draw(overlay, meshes_, scene, camera);
  }
  if (scene.render.show_edges && !scene.objects.empty()) edges_overlay_.draw(overlay, scene, camera);
  glBindVertexArray(0);
  glUseProgram(0);
  PV_GL_CHECK("Renderer::draw");
}

GLuint Renderer::program_for(const GpuMesh& mesh, const FrameOptions& opt, int priority) {
  const EffectSet& e = stats_.effects;
  const gl::ShaderVariantKey key = lit_variant_key(e, opt.view, mesh.uses_normal_buffer(e.shading), priority,
                                                   map_pass_, mesh.pulls_rgb32_positions());
  if (&mesh == &meshes_.front() && priority == 0 && map_pass_ == ShadowMapKind::None)
    stats_.variant = gl::describe_key(key);
  const auto t0 = std::chrono::steady_clock::now();
  const GLuint prog = programs_.get(lit_source(), key);
  stats_.program_ms += ms_since(t0);
  stats_.programs_compiled = programs_.compile_count();
  return prog;
}

// Where the driver generates a program's code at its first draw
// (DriverProfile::warm_up), a one-triangle draw with the frame's state,
// cleared afterwards, moves that cost out of the frame and into jit_ms.
void Renderer::warm_up(const Scene& scene, const Camera& camera, const FrameOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  draw_lit(scene, camera, opt, 1);
  glFinish();
  stats_.jit_ms = ms_since(t0);
}

void Renderer::set_frame_uniforms(GLuint prog, const Scene& scene, const Camera& camera,
                                  const FrameOptions& opt) {
  glUseProgram(prog);
  glUniformMatrix4fv(glGetUniformLocation(prog, "u_view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection_));
  set_vec3(prog, "u_eye", camera.eye - origin_);
  glUniform1i(glGetUniformLocation(prog, "u_view_light"), opt.view_light);
  glUniform1i(glGetUniformLocation(prog, "u_face_normals"), 0);
  set_vec3(prog, "u_scene_ambient", scene.ambient);
  glUniform1i(glGetUniformLocation(prog, "u_blinn"), scene.render.specular_model == SpecularModel::Blinn);
  if (stats_.effects.shadows) {
    glUniform1f(glGetUniformLocation(prog, "u_base_gain"), base_gain_);
    if (!ambient_gain_.empty()) {
      glUniform1fv(glGetUniformLocation(prog, "u_ambient_gain"), GLsizei(ambient_gain_.size()),
                   ambient_gain_.data());
      glUniform1fv(glGetUniformLocation(prog, "u_direct_gain"), GLsizei(direct_gain_.size()),
                   direct_gain_.data());
    }
    if (map_pass_ != ShadowMapKind::None) shadow_maps_.use(prog, scene.render.shadow_map_pcf);
  }
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const std::string p = "u_lights[" + std::to_string(i) + "].";
    const PhongLight& l = scene.lights[i];
    set_vec3(prog, p + "position", l.position - origin_);
    set_vec3(prog, p + "ambient", l.ambient);
    set_vec3(prog, p + "diffuse", l.diffuse);
    set_vec3(prog, p + "specular", l.specular);
    glUniform1i(glGetUniformLocation(prog, (p + "type").c_str()), static_cast<int>(l.type));
    const double len = glm::length(l.direction);  // nonzero (validated); the shader takes it unit
    set_vec3(prog, p + "direction", len > 0.0 ? l.direction / len : glm::dvec3(0.0));
    glUniform1f(glGetUniformLocation(prog, (p + "cos_cutoff").c_str()),
                float(std::cos(glm::radians(l.cutoff_deg))));
    glUniform1f(glGetUniformLocation(prog, (p + "spot_exponent").c_str()), float(l.spot_exponent));
    set_vec3(prog, p + "attenuation", l.attenuation);
  }
}

// Coincident faces: depth alone, then only fragments tied with the nearest depth,
// the lowest (object, face) winning a depth test on priority; then the surfaces'
// depth comes back for the overlays.
void Renderer::draw_coincident(const Scene& scene, const Camera& camera, const FrameOptions& opt, int width,
                               int height) {
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  draw_lit(scene, camera, opt);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  const gl::BoundDepth bound = gl::bound_depth();
  coincident_pass_.capture_depth(bound, width, height);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDepthFunc(GL_LESS);
  draw_lit(scene, camera, opt, 0, 1);
  coincident_pass_.restore_depth();
  glDepthFunc(mapping_ == DepthMapping::Reversed ? GL_GREATER : GL_LESS);
}

void Renderer::draw_lit(const Scene& scene, const Camera& camera, const FrameOptions& opt,
                        std::size_t max_triangles, int priority) {
  GLuint current = 0;
  GLint priority_base = 0;
  for (std::size_t i = 0; i < meshes_.size() && i < scene.objects.size(); ++i) {
    const GLuint prog = program_for(meshes_[i], opt, priority);
    if (prog != current) {
      set_frame_uniforms(prog, scene, camera, opt);
      if (priority) coincident_pass_.use(prog, 3, camera, mapping_);  // units 1 and 2: the shadow maps
    }
    current = prog;
    if (priority) glUniform1i(glGetUniformLocation(prog, "u_priority_base"), priority_base);
    priority_base += static_cast<GLint>(meshes_[i].triangle_count());
    const PhongMaterial& m = scene.objects[i].material;
    set_vec3(prog, "u_material.ambient", m.ambient);
    set_vec3(prog, "u_material.diffuse", m.diffuse);
    set_vec3(prog, "u_material.specular", m.specular);
    glUniform1f(glGetUniformLocation(prog, "u_material.shininess"), float(m.shininess));
    set_vec3(prog, "u_material.emission", m.emission);
    meshes_[i].draw(scene.objects[i].mesh, stats_.effects.shading, draw_chunk_, max_triangles);
    if (max_triangles) return;  // the warm-up draws one triangle of the first mesh
  }
}

}  // namespace pv
