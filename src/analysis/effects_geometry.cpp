// The geometric half of the effect analysis: orientation facts per mesh,
// the back-face culling proof and the depth-test decision.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <numbers>
#include <stdexcept>

#include "geometry/closed_surface.hpp"
#include "geometry/face_cut.hpp"
#include "geometry/face_normals.hpp"
#include "geometry/orientation.hpp"
#include "analysis/effects.hpp"
#include "analysis/inside_mesh.hpp"

namespace pv {

static bool is_single_convex_polygon(const PolygonMesh& mesh) {
  if (mesh.face_count() != 1) return false;
  std::vector<glm::dvec3> pts;
  mesh.face_points(0, pts);
  const FaceNormal fn = polygon_normal(pts);
  if (fn.degenerate) return false;
  return polygon_non_planarity(pts, fn.normal) <= 1e-12 && polygon_is_convex(pts, fn.normal);
}

GeometryFacts analyze_geometry(const Scene& scene) {
  GeometryFacts g;
  // The coincident-faces check reads nothing the culling proof writes: it runs beside it.
  auto coincident =
      std::async(std::launch::async, [&scene, &g] { return find_coincident_faces(scene, &g.triangles); });
  g.meshes.reserve(scene.objects.size());
  for (const auto& o : scene.objects) {
    MeshFacts m;
    const OrientationReport r = analyze_orientation(o.mesh);
    m.closed_consistent_outward = r.closed_consistent_outward;
    m.faces_inward = std::string_view(orientation_verdict(r)) == "inward";
    m.boundary_edges = r.boundary_edges;
    m.inconsistent_edges = r.inconsistent_edges;
    m.non_manifold_edges = r.non_manifold_edges;
    m.non_orientable_components = r.non_orientable_components;
    m.components = r.components;
    m.single_convex_polygon = is_single_convex_polygon(o.mesh);
    // Closed as listed, but a face drawn short (a polygon folded over seen along
    // its normal loses a triangle) leaves a hole in the surface drawn.
    const std::size_t f = m.closed_consistent_outward ? first_face_drawn_short(o.mesh) : o.mesh.face_count();
    if (f < o.mesh.face_count()) {
      m.closed_consistent_outward = false;
      m.unproven =
          "has face " + std::to_string(f) +
          ", drawn as fewer triangles than its corners less two (it folds over seen along its normal, "
          "or repeats a corner): the surface drawn may have a hole";
    }
    m.bounds = mesh_bounds(o.mesh);
    g.meshes.push_back(m);
  }
  g.coincident = coincident.get();
  if (scene.render.shadows) {
    std::vector<bool> closed;
    for (const MeshFacts& m : g.meshes) closed.push_back(m.closed_consistent_outward && m.components == 1);
    g.shadow = analyze_shadow_geometry(scene, closed);
  }
  return g;
}

// From this many faces the quick proof takes two threads: below it one thread
// finishes within the time render's context creation takes on the other core,
// so a second thread would only take that core from it. Chosen with
// bench/analysis_time_main.cpp (pv_analysis_time's "quick proof", wall
// against process CPU) beside render --stats' context time.
constexpr std::size_t kQuickProofTwoThreadFaces = 2'000'000;

GeometryFacts analyze_geometry_quickly(const Scene& scene) {
  if (scene.render.shadows) throw std::logic_error("the quick analysis leaves out the shadow facts");
  GeometryFacts g;
  g.coincident_not_analysed = "not checked: finding coincident pairs among " +
                              std::to_string(scene_face_count(scene)) + " faces costs more than one frame";
  for (const auto& o : scene.objects) {
    MeshFacts m;
    const ClosedSurfaceProof p =
        prove_closed_outward(o.mesh, o.mesh.face_count() >= kQuickProofTwoThreadFaces);
    m.closed_consistent_outward = p.proven;
    m.components = p.components;
    if (!p.proven)
      m.unproven = "is not proven closed and outward by the quick check of large meshes: it " + p.why_not;
    m.bounds = mesh_bounds(o.mesh);
    g.meshes.push_back(std::move(m));
  }
  return g;
}

template <class Analysis>
static std::future<std::pair<GeometryFacts, double>> start_timed(const Scene& scene, Analysis analysis) {
  return std::async(std::launch::async, [&scene, analysis] {
    const auto t0 = std::chrono::steady_clock::now();
    GeometryFacts g = analysis(scene);
    return std::make_pair(
        std::move(g),
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  });
}

std::future<std::pair<GeometryFacts, double>> start_geometry_analysis(const Scene& scene) {
  return start_timed(scene, analyze_geometry);
}

std::future<std::pair<GeometryFacts, double>> start_quick_geometry_analysis(const Scene& scene) {
  return start_timed(scene, analyze_geometry_quickly);
}

double near_rectangle_reach(const Camera& camera, double aspect) {
  const double t = std::tan(camera.fov_y_deg * std::numbers::pi / 360.0);  // tan(fov_y / 2)
  return camera.near_plane * std::sqrt(1.0 + t * t * (1.0 + aspect * aspect));
}

static double distance_to_box(const glm::dvec3& p, const Bounds& b) {
  const glm::dvec3 d = glm::max(glm::max(b.lo - p, p - b.hi), glm::dvec3(0.0));
  return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

// Why the mesh stops culling, or "" when it allows it.
static std::string mesh_blocks_culling(const MeshFacts& m) {
  if (!m.unproven.empty()) return m.unproven;
  if (m.boundary_edges) return "is open (" + std::to_string(m.boundary_edges) + " boundary edges)";
  if (m.inconsistent_edges)
    return "is inconsistently oriented (" + std::to_string(m.inconsistent_edges) + " edges)";
  if (m.non_manifold_edges) return "has " + std::to_string(m.non_manifold_edges) + " non-manifold edges";
  if (!m.closed_consistent_outward) return "is closed but not oriented outward";
  return "";
}

// Why the camera stops culling for this mesh, or "". reach: the near plane's
// reach; the ball of that radius about the eye must miss the surface.
static std::string camera_blocks_culling(const PolygonMesh& mesh, const MeshFacts& m, const glm::dvec3& eye,
                                         double reach) {
  reach += 1e-6 * (glm::length(eye - m.bounds.centre()) + m.bounds.radius());  // float rounding of the upload
  if (distance_to_box(eye, m.bounds) > reach) return "";  // outside the box, near plane clear of it
  const PointMeshRelation r = relate_point_to_mesh(mesh, eye);
  if (!r.finite) return "has non-finite coordinates";
  if (std::abs(r.winding) >= 0.5) return "contains the camera";
  if (r.min_distance <= reach) return "is cut by the near plane";
  return "";
}

CullDecision decide_culling(const Scene& scene, const GeometryFacts& geometry, const Camera& camera,
                            double aspect) {
  if (scene.render.two_sided) return {false, "two-sided lighting shows back faces"};
  if (scene.objects.empty()) return {false, "nothing to draw"};
  if (geometry.meshes.size() != scene.objects.size())
    return {false, geometry.not_analysed.empty() ? "no geometry analysed" : geometry.not_analysed};
  const double reach = near_rectangle_reach(camera, aspect) * (1.0 + 1e-9);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    std::string why = mesh_blocks_culling(geometry.meshes[i]);
    if (why.empty())
      why = camera_blocks_culling(scene.objects[i].mesh, geometry.meshes[i], camera.eye, reach);
    if (!why.empty())
      return {false, "object " + std::to_string(i) + " (" + scene.objects[i].name + ") " + why};
  }
  return {true,
          "one-sided lighting, every mesh closed, consistently oriented and outward, camera outside every "
          "mesh: back "
          "faces are hidden by front faces"};
}

}  // namespace pv
