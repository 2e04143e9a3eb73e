// A bounding volume hierarchy over triangles, in double, for nearest-hit rays.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/ray.hpp"

namespace pv {

// Relative gap along a ray below which two hits are one coincident surface: far
// above double rounding of two triangulations of one plane, far below the 1e-5
// that docs/contract.md, Visibility asks the GPU to separate.
inline constexpr double kCoincidentRelative = 1e-9;

struct BvhTriangle {
  glm::dvec3 a, b, c;        // corners, in the polygon's winding
  std::uint32_t object = 0;  // index into scene.objects
  std::uint32_t face = 0;    // face of that object the triangle was cut from
};

// One face of one object: the face a shadow ray starts on, which never shadows itself.
struct FaceRef {
  std::uint32_t object = 0, face = 0;
};

struct BvhHit {
  std::size_t triangle = 0;  // index into TriangleBvh::triangles()
  double t = 0;              // distance along the unit ray
};

// Built once (median split on the widest centroid axis, <= 4 triangles a
// leaf); queries are const and may run on several threads at once.
class TriangleBvh {
 public:
  TriangleBvh() = default;
  explicit TriangleBvh(std::vector<BvhTriangle> triangles);

  // Nearest hit with t in [t_min, t_max]; hits within kCoincidentRelative * t
  // of each other go to the lower (object, face), so coincident surfaces follow
  // the contract's rule and the answer does not depend on traversal order.
  // skip: triangles of this face are ignored (a shadow ray's own face).
  std::optional<BvhHit> intersect(const Ray& ray, double t_min, double t_max,
                                  const FaceRef* skip = nullptr) const;

  const std::vector<BvhTriangle>& triangles() const { return tris_; }
  std::size_t node_count() const { return nodes_.size(); }

 private:
  struct Node {
    glm::dvec3 lo{0.0}, hi{0.0};
    std::uint32_t first = 0;  // leaf: first triangle; interior: left child (right = first + 1)
    std::uint32_t count = 0;  // triangles in a leaf; 0 for an interior node
  };
  void build(std::vector<glm::dvec3>& centroids);

  std::vector<BvhTriangle> tris_;
  std::vector<Node> nodes_;
};

// Ray/triangle intersection, both windings, watertight along shared edges:
// the ray is sheared onto +z and the 2D edge functions are evaluated in double
// (Woop, Benthin and Wald's formulation), so a ray through an edge shared by
// two triangles hits at least one of them. Returns t, or nothing.
std::optional<double> intersect_triangle(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b,
                                         const glm::dvec3& c, double t_min, double t_max);

}  // namespace pv
