// The fast shadow method (docs/contract.md, Light casters and shadows): per
// shadowed light a depth-only map from the light, rendered just before that
// light's pass, which multiplies the light's direct terms by the map's vis
// (shaders/shadow_map.glsl). Point lights and wide spots get a cube map, spot
// lights a perspective map over their cone, directional lights an orthographic
// map fitted to the scene's bounds. Float depth, reversed where the context
// clips to [0, 1]; slope-scaled bias in the map, normal-offset bias at the lookup.
#pragma once
#include <array>
#include <functional>

#include <glm/mat4x4.hpp>

#include "gl/handles.hpp"
#include "gl/program_cache.hpp"
#include "scene/scene.hpp"

namespace pv {

// PV_SHADOW_MAP's values: the map a light's pass samples.
enum class ShadowMapKind { None = 0, Flat = 1, Cube = 2 };

// A perspective map's texels stretch without bound as its field of view nears
// 180 degrees: a point or spot light whose faces need a wider one takes a cube map.
inline constexpr double kMaxFlatFovDeg = 120;

// Directional: 2D. Point and spot: 2D where one perspective map within
// kMaxFlatFovDeg holds every face the light reaches (the spot's cone, or the
// bounding sphere of the scene seen from a light outside it), else a cube map.
ShadowMapKind shadow_map_kind(const PhongLight& light, const Bounds& bounds);

class ShadowMaps {
 public:
  // Renders light's map of size x size texels over bounds (world space) with
  // positions relative to origin; draw_geometry draws every triangle with its
  // position at attribute 0. Keeps the bound framebuffer and the viewport; leaves
  // depth test, culling, blending and colour writes to the caller to set again.
  void render(const PhongLight& light, const Bounds& bounds, const glm::dvec3& origin, int size,
              DepthMapping mapping, gl::ProgramCache& programs, const std::function<void()>& draw_geometry);
  // Binds the map to its texture unit (1: 2D, 2: cube) and sets the lookup's
  // uniforms on prog; pcf is the filter's width in texels (1, 3 or 5).
  void use(gl::Id prog, int pcf) const;
  ShadowMapKind kind() const { return kind_; }

 private:
  gl::Id ensure_texture(ShadowMapKind kind, int size);
  void render_face(gl::Id texture, int face, const glm::mat4& matrix, gl::Id prog,
                   const std::function<void()>& draw_geometry);

  gl::Texture flat_, cube_;
  int flat_size_ = 0, cube_size_ = 0;
  gl::Framebuffer fbo_;
  ShadowMapKind kind_ = ShadowMapKind::None;
  int size_ = 0;
  bool reversed_ = false, directional_ = false;
  std::array<glm::mat4, 6> matrices_{};  // light clip from origin-relative positions; [0] for 2D
  glm::vec2 texel_{0.0f};                // a texel's world size at light depth w: x + y * w
  glm::vec3 light_{0.0f}, towards_{0.0f};
};

}  // namespace pv
