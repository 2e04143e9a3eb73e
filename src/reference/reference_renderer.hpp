// The CPU reference renderer: one ray per pixel centre, the Phong contract in
// double. The oracle for the render tests and the accuracy report.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "lighting/phong.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace pv {

struct SurfaceHit {
  std::size_t object = 0;  // index into scene.objects
  std::size_t face = 0;    // face index within that object's mesh
  glm::dvec3 point{0.0};   // O, world space
  double t = 0;            // distance along the (unit) ray
};

// Nearest-hit ray casting against every polygon of a scene (drawn triangles).
class SceneRaycaster {
 public:
  explicit SceneRaycaster(const Scene& scene);
  ~SceneRaycaster();
  SceneRaycaster(SceneRaycaster&&) noexcept;
  SceneRaycaster& operator=(SceneRaycaster&&) noexcept;
  // Nearest hit with t in [t_min, t_max], or nothing.
  std::optional<SurfaceHit> intersect(const Ray& ray, double t_min = 0.0, double t_max = 1e300) const;
  // The same, ignoring face `face` of object `object` (a shadow ray leaving that face).
  std::optional<SurfaceHit> intersect_skipping(const Ray& ray, double t_min, double t_max, std::size_t object,
                                               std::size_t face) const;
  // The unit normal the contract uses for that face (zero if degenerate).
  const glm::dvec3& face_normal(std::size_t object, std::size_t face) const;
  // The global face id: faces of earlier objects, plus face.
  std::int64_t global_face_id(std::size_t object, std::size_t face) const;
  std::size_t triangle_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct ReferenceImage {
  int width = 0, height = 0;
  std::vector<glm::vec3> linear;      // unclamped I per pixel, row-major from the top
  std::vector<std::uint8_t> rgb8;     // 3 bytes per pixel
  std::vector<std::int64_t> face_id;  // global face id (object offset + face), -1 for background
};

struct ReferenceOptions {
  PhongTerms terms{};
  bool honour_near_far = true;  // clip hits outside [near, far] along the view axis like GL does
  int threads = 0;              // rows are shared among this many threads; 0: one per core
};

ReferenceImage render_reference(const Scene& scene, int width, int height, const ReferenceOptions& opt = {});

// The same with a raycaster already built for this scene's geometry (the
// bench renders one geometry under many materials without rebuilding it).
ReferenceImage render_reference(const Scene& scene, const SceneRaycaster& caster, int width, int height,
                                const ReferenceOptions& opt = {});

// The t range of a pixel ray whose hits lie within [near, far] of view depth
// (depth = t * dot(direction, forward)); everything when honour_near_far is off.
std::pair<double, double> view_depth_range(const Camera& cam, const Ray& ray, bool honour_near_far);

}  // namespace pv
