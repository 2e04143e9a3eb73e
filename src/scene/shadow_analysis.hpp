// Which lights need a shadow pass (docs/contract.md, Light casters and
// shadows): a pass runs only for a light that can cast a shadow onto a face;
// cheap proofs that it cannot skip it. No GL here.
#pragma once
#include <string>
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
  bool simulate = true;
  std::string reason;  // why it runs or why it cannot change the image
};

// One decision per light, for the scene's lights, eye and geometry of this frame.
std::vector<ShadowPassDecision> decide_shadow_passes(const Scene& scene, const SceneShadowFacts& facts,
                                                     const glm::dvec3& eye);

// --stats' wording: "shadow pass: simulated" or "skipped: <reason>".
std::string describe_shadow_pass(const ShadowPassDecision& d);

}  // namespace pv
