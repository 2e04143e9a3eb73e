// Which lights need a shadow pass (docs/contract.md, Light casters and
// shadows): a pass runs only for a light that can cast a shadow onto a face;
// cheap proofs that it cannot skip it. No GL here.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "scene/scene.hpp"

namespace pv {

// What one object's geometry allows, computed once per upload.
struct ShadowFacts {
  bool planar = false;             // every face in one plane: no segment leaving a face meets the others
  bool closed_convex = false;      // closed, consistently outward, one component, convex at every edge
  std::vector<glm::dvec4> planes;  // closed_convex: (N, d) of each face, dot(N, p) <= d inside
  Bounds bounds;
  double tolerance = 0;  // plane distances this small count as on the plane
};

struct SceneShadowFacts {
  std::vector<ShadowFacts> objects;  // one per scene object
  bool one_plane = false;            // all faces of all objects in one plane
  double ms = 0;                     // what computing these facts cost
};

// closed_outward_single: per object, the orientation analysis's "closed,
// consistently oriented, outward and one component" (the convexity test adds
// only the edge test to it).
SceneShadowFacts analyze_shadow_geometry(const Scene& scene, const std::vector<bool>& closed_outward_single);

struct ShadowPassDecision {
  ShadowPassDecision() = default;
  ShadowPassDecision(bool simulate_pass, std::string why) : simulate(simulate_pass), reason(std::move(why)) {}
  bool simulate = true;
  std::string reason;                         // why it runs or why it cannot change the image
  ShadowMethod method = ShadowMethod::Exact;  // Exact or Map, once choose_shadow_methods has run
  std::string method_reason;                  // "asked for", "auto: 120000 triangles > 20000", ...
};

// One decision per light, for the scene's lights, eye and geometry of this frame.
std::vector<ShadowPassDecision> decide_shadow_passes(const Scene& scene, const SceneShadowFacts& facts,
                                                     const glm::dvec3& eye);

// render.shadow_method "auto" picks shadow maps above this many drawn triangles:
// there stencil shadow volumes (a silhouette pass over every triangle) cost
// more than a map pass. Chosen by bench/gl_shadows.cpp's BM_ExactShadowCost.
inline constexpr std::size_t kAutoShadowMapTriangles = 20000;

// The method of each simulated pass: the scene's choice, or for "auto" by the
// drawn triangle count. has_stencil: the framebuffer has an 8-bit stencil, which
// shadow volumes count in; without it "exact" skips the pass and "auto" takes maps.
void choose_shadow_methods(std::vector<ShadowPassDecision>& passes, ShadowMethod wanted,
                           std::size_t triangles, bool has_stencil);

// --stats' wording of the method: "map (auto: 120000 triangles > 20000)".
std::string describe_shadow_method(const ShadowPassDecision& d);

// --stats' wording: "shadow pass: simulated" or "skipped: <reason>".
std::string describe_shadow_pass(const ShadowPassDecision& d);

}  // namespace pv
