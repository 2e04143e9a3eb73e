// What a scene calls for (docs/contract.md, Effects): the terms that can be non-zero,
// the light count, sidedness, shading frequency, passes, depth test, culling. No GL here.
#pragma once
#include <future>
#include <string>
#include <utility>
#include <vector>

#include "analysis/coincident_faces.hpp"
#include "scene/material.hpp"
#include "scene/scene.hpp"
#include "analysis/shadow_analysis.hpp"

namespace pv {

// True when some channel of a colour is above 0 (colours are never negative).
inline bool nonzero(const rgb& c) { return c.r > 0.0 || c.g > 0.0 || c.b > 0.0; }

struct SkippedEffect {
  std::string effect;  // "specular", "normals-overlay", ...
  std::string reason;  // why it cannot change the image
};

// What the orientation analysis says about one object's mesh; computed once
// per upload (the geometry does not change between frames).
struct MeshFacts {
  bool closed_consistent_outward = false;
  // Closed and consistently oriented with the normals pointing in (the full
  // analysis only: the quick one leaves it false).
  bool faces_inward = false;
  std::size_t boundary_edges = 0, inconsistent_edges = 0, non_manifold_edges = 0;
  std::size_t non_orientable_components = 0;
  std::size_t components = 0;
  bool single_convex_polygon = false;  // exactly one planar convex face: its triangles never overlap
  Bounds bounds;
  // Set by the quick analysis (analyze_geometry_quickly) where its proof fails:
  // why the mesh is not proven closed and outward (its edge counts are then unknown).
  std::string unproven;
};

struct GeometryFacts {
  std::vector<MeshFacts> meshes;        // one per scene object, in order
  CoincidentFaces coincident;           // coplanar overlapping faces (docs/contract.md, Visibility)
  std::size_t triangles = 0;            // drawn triangles over every object
  std::string not_analysed;             // when meshes is empty on purpose: why
  std::string coincident_not_analysed;  // when the coincident-faces check was left out: why
  SceneShadowFacts shadow;              // the shadow-pass proofs' facts (only when render.shadows is on)
};

// The coincident-faces pass encodes a priority per triangle in 32-bit float depth:
// exact and distinct below this many triangles.
inline constexpr std::size_t kMaxPriorityTriangles = std::size_t{1} << 22;
GeometryFacts analyze_geometry(const Scene& scene);
// analyze_geometry on a thread of its own, with the milliseconds it took: started
// as soon as a scene is loaded, it runs beside context creation, normals and
// upload. The scene must stay alive and unchanged until the future is read.
std::future<std::pair<GeometryFacts, double>> start_geometry_analysis(const Scene& scene);
// What one frame of a large scene needs, cheaply: each mesh's culling facts
// from the quick closed-surface proof (geometry/closed_surface.hpp) and its
// bounds; the coincident-faces check and the shadow facts are left out (the
// scene must not ask for shadows). Same threading and lifetime as above.
GeometryFacts analyze_geometry_quickly(const Scene& scene);
std::future<std::pair<GeometryFacts, double>> start_quick_geometry_analysis(const Scene& scene);

struct EffectSet {
  bool ambient = true, diffuse = true, specular = true;
  bool ungated_specular = false;
  // docs/contract.md, Light casters and shadows: each compiled in only where used.
  bool emission = false, scene_ambient = false, attenuation = false, spot = false, directional = false;
  int specular_model = 0;  // 0 Phong's R.V, 1 Blinn's N.H, 2 either (full shader)
  int light_count = 0;
  bool two_sided = false;
  ShadingFrequency shading = ShadingFrequency::Fragment;
  bool normals_overlay = false;
  int msaa_samples = 0;
  bool depth_test = true;
  std::string depth_reason;          // why the depth buffer is (not) used
  bool coincident_priority = false;  // simulate the first-listed-wins rule for coincident faces
  std::string coincident_reason;
  bool cull_back_faces = false;
  std::string cull_reason;  // why culling is (not) safe
  // docs/contract.md, Light casters and shadows: one decision per light when shadows are on.
  bool shadows = false;  // some light's shadow pass runs
  std::vector<ShadowPassDecision> shadow_passes;
  std::vector<std::string> needed;     // names of the effects simulated
  std::vector<SkippedEffect> skipped;  // names of the effects left out, with reasons
  // Objects drawn one-sided that are closed but face inward (MeshFacts::faces_inward): render warns.
  std::vector<std::string> inward_objects;
};

// The effects to simulate. terms are the UI's switches (all on by default).
// full_shader: every term compiled in, depth test on, no culling (the
// unspecialised reference). Without geometry facts, depth is tested and nothing is culled.
EffectSet analyze_effects(const Scene& scene, const PhongTerms& terms = {}, bool full_shader = false);

// The same, with the upload's geometry facts and the camera of this frame
// (aspect = width / height) deciding depth test and back-face culling.
EffectSet analyze_effects(const Scene& scene, const PhongTerms& terms, bool full_shader,
                          const GeometryFacts& geometry, const Camera& camera, double aspect);

// Emission, scene ambient, attenuation, spot, directional and Blinn: needed
// where some material or light uses them (all of them for the full shader).
// Reads e's specular decision, so it runs after the terms'.
void decide_lighting_effects(EffectSet& e, const Scene& scene, const PhongTerms& terms, bool full_shader);

// Shadow passes per light (docs/contract.md, Light casters and shadows): none when
// render.shadows is off; the full shader runs every light's; otherwise the proofs decide.
void decide_shadows(EffectSet& e, const Scene& scene, const GeometryFacts& geometry, const Camera& camera,
                    bool full_shader);

struct CullDecision {
  bool cull = false;
  std::string reason;
};
// Back faces may be culled only when that cannot change the image: one-sided
// lighting, every mesh closed, consistently oriented and outward, and the
// camera outside every mesh with the near plane's visible rectangle clear of
// its surface (a clipped front face would uncover back faces).
CullDecision decide_culling(const Scene& scene, const GeometryFacts& geometry, const Camera& camera,
                            double aspect);

// The largest distance from the eye to a point of the near plane inside the view.
double near_rectangle_reach(const Camera& camera, double aspect);

}  // namespace pv
