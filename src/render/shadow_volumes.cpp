// The shadow passes (docs/contract.md, Light casters and shadows). The base pass
// has drawn m_e, m_a*g_a, every ambient term and the lights without a pass; per
// shadowed light its direct terms are then added on exactly the depth the base
// pass left, either where no shadow volume encloses the point (the exact method:
// stencil shadow volumes, one closed volume per triangle, counted z-fail, depth
// tested and not written) or times the vis of the light's shadow map (the fast
// method, render/shadow_maps.cpp).
#include <algorithm>
#include <cmath>
#include <string_view>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl/gl.hpp"
#include "render/renderer.hpp"

namespace pv::shaders {
extern const std::string_view shadow_volume_vert, shadow_volume_geom, shadow_volume_frag;
}

namespace pv {
namespace {

const gl::ProgramSource& volume_source() {
  static const gl::ProgramSource src{"shadow_volume",
                                     {shaders::shadow_volume_vert},
                                     {shaders::shadow_volume_frag},
                                     {shaders::shadow_volume_geom}};
  return src;
}

void set_vec3(GLuint prog, const char* name, const glm::dvec3& v) {
  glUniform3f(glGetUniformLocation(prog, name), float(v.x), float(v.y), float(v.z));
}

}  // namespace

void Renderer::set_shadow_gains(const Scene& scene, int light) {
  const std::vector<ShadowPassDecision>& passes = stats_.effects.shadow_passes;
  const std::size_t n = scene.lights.size();
  base_gain_ = light < 0 ? 1.0f : 0.0f;
  ambient_gain_.assign(n, light < 0 ? 1.0f : 0.0f);
  direct_gain_.assign(n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    const bool has_pass = i < passes.size() && passes[i].simulate;
    direct_gain_[i] = light < 0 ? (has_pass ? 0.0f : 1.0f) : (int(i) == light ? 1.0f : 0.0f);
  }
}

void Renderer::render_shadow_map(const Scene& scene, const PhongLight& light) {
  shadow_maps_.render(light, bounds_, origin_, scene.render.shadow_map_size, mapping_, programs_, [&] {
    for (std::size_t i = 0; i < meshes_.size() && i < scene.objects.size(); ++i)
      meshes_[i].draw(scene.objects[i].mesh, ShadingFrequency::Fragment, draw_chunk_);
  });
}

void Renderer::count_shadow_volumes(const Scene& scene, const Camera& camera, const PhongLight& light) {
  // The cap moves behind its triangle by more than the depth buffer resolves at
  // eye distance d: 2^-24 relative under reverse-Z, step * d^2 (f-n)/(n f) classic
  // (docs/contract.md, Visibility), with a margin of 16.
  const double n = camera.near_plane, f = camera.far_plane;
  const bool reversed = mapping_ == DepthMapping::Reversed;
  const double len = glm::length(light.direction);
  auto use = [&](bool adjacency) {
    const GLuint prog = programs_.get(volume_source(), {{"PV_ADJACENCY", adjacency ? "1" : "0"}});
    glUseProgram(prog);
    glUniformMatrix4fv(glGetUniformLocation(prog, "u_view_projection"), 1, GL_FALSE,
                       glm::value_ptr(view_projection_));
    set_vec3(prog, "u_eye", camera.eye - origin_);
    set_vec3(prog, "u_light_position", light.position - origin_);
    set_vec3(prog, "u_light_direction", len > 0.0 ? light.direction / len : glm::dvec3(0, 0, -1));
    glUniform1i(glGetUniformLocation(prog, "u_directional"), light.type == LightType::Directional);
    glUniform1f(glGetUniformLocation(prog, "u_offset_rel"), reversed ? float(16.0 / 16777216.0) : 0.0f);
    glUniform1f(glGetUniformLocation(prog, "u_offset_sq"),
                reversed ? 0.0f : float(16.0 / 16777215.0 * (f - n) / (n * f)));
  };
  // +1 for a back face behind the surface, -1 for a front face behind it.
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDepthMask(GL_FALSE);
  glDepthFunc(reversed ? GL_GREATER : GL_LESS);
  glEnable(GL_DEPTH_CLAMP);  // the far caps at infinity land on the far plane instead of being clipped
  glDisable(GL_CULL_FACE);
  glStencilFunc(GL_ALWAYS, 0, 0xff);
  glStencilOpSeparate(GL_BACK, GL_KEEP, GL_INCR_WRAP, GL_KEEP);
  glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_DECR_WRAP, GL_KEEP);
  // Indexed meshes (triangles, or polygons cut into them) go with their edge neighbours (sides only over
  // silhouette and open edges); the others one closed volume per triangle.
  use(true);
  for (std::size_t i = 0; i < meshes_.size() && i < scene.objects.size(); ++i)
    meshes_[i].draw_with_adjacency();
  use(false);
  for (std::size_t i = 0; i < meshes_.size() && i < scene.objects.size(); ++i)
    if (!meshes_[i].indexed())
      meshes_[i].draw(scene.objects[i].mesh, ShadingFrequency::Fragment, draw_chunk_);
  glDisable(GL_DEPTH_CLAMP);
}

void Renderer::draw_shadow_passes(const Scene& scene, const Camera& camera, const FrameOptions& opt) {
  const std::vector<ShadowPassDecision>& passes = stats_.effects.shadow_passes;
  const GLenum depth_func = mapping_ == DepthMapping::Reversed ? GL_GREATER : GL_LESS;
  for (std::size_t i = 0; i < passes.size() && i < scene.lights.size(); ++i) {
    if (!passes[i].simulate) continue;
    if (opt.view == ViewMode::Shadow && int(i) != opt.view_light) continue;  // the view shows one light
    // 1. The light's map, or its volumes counted into the stencil.
    if (passes[i].method == ShadowMethod::Map) {
      render_shadow_map(scene, scene.lights[i]);
      map_pass_ = shadow_maps_.kind();
      glDisable(GL_STENCIL_TEST);
    } else {
      glEnable(GL_STENCIL_TEST);
      count_shadow_volumes(scene, camera, scene.lights[i]);
      glStencilFunc(GL_EQUAL, 0, 0xff);
      glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    }
    // 2. Add light i's direct terms where no volume encloses the surface, or times the map's vis.
    set_state(stats_.effects);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_EQUAL);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);  // both sums are of non-negative terms: clamp(a) + b clamps like a + b
    set_shadow_gains(scene, int(i));
    if (stats_.effects.coincident_priority) {
      // Coplanar overlapping faces would all pass GL_EQUAL and add the light once each.
      // The priority pass again, added: within a pixel the winner (lowest object, then
      // face) is drawn first, so every later fragment fails its priority depth test.
      glDepthMask(GL_TRUE);
      glClearDepth(1.0);
      glClear(GL_DEPTH_BUFFER_BIT);
      glDepthFunc(GL_LESS);
      draw_lit(scene, camera, opt, 0, 1);
      coincident_pass_.restore_depth();  // the surfaces' depth, for the next light and the overlays
    } else {
      draw_lit(scene, camera, opt);
    }
    map_pass_ = ShadowMapKind::None;
  }
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glDepthFunc(depth_func);
  set_shadow_gains(scene, -1);
}

}  // namespace pv
