// Orientation of polygon meshes: edge adjacency, consistency of windings,
// components, and re-orientation of components by breadth-first search.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/polygon_mesh.hpp"

namespace pv {

// Edges are pairs of distinct vertices taken from each face's cyclic vertex
// list (consecutive repeats dropped); vertices are welded by exact position
// first, so faces that repeat a position under another index still share it. Two faces are neighbours when
// they share an edge; a component is a maximal set of faces connected by
// shared edges.
struct OrientationReport {
  std::size_t edges = 0;               // distinct undirected edges
  std::size_t inconsistent_edges = 0;  // used by exactly two faces in the same direction
  std::size_t non_manifold_edges = 0;  // used by more than two faces
  std::size_t boundary_edges = 0;      // used by one face
  std::size_t components = 0;
  std::size_t non_orientable_components = 0;  // no consistent winding exists (Moebius-like)
  // Every edge shared by exactly two faces in opposite directions.
  bool closed_and_consistent = false;
  // closed_and_consistent, and every component encloses a positive signed
  // volume (normals point outward): back faces are then never visible from
  // outside the mesh.
  bool closed_consistent_outward = false;
  std::vector<std::uint32_t> inconsistent_faces;  // faces on an inconsistent edge, ascending
  std::vector<std::uint32_t> face_component;      // component of each face
};

OrientationReport analyze_orientation(const PolygonMesh& mesh);

// The verdict normals reports (docs/guide/normals.md): closed when the mesh
// has edges and every edge is shared by exactly two faces (an edge of three
// or more faces is non-manifold: not closed, never inconsistent).
bool orientation_closed(const OrientationReport& r);
// "inconsistent" (some edge used twice in one direction), else "open" (not
// closed), else "outward" (every component encloses a positive volume), else "inward".
const char* orientation_verdict(const OrientationReport& r);

enum class OrientPolicy {
  Majority,  // keep the winding that most faces of the component already have
  Outward,   // closed components: positive signed volume; open ones: majority
};

struct ReorientResult {
  std::size_t flipped_faces = 0;
  std::size_t non_orientable_components = 0;  // reported and left unchanged
};

// Re-orients one component (or all, when component is empty) so that every
// manifold edge is traversed in opposite directions by its two faces.
// Reversing a face reverses its vertex list in place.
ReorientResult reorient_components(PolygonMesh& mesh, OrientPolicy policy = OrientPolicy::Outward,
                                   std::optional<std::uint32_t> component = std::nullopt);

// Six times the signed volume enclosed by the faces (fanned about each
// face's first vertex, relative to the mesh's first vertex); positive when a
// closed mesh's normals point outward.
double signed_volume6(const PolygonMesh& mesh, const std::vector<std::uint32_t>& faces);

}  // namespace pv
