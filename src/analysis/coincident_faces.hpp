// Finding exactly coincident surfaces: coplanar faces whose interiors overlap.
// Where there are none, the depth test alone decides visibility; where there are,
// the renderer simulates the tie-break of docs/contract.md, Visibility. No GL here.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "scene/scene.hpp"

namespace pv {

struct FaceRef {
  std::uint32_t object = 0, face = 0;
  auto operator<=>(const FaceRef&) const = default;
};

// Near-parallel planes of two objects that overlap (bounding boxes) a small gap apart:
// the pair with the smallest gap per object pair.
struct ClosePair {
  std::uint32_t a = 0, b = 0;  // objects, a < b
  double gap = 0;              // along the normal, world units
  glm::dvec3 point{0.0};       // the middle of where their boxes overlap
};

struct CoincidentFaces {
  std::size_t pairs = 0;  // overlapping coplanar triangle pairs of different faces
  std::vector<std::pair<FaceRef, FaceRef>> examples;                  // the lowest few, lower face first
  std::vector<std::pair<std::uint32_t, std::uint32_t>> object_pairs;  // distinct (a <= b), sorted
  std::vector<ClosePair> close_pairs;  // not coincident, but closer than 1e-2 of the scene's size
  std::size_t plane_records = 0;       // triangles the cheap pass could not rule out
  bool any() const { return pairs > 0; }
};

// Two drawn triangles count as coincident when they lie in one plane (normals
// within about 1e-6 rad, every vertex within 1e-12 of the largest coordinate
// magnitude from the other's plane) and their interiors overlap by more than
// 1e-9 of their size (triangles that only share an edge do not). Cost: a hash
// of each triangle's quantised normal (12 bytes a triangle with its offset,
// face and axis, radix-sorted), then plane records and a sweep only for the
// hashes shared by two faces, except two triangles alone in one plane that
// cannot overlap (a quad's halves, tested in face order).
// triangles, when given, receives the number of drawn (non-degenerate) triangles.
CoincidentFaces find_coincident_faces(const Scene& scene, std::size_t* triangles = nullptr);

// Near-parallel (normals within about 1e-3 rad) planes of different objects with overlapping boxes,
// less than 1e-2 of the largest coordinate magnitude apart. Found on the distinct planes of each object.
std::vector<ClosePair> find_close_pairs(const Scene& scene);

// "objects 0 (floor) and 1 (decal)" style list of the object pairs.
std::string describe_object_pairs(const Scene& scene, const CoincidentFaces& c, std::size_t max_pairs = 4);

}  // namespace pv
