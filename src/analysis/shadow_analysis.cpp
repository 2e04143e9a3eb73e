// The shadow-pass proofs: one plane; a closed convex mesh with the light and the
// eye outside; bounding boxes that cannot put one object between another and the light.
#include "analysis/shadow_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "geometry/exact_weld.hpp"
#include "geometry/face_normals.hpp"

namespace pv {
namespace {

// Plane of every face (N, d = dot(N, centroid)); false when a face is degenerate.
bool face_planes(const PolygonMesh& mesh, std::vector<glm::dvec4>& planes) {
  const std::vector<FaceNormal> normals = face_normals(mesh);
  planes.resize(normals.size());
  for (std::size_t f = 0; f < normals.size(); ++f) {
    if (normals[f].degenerate) return false;
    glm::dvec3 c(0.0);
    const auto idx = mesh.face(f);
    for (auto i : idx) c += mesh.positions[i];
    c /= double(idx.size());
    planes[f] = glm::dvec4(normals[f].normal, glm::dot(normals[f].normal, c));
  }
  return true;
}

double plane_distance(const glm::dvec4& pl, const glm::dvec3& p) {
  return glm::dot(glm::dvec3(pl), p) - pl.w;
}

// Every vertex within tol of the plane.
bool on_plane(const PolygonMesh& mesh, const glm::dvec4& pl, double tol) {
  return std::all_of(mesh.positions.begin(), mesh.positions.end(),
                     [&](const glm::dvec3& p) { return std::abs(plane_distance(pl, p)) <= tol; });
}

// Locally convex at every edge: the faces on either side of an edge lie on or
// below each other's planes. For a closed, consistently outward surface of one
// component this makes it the boundary of a convex body (van Heijenoort's
// theorem on locally convex surfaces), so no segment from a face towards a
// light outside meets it again.
bool convex_at_every_edge(const PolygonMesh& mesh, const std::vector<glm::dvec4>& planes, double tol) {
  const VertexWeld id = weld_exact_positions(mesh.positions);   // one id per exact position
  std::unordered_map<std::uint64_t, std::uint32_t> first_face;  // undirected edge -> first face on it
  auto below = [&](std::uint32_t f, std::uint32_t g) {
    for (auto i : mesh.face(g))
      if (plane_distance(planes[f], mesh.positions[i]) > tol) return false;
    return true;
  };
  for (std::uint32_t f = 0; f < mesh.face_count(); ++f) {
    const auto idx = mesh.face(f);
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const std::uint32_t a = id[idx[k]], b = id[idx[(k + 1) % idx.size()]];
      if (a == b) continue;
      const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
      auto [it, inserted] = first_face.try_emplace(key, f);
      if (!inserted && it->second != f && !(below(f, it->second) && below(it->second, f))) return false;
    }
  }
  return true;
}

bool boxes_meet(const Bounds& a, const Bounds& b) {
  return !a.empty() && !b.empty() && a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y &&
         b.lo.y <= a.hi.y && a.lo.z <= b.hi.z && b.lo.z <= a.hi.z;
}

// A box holding every segment from a point of `receiver` to the light (point,
// spot), or every ray towards -direction as far as the scene reaches (directional).
Bounds light_hull(const Bounds& receiver, const PhongLight& l, const Bounds& scene) {
  Bounds h = receiver;
  if (l.type != LightType::Directional) {
    h.add(l.position);
    return h;
  }
  const glm::dvec3 back = -glm::normalize(l.direction) * (4.0 * scene.radius() + 1.0);
  h.add(receiver.lo + back);
  h.add(receiver.hi + back);
  return h;
}

// A spot light's cone misses the box's bounding sphere: nothing in it is lit directly.
bool outside_cone(const Bounds& b, const PhongLight& l) {
  if (l.type != LightType::Spot || b.empty()) return false;
  const glm::dvec3 to_c = b.centre() - l.position;
  const double dist = glm::length(to_c), r = b.radius();
  if (!(dist > r)) return false;
  const double off_axis =
      std::acos(std::clamp(glm::dot(to_c / dist, glm::normalize(l.direction)), -1.0, 1.0));
  const double cutoff = l.cutoff_deg * 3.14159265358979323846 / 180.0;
  return off_axis - std::asin(r / dist) > cutoff + 1e-9;
}

// dot(N, p) > d for some face plane (beyond the tolerance): p is outside the convex mesh.
bool outside_convex(const ShadowFacts& f, const glm::dvec3& p) {
  return std::any_of(f.planes.begin(), f.planes.end(),
                     [&](const glm::dvec4& pl) { return plane_distance(pl, p) > f.tolerance; });
}

std::string object_label(const Scene& s, std::size_t i) {
  return "object " + std::to_string(i) + " (" + s.objects[i].name + ")";
}

// Why object i cannot shadow itself under light l, or "" when it may.
std::string self_shadow_free(const SceneShadowFacts& facts, std::size_t i, const PhongLight& l,
                             const glm::dvec3& eye) {
  const ShadowFacts& f = facts.objects[i];
  if (f.planar) return "planar";
  if (!f.closed_convex) return "";
  const bool light_out = l.type == LightType::Directional || outside_convex(f, l.position);
  if (light_out && outside_convex(f, eye)) return "closed and convex with the light and the eye outside it";
  return "";
}

bool no_direct_light(const Scene& s, const PhongLight& l) {
  const auto zero = [](const rgb& c) { return !(c.r > 0.0 || c.g > 0.0 || c.b > 0.0); };
  return std::all_of(s.objects.begin(), s.objects.end(), [&](const SceneObject& o) {
    return zero(o.material.diffuse * l.diffuse) && zero(o.material.specular * l.specular);
  });
}

ShadowPassDecision decide_one(const Scene& s, const SceneShadowFacts& facts, const PhongLight& l,
                              const glm::dvec3& eye, const Bounds& scene_box) {
  if (no_direct_light(s, l)) return {false, "no diffuse or specular light to shadow"};
  if (facts.one_plane) return {false, "all faces lie in one plane"};
  const std::size_t n = s.objects.size();
  std::string self;
  for (std::size_t i = 0; i < n; ++i) {
    if (outside_cone(facts.objects[i].bounds, l)) continue;  // receives no direct light from it
    const std::string why = self_shadow_free(facts, i, l, eye);
    if (why.empty()) return {true, object_label(s, i) + " may shadow itself"};
    if (n == 1) self = object_label(s, i) + " is " + why;
    const Bounds hull = light_hull(facts.objects[i].bounds, l, scene_box);
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && boxes_meet(hull, facts.objects[j].bounds))
        return {true, object_label(s, j) + " may stand between " + object_label(s, i) + " and the light"};
  }
  if (n == 1) return {false, self};
  return {false,
          "no object shadows itself, and no object's box meets the space between another's and the light"};
}

}  // namespace

SceneShadowFacts analyze_shadow_geometry(const Scene& scene, const std::vector<bool>& closed_outward_single) {
  const auto t0 = std::chrono::steady_clock::now();
  SceneShadowFacts out;
  const Bounds all = scene_bounds(scene);
  const double tol = 1e-9 * std::max(all.radius(), 1e-300);
  std::vector<glm::dvec4> first_planes;
  bool one_plane = !scene.objects.empty();
  std::optional<glm::dvec4> common;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const PolygonMesh& mesh = scene.objects[i].mesh;
    ShadowFacts f;
    f.bounds = mesh_bounds(mesh);
    f.tolerance = tol;
    std::vector<glm::dvec4> planes;
    const bool ok = mesh.face_count() > 0 && face_planes(mesh, planes);
    f.planar = ok && on_plane(mesh, planes[0], tol);
    if (ok && !common) common = planes[0];
    one_plane = one_plane && ok && on_plane(mesh, *common, tol);
    if (ok && !f.planar && i < closed_outward_single.size() && closed_outward_single[i] &&
        convex_at_every_edge(mesh, planes, tol)) {
      f.closed_convex = true;
      f.planes = std::move(planes);
    }
    out.objects.push_back(std::move(f));
  }
  out.one_plane = one_plane;
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<ShadowPassDecision> decide_shadow_passes(const Scene& scene, const SceneShadowFacts& facts,
                                                     const glm::dvec3& eye) {
  std::vector<ShadowPassDecision> out;
  const Bounds box = scene_bounds(scene);
  for (const PhongLight& l : scene.lights) {
    if (facts.objects.size() != scene.objects.size()) out.push_back({true, "geometry not analysed"});
    else out.push_back(decide_one(scene, facts, l, eye, box));
  }
  return out;
}

void choose_shadow_methods(std::vector<ShadowPassDecision>& passes, ShadowMethod wanted,
                           std::size_t triangles, bool has_stencil) {
  const std::string count = std::to_string(triangles) + " triangles";
  const std::string limit = std::to_string(kAutoShadowMapTriangles);
  for (ShadowPassDecision& d : passes) {
    if (!d.simulate) continue;
    if (wanted == ShadowMethod::Exact && !has_stencil) {
      d = {false, "the framebuffer has no 8-bit stencil to count shadow volumes in"};
    } else if (wanted != ShadowMethod::Auto) {
      d.method = wanted;
      d.method_reason = "asked for";
    } else if (!has_stencil) {
      d.method = ShadowMethod::Map;
      d.method_reason = "auto: no 8-bit stencil for shadow volumes";
    } else if (triangles > kAutoShadowMapTriangles) {
      d.method = ShadowMethod::Map;
      d.method_reason = "auto: " + count + " > " + limit;
    } else {
      d.method = ShadowMethod::Exact;
      d.method_reason = "auto: " + count + " <= " + limit;
    }
  }
}

std::string describe_shadow_method(const ShadowPassDecision& d) {
  return std::string(shadow_method_name(d.method)) + " (" + d.method_reason + ")";
}

std::string describe_shadow_pass(const ShadowPassDecision& d) {
  return d.simulate ? "shadow pass: simulated (" + d.reason + ")" : "skipped: " + d.reason;
}

}  // namespace pv
