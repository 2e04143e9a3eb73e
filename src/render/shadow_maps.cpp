// Shadow maps (render/shadow_maps.hpp): the light's view and projection, the
// depth-only render with slope-scaled bias, and the lookup's uniforms.
#include "render/shadow_maps.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>

#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"

namespace pv::shaders {
extern const std::string_view shadow_map_vert, shadow_map_frag;
}

namespace pv {
namespace {

// glPolygonOffset's factor (times the depth slope of a map texel) and units: the
// slope-scaled part of the bias. Small, so the shadow moves off its caster by well
// under a texel; the normal offset at the lookup (shaders/shadow_map.glsl) does the rest.
constexpr float kSlopeFactor = 0.5f, kSlopeUnits = 2.0f;

const gl::ProgramSource& depth_source() {
  static const gl::ProgramSource src{"shadow_map", {shaders::shadow_map_vert}, {shaders::shadow_map_frag}};
  return src;
}

glm::dvec3 unit_direction(const PhongLight& l) {
  const double len = glm::length(l.direction);
  return len > 0.0 ? l.direction / len : glm::dvec3(0, 0, -1);
}

// Any up vector not parallel to the view direction d.
glm::dvec3 up_for(const glm::dvec3& d) {
  return std::abs(d.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
}

std::array<glm::dvec3, 8> corners(const Bounds& b) {
  std::array<glm::dvec3, 8> c;
  for (int i = 0; i < 8; ++i)
    c[i] = {i & 1 ? b.hi.x : b.lo.x, i & 2 ? b.hi.y : b.lo.y, i & 4 ? b.hi.z : b.lo.z};
  return c;
}

// A perspective camera at the light reaching every corner of the bounds; with
// float depth reversed, a near plane 1e-5 of the far one still resolves depth
// to float precision (docs/contract.md, Visibility).
Camera light_camera(const PhongLight& light, const Bounds& b, const glm::dvec3& dir, double fov_deg,
                    DepthMapping mapping) {
  double far = 0;
  for (const glm::dvec3& c : corners(b)) far = std::max(far, glm::length(c - light.position));
  far = std::max(far * 1.01, 1e-6);
  Camera cam;
  cam.eye = light.position;
  cam.target = light.position + dir;
  cam.up = up_for(dir);
  cam.fov_y_deg = fov_deg;
  cam.far_plane = far;
  cam.near_plane = far * (mapping == DepthMapping::Reversed ? 1e-5 : 1e-3);
  return cam;
}

// Orthographic along the light over the bounds as the light sees them.
glm::dmat4 directional_matrix(const Bounds& b, const glm::dvec3& origin, const glm::dvec3& dir,
                              DepthMapping mapping, glm::dvec2& half_extent) {
  const double r = std::max(b.radius(), 1e-9);
  const glm::dvec3 c = b.centre() - origin;
  const glm::dmat4 view = glm::lookAtRH(c - dir * (2.0 * r), c, up_for(dir));
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const glm::dvec3& p : corners(b)) {
    const glm::dvec3 v = glm::dvec3(view * glm::dvec4(p - origin, 1.0));
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  const double pad = 1e-3 * r;  // keeps faces on the bounds off the map's edges and depth limits
  lo -= pad;
  hi += pad;
  half_extent = {0.5 * (hi.x - lo.x), 0.5 * (hi.y - lo.y)};
  // Eye-space z runs from -near (hi.z) to -far (lo.z).
  glm::dmat4 p = mapping == DepthMapping::Reversed ? glm::orthoRH_ZO(lo.x, hi.x, lo.y, hi.y, -hi.z, -lo.z)
                                                   : glm::orthoRH_NO(lo.x, hi.x, lo.y, hi.y, -hi.z, -lo.z);
  if (mapping == DepthMapping::Reversed) {  // 1 at the near plane, 0 at the far one
    p[2][2] = -p[2][2];
    p[3][2] = 1.0 - p[3][2];
  }
  return p * view;
}

struct FlatView {
  glm::dvec3 dir;
  double fov_deg;
};

// The narrower of the perspectives that hold every face a point or spot light
// reaches, if one is within kMaxFlatFovDeg (with a margin for the texels at its rim).
std::optional<FlatView> flat_perspective(const PhongLight& light, const Bounds& b) {
  std::optional<FlatView> best;
  if (light.type == LightType::Spot) best = FlatView{unit_direction(light), 2.0 * light.cutoff_deg + 2.0};
  const glm::dvec3 to_centre = b.centre() - light.position;
  const double d = glm::length(to_centre), r = b.radius();
  if (d > 1.01 * r && d > 0.0) {
    const double fov = 2.0 * glm::degrees(std::asin(r / d)) * 1.02;
    if (!best || fov < best->fov_deg) best = FlatView{to_centre / d, fov};
  }
  if (best && best->fov_deg > kMaxFlatFovDeg) best.reset();
  return best;
}

void set_vec3(gl::Id prog, const char* name, const glm::vec3& v) {
  glUniform3f(glGetUniformLocation(prog, name), v.x, v.y, v.z);
}

}  // namespace

ShadowMapKind shadow_map_kind(const PhongLight& light, const Bounds& bounds) {
  return light.type == LightType::Directional || flat_perspective(light, bounds) ? ShadowMapKind::Flat
                                                                                 : ShadowMapKind::Cube;
}

gl::Id ShadowMaps::ensure_texture(ShadowMapKind kind, int size) {
  const bool cube = kind == ShadowMapKind::Cube;
  gl::Texture& tex = cube ? cube_ : flat_;
  int& have = cube ? cube_size_ : flat_size_;
  const GLenum target = cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
  if (tex && have == size) return tex.get();
  GLuint id = 0;
  glGenTextures(1, &id);
  tex = gl::Texture(id);
  have = size;
  glBindTexture(target, id);
  for (int face = 0; face < (cube ? 6 : 1); ++face)
    glTexImage2D(cube ? GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face) : GL_TEXTURE_2D, 0,
                 GL_DEPTH_COMPONENT32F, size, size, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // hard comparisons; PCF filters in the shader
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, 0);
  glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(target, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glTexParameteri(target, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glBindTexture(target, 0);
  return id;
}

void ShadowMaps::render_face(gl::Id texture, int face, const glm::mat4& matrix, gl::Id prog,
                             const std::function<void()>& draw_geometry) {
  const GLenum target =
      kind_ == ShadowMapKind::Cube ? GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face) : GL_TEXTURE_2D;
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, target, texture, 0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glUniformMatrix4fv(glGetUniformLocation(prog, "u_light_matrix"), 1, GL_FALSE, glm::value_ptr(matrix));
  draw_geometry();
}

void ShadowMaps::render(const PhongLight& light, const Bounds& bounds, const glm::dvec3& origin, int size,
                        DepthMapping mapping, gl::ProgramCache& programs,
                        const std::function<void()>& draw_geometry) {
  const std::optional<FlatView> flat = flat_perspective(light, bounds);
  kind_ = shadow_map_kind(light, bounds);
  size_ = size;
  reversed_ = mapping == DepthMapping::Reversed;
  directional_ = light.type == LightType::Directional;
  const glm::dvec3 dir = unit_direction(light);
  light_ = glm::vec3(light.position - origin);
  towards_ = glm::vec3(-dir);
  int faces = 1;
  if (directional_) {
    glm::dvec2 half;
    matrices_[0] = glm::mat4(directional_matrix(bounds, origin, dir, mapping, half));
    texel_ = {float(2.0 * std::max(half.x, half.y) / size), 0.0f};
  } else if (flat) {
    const double fov = flat->fov_deg;
    const Camera cam = light_camera(light, bounds, flat->dir, fov, mapping);
    matrices_[0] = glm::mat4(projection_matrix(cam, 1.0, mapping) * view_matrix(cam, origin));
    texel_ = {0.0f, float(2.0 * std::tan(glm::radians(fov) * 0.5) / size)};
  } else {
    // GL's cube faces +X, -X, +Y, -Y, +Z, -Z with the up vectors their (s, t) run along.
    static const glm::dvec3 kAxes[6][2] = {{{1, 0, 0}, {0, -1, 0}}, {{-1, 0, 0}, {0, -1, 0}},
                                           {{0, 1, 0}, {0, 0, 1}},  {{0, -1, 0}, {0, 0, -1}},
                                           {{0, 0, 1}, {0, -1, 0}}, {{0, 0, -1}, {0, -1, 0}}};
    for (int f = 0; f < 6; ++f) {
      Camera cam = light_camera(light, bounds, kAxes[f][0], 90.0, mapping);
      cam.up = kAxes[f][1];
      matrices_[f] = glm::mat4(projection_matrix(cam, 1.0, mapping) * view_matrix(cam, origin));
    }
    texel_ = {0.0f, 2.0f / float(size)};
    faces = 6;
  }
  const gl::Id texture = ensure_texture(kind_, size);
  const GLenum target = kind_ == ShadowMapKind::Cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
  glBindTexture(target, texture);
  // Lit where the point is at least as near the light as the map's surface.
  glTexParameteri(target, GL_TEXTURE_COMPARE_FUNC, reversed_ ? GL_GEQUAL : GL_LEQUAL);
  glBindTexture(target, 0);

  const gl::FramebufferBindingScope keep;
  if (!fbo_) fbo_ = gl::make_framebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  glViewport(0, 0, size, size);
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);  // open meshes and single polygons cast from either side
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDepthFunc(reversed_ ? GL_GREATER : GL_LESS);
  glClearDepth(reversed_ ? 0.0 : 1.0);
  const float away = reversed_ ? -1.0f : 1.0f;  // the offset moves stored depth away from the light
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(away * kSlopeFactor, away * kSlopeUnits);
  const gl::Id prog = programs.get(depth_source(), {});
  glUseProgram(prog);
  for (int f = 0; f < faces; ++f) render_face(texture, f, matrices_[f], prog, draw_geometry);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, 0, 0);
  PV_GL_CHECK("ShadowMaps::render");
}

void ShadowMaps::use(gl::Id prog, int pcf) const {
  const bool cube = kind_ == ShadowMapKind::Cube;
  const int unit = cube ? 2 : 1;
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glBindTexture(cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D, cube ? cube_.get() : flat_.get());
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(glGetUniformLocation(prog, cube ? "u_shadow_cube" : "u_shadow_map"), unit);
  glUniformMatrix4fv(glGetUniformLocation(prog, "u_map_matrix"), cube ? 6 : 1, GL_FALSE,
                     glm::value_ptr(matrices_[0]));
  glUniform2f(glGetUniformLocation(prog, "u_map_texel"), texel_.x, texel_.y);
  glUniform1f(glGetUniformLocation(prog, "u_map_size"), float(size_));
  glUniform1i(glGetUniformLocation(prog, "u_pcf_radius"), (pcf - 1) / 2);
  glUniform1i(glGetUniformLocation(prog, "u_map_reversed"), reversed_);
  glUniform1i(glGetUniformLocation(prog, "u_map_directional"), directional_);
  set_vec3(prog, "u_map_light", light_);
  set_vec3(prog, "u_map_towards", towards_);
}

}  // namespace pv
