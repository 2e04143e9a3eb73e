// Deriving the effects a scene needs from its materials, lights and settings.
#include "analysis/effects.hpp"

namespace pv {

// A term is needed when some object's material colour and some light's colour
// for that term are both non-zero in a common channel.
template <typename MaterialColour, typename LightColour>
static bool term_can_be_nonzero(const Scene& s, MaterialColour mc, LightColour lc) {
  for (const auto& o : s.objects)
    for (const auto& l : s.lights)
      if (nonzero(mc(o.material) * lc(l))) return true;
  return false;
}

static void decide(EffectSet& e, bool& flag, const char* name, bool switched_on, bool can_be_nonzero,
                   bool full_shader, const char* zero_reason) {
  if (full_shader) {
    flag = true;
  } else if (!switched_on) {
    flag = false;
    e.skipped.push_back({name, "switched off"});
  } else if (!can_be_nonzero) {
    flag = false;
    e.skipped.push_back({name, zero_reason});
  } else {
    flag = true;
  }
  if (flag) e.needed.push_back(name);
}

EffectSet analyze_effects(const Scene& s, const PhongTerms& terms, bool full_shader) {
  return analyze_effects(s, terms, full_shader, GeometryFacts{}, effective_camera(s), 1.0);
}

// The depth buffer is needed unless the only face drawn is one planar convex
// polygon (its triangles never overlap) and no overlay is drawn over it.
static void decide_depth(EffectSet& e, const Scene& s, const GeometryFacts& g, bool full_shader) {
  std::size_t faces = 0;
  bool convex = true;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    faces += s.objects[i].mesh.face_count();
    convex = convex && i < g.meshes.size() && g.meshes[i].single_convex_polygon;
  }
  e.depth_test = full_shader || faces > 1 || !convex || e.normals_overlay;
  if (e.depth_test) {
    e.depth_reason = full_shader ? "full shader" : "faces may overlap in view";
    e.needed.push_back("depth-test");
  } else {
    e.depth_reason = faces == 0 ? "nothing to draw" : "one planar convex polygon never overlaps itself";
    e.skipped.push_back({"depth-test", e.depth_reason});
  }
}

// Coincident faces need their own pass only where the analysis found coplanar overlaps.
static void decide_coincident(EffectSet& e, const Scene& s, const GeometryFacts& g) {
  if (!e.depth_test) e.coincident_reason = "no depth test";
  else if (!g.coincident_not_analysed.empty()) e.coincident_reason = g.coincident_not_analysed;
  else if (g.meshes.size() != s.objects.size())
    e.coincident_reason = g.not_analysed.empty() ? "no geometry analysed" : g.not_analysed;
  else if (!g.coincident.any()) e.coincident_reason = "no coplanar overlapping faces";
  else if (g.triangles >= kMaxPriorityTriangles)
    e.coincident_reason = std::to_string(g.triangles) + " triangles: too many for the priority encoding";
  else e.coincident_priority = true;
  if (!e.coincident_priority) {
    e.skipped.push_back({"coincident-faces", e.coincident_reason});
    return;
  }
  e.coincident_reason = std::to_string(g.coincident.pairs) + " coplanar overlapping triangle pairs (" +
                        describe_object_pairs(s, g.coincident) +
                        "): the object listed first wins, then the lower face";
  e.needed.push_back("coincident-faces");
}

EffectSet analyze_effects(const Scene& s, const PhongTerms& terms, bool full_shader,
                          const GeometryFacts& geometry, const Camera& camera, double aspect) {
  EffectSet e;
  e.light_count = static_cast<int>(s.lights.size());
  const bool any = !s.objects.empty() && !s.lights.empty();
  const char* why = any ? "every material or light colour for this term is 0" : "no objects or no lights";
  decide(e, e.ambient, "ambient", terms.ambient,
         term_can_be_nonzero(
             s, [](auto& m) { return m.ambient; }, [](auto& l) { return l.ambient; }),
         full_shader, why);
  decide(e, e.diffuse, "diffuse", terms.diffuse,
         term_can_be_nonzero(
             s, [](auto& m) { return m.diffuse; }, [](auto& l) { return l.diffuse; }),
         full_shader, why);
  decide(e, e.specular, "specular", terms.specular,
         term_can_be_nonzero(
             s, [](auto& m) { return m.specular; }, [](auto& l) { return l.specular; }),
         full_shader, why);
  e.ungated_specular = e.specular && terms.ungated_specular;
  decide_lighting_effects(e, s, terms, full_shader);
  decide_shadows(e, s, geometry, camera, full_shader);
  e.two_sided = s.render.two_sided;
  if (e.two_sided) e.needed.push_back("two-sided");
  else e.skipped.push_back({"two-sided", "one-sided lighting: back faces keep their own normal"});
  e.shading = s.render.shading;
  e.msaa_samples = s.render.msaa_samples > 1 ? s.render.msaa_samples : 0;
  e.needed.push_back(e.shading == ShadingFrequency::Fragment ? "per-fragment"
                     : e.shading == ShadingFrequency::Vertex ? "per-vertex"
                                                             : "per-face");
  if (e.msaa_samples) e.needed.push_back("msaa");
  else e.skipped.push_back({"msaa", "not asked for"});
  e.normals_overlay = s.render.show_normals && !s.objects.empty();
  if (e.normals_overlay) e.needed.push_back("normals-overlay");
  else e.skipped.push_back({"normals-overlay", "not shown"});
  decide_depth(e, s, geometry, full_shader);
  decide_coincident(e, s, geometry);
  const CullDecision c =
      full_shader ? CullDecision{false, "full shader"} : decide_culling(s, geometry, camera, aspect);
  e.cull_back_faces = c.cull;
  e.cull_reason = c.reason;
  if (!e.two_sided && geometry.meshes.size() == s.objects.size())
    for (std::size_t i = 0; i < s.objects.size(); ++i)
      if (geometry.meshes[i].faces_inward) e.inward_objects.push_back(s.objects[i].name);
  return e;
}

}  // namespace pv
