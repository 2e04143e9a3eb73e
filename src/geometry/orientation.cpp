// Orientation: edge uses bucketed by vertex give the edges; the analysis joins
// faces by union-find with parity, re-orientation links them for a BFS that
// assigns each face a flip bit so neighbours traverse shared edges oppositely.
#include "geometry/orientation.hpp"

#include <algorithm>
#include <array>
#include <deque>
#include <span>
#include <stdexcept>
#include <utility>

#include <glm/geometric.hpp>

#include "geometry/exact_weld.hpp"

namespace pv {
namespace {

// One use of an edge by a face, kept in the bucket of the edge's smaller
// (canonical) endpoint: 8 bytes, the larger endpoint, the face and the direction.
struct EdgeUse {
  std::uint32_t hi;
  std::uint32_t face : 31;
  std::uint32_t forward : 1;  // traversed from the smaller index to the larger
};

// Uses bucketed by their smaller endpoint in linear time (a counting sort in
// face order), each bucket then sorted stably by the larger endpoint: the uses
// of one edge are adjacent, in face order, and edges come in (smaller, larger)
// order, as a sort of (edge, face) keys would give them.
struct EdgeBuckets {
  std::vector<std::uint32_t> start;  // bucket v is uses[start[v] .. start[v + 1])
  std::vector<EdgeUse> uses;
};

template <class Id, class OnEdge>
void face_edges(const PolygonMesh& mesh, Id id, OnEdge on_edge) {
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto idx = mesh.face(f);
    if (idx.empty()) continue;
    std::uint32_t a = id(idx.back());
    for (const std::uint32_t i : idx) {
      const std::uint32_t b = id(i);
      if (a != b) on_edge(a, b, static_cast<std::uint32_t>(f));  // a repeated vertex makes no edge
      a = b;
    }
  }
}

// Edges between welded vertices; where every position is distinct (the
// common case) the mesh's own indices are the welded ones.
template <class OnEdge>
void for_each_face_edge(const PolygonMesh& mesh, const VertexWeld& weld, OnEdge on_edge) {
  if (weld.identity())
    face_edges(
        mesh, [](std::uint32_t v) { return v; }, on_edge);
  else
    face_edges(
        mesh, [&](std::uint32_t v) { return weld.canon[v]; }, on_edge);
}

void sort_bucket(EdgeUse* b, EdgeUse* e) {
  if (e - b < 2) return;  // nothing to sort (and b may be null: no b + 1)
  const auto by_hi = [](const EdgeUse& l, const EdgeUse& r) { return l.hi < r.hi; };
  if (e - b > 32) return std::stable_sort(b, e, by_hi);  // a vertex shared by many faces
  for (EdgeUse* i = b + 1; i < e; ++i)                   // insertion sort: stable, buckets are small
    for (EdgeUse* j = i; j > b && by_hi(*j, *(j - 1)); --j) std::swap(*j, *(j - 1));
}

EdgeBuckets edge_buckets(const PolygonMesh& mesh) {
  if (mesh.face_count() >= (std::size_t(1) << 31)) throw std::length_error("too many faces to pair edges");
  const VertexWeld weld = weld_exact_positions(mesh.positions);
  EdgeBuckets eb;
  eb.start.assign(mesh.positions.size() + 2, 0);  // counts at v + 2, then write cursors at v + 1
  for_each_face_edge(
      mesh, weld, [&](std::uint32_t a, std::uint32_t b, std::uint32_t) { ++eb.start[std::min(a, b) + 2]; });
  for (std::size_t v = 2; v < eb.start.size(); ++v) eb.start[v] += eb.start[v - 1];
  eb.uses.resize(eb.start.back());
  for_each_face_edge(mesh, weld, [&](std::uint32_t a, std::uint32_t b, std::uint32_t f) {
    eb.uses[eb.start[std::min(a, b) + 1]++] = {std::max(a, b), f, a < b};
  });
  eb.start.pop_back();
  for (std::size_t v = 0; v + 1 < eb.start.size(); ++v)
    sort_bucket(eb.uses.data() + eb.start[v], eb.uses.data() + eb.start[v + 1]);
  return eb;
}

// Calls on_edge(uses of one edge) for every edge, counting it into the report;
// on_bad marks the faces of inconsistent edges.
template <class OnEdge>
void walk_edges(const EdgeBuckets& eb, OrientationReport& r, std::vector<char>& on_bad, OnEdge on_edge) {
  for (std::size_t v = 0; v + 1 < eb.start.size(); ++v) {
    const EdgeUse* end = eb.uses.data() + eb.start[v + 1];
    for (const EdgeUse* i = eb.uses.data() + eb.start[v]; i < end;) {
      const EdgeUse* j = i + 1;
      while (j < end && j->hi == i->hi) ++j;
      const std::size_t k = static_cast<std::size_t>(j - i);
      ++r.edges;
      if (k == 1) ++r.boundary_edges;
      if (k > 2) ++r.non_manifold_edges;
      if (k == 2 && i[0].forward == i[1].forward) {
        ++r.inconsistent_edges;
        on_bad[i[0].face] = on_bad[i[1].face] = 1;
      }
      on_edge(std::span<const EdgeUse>(i, k));
      i = j;
    }
  }
}

void list_inconsistent_faces(const std::vector<char>& on_bad, OrientationReport& r) {
  for (std::size_t f = 0; f < on_bad.size(); ++f)
    if (on_bad[f]) r.inconsistent_faces.push_back(static_cast<std::uint32_t>(f));
}

// A link between neighbouring faces: parity 1 when one must flip to agree.
struct Link {
  std::uint32_t to;
  std::uint8_t parity;
};

struct Adjacency {
  std::vector<std::uint32_t> offsets;  // CSR over faces
  std::vector<Link> links;
};

// Counts the edges into the report and links faces for the BFS.
// open_face marks faces on a boundary or non-manifold edge.
Adjacency build_adjacency(const PolygonMesh& mesh, const EdgeBuckets& eb, OrientationReport& r,
                          std::vector<char>& open_face) {
  const std::size_t nf = mesh.face_count();
  open_face.assign(nf, 0);
  std::vector<std::pair<std::uint32_t, Link>> pairs;
  pairs.reserve(eb.uses.size());  // one link per use of a manifold edge
  std::vector<char> on_bad(nf, 0);
  walk_edges(eb, r, on_bad, [&](std::span<const EdgeUse> e) {
    const std::size_t k = e.size();
    if (k != 2)
      for (const EdgeUse& u : e) open_face[u.face] = 1;
    if (k == 2 && e[0].face != e[1].face) {  // orientation constraints: manifold edges
      const std::uint8_t parity = e[0].forward == e[1].forward;
      pairs.push_back({e[0].face, {e[1].face, parity}});
      pairs.push_back({e[1].face, {e[0].face, parity}});
    }
    if (k > 2)  // non-manifold edges still connect their faces (no constraint)
      for (std::size_t a = 1; a < k; ++a) {
        pairs.push_back({e[0].face, {e[a].face, 2}});
        pairs.push_back({e[a].face, {e[0].face, 2}});
      }
  });
  list_inconsistent_faces(on_bad, r);
  Adjacency adj;
  adj.offsets.assign(nf + 1, 0);
  for (const auto& p : pairs) ++adj.offsets[p.first + 1];
  for (std::size_t f = 0; f < nf; ++f) adj.offsets[f + 1] += adj.offsets[f];
  adj.links.resize(pairs.size());
  std::vector<std::uint32_t> fill(adj.offsets.begin(), adj.offsets.end() - 1);
  for (const auto& p : pairs) adj.links[fill[p.first]++] = p.second;
  return adj;
}

// BFS from every unvisited face: component ids and flip bits; a component
// whose constraints contradict each other is non-orientable. Each face is
// queued once, so this always terminates.
struct Labels {
  std::vector<std::uint32_t> component;
  std::vector<std::uint8_t> flip;
  std::vector<char> orientable;  // per component
};

Labels label_faces(const Adjacency& adj, std::size_t nf) {
  Labels l;
  constexpr std::uint32_t kNoComponent = ~0u;
  l.component.assign(nf, kNoComponent);
  l.flip.assign(nf, 0);
  std::deque<std::uint32_t> queue;
  for (std::uint32_t s = 0; s < nf; ++s) {
    if (l.component[s] != kNoComponent) continue;
    const auto c = static_cast<std::uint32_t>(l.orientable.size());
    l.orientable.push_back(1);
    l.component[s] = c;
    queue.push_back(s);
    while (!queue.empty()) {
      const std::uint32_t f = queue.front();
      queue.pop_front();
      for (std::uint32_t i = adj.offsets[f]; i < adj.offsets[f + 1]; ++i) {
        const Link& e = adj.links[i];
        const std::uint8_t want = e.parity == 2 ? 0 : static_cast<std::uint8_t>(l.flip[f] ^ e.parity);
        if (l.component[e.to] == kNoComponent) {
          l.component[e.to] = c;
          l.flip[e.to] = e.parity == 2 ? l.flip[f] : want;
          queue.push_back(e.to);
        } else if (e.parity != 2 && l.flip[e.to] != want) {
          l.orientable[c] = 0;
        }
      }
    }
  }
  return l;
}

// Faces joined by the constraints of manifold edges, each face with its flip
// relative to its root (union-find with parity): the BFS's components and
// contradictions without a link list or a queue, where no edge is non-manifold.
// Joined by rank, so that finds stay short (neither the components nor the
// contradictions depend on which face is a root).
class ParityForest {
 public:
  explicit ParityForest(std::size_t n) : parent_(n), parity_(n, 0), rank_(n, 0) {
    for (std::size_t f = 0; f < n; ++f) parent_[f] = static_cast<std::uint32_t>(f);
  }
  // The root of f and f's flip relative to it; compresses the path.
  std::pair<std::uint32_t, std::uint8_t> find(std::uint32_t f) {
    std::uint32_t root = f;
    std::uint8_t p = 0;
    while (parent_[root] != root) p ^= parity_[root], root = parent_[root];
    for (std::uint8_t q = p; parent_[f] != root && f != root;) {
      const std::uint32_t next = parent_[f];
      const std::uint8_t step = parity_[f];
      parent_[f] = root, parity_[f] = q;
      q ^= step, f = next;
    }
    return {root, p};
  }
  // Requires flip(a) ^ flip(b) == parity; false when it contradicts what is already joined.
  bool join(std::uint32_t a, std::uint32_t b, std::uint8_t parity) {
    const auto [ra, pa] = find(a);
    const auto [rb, pb] = find(b);
    if (ra == rb) return (pa ^ pb) == parity;
    const auto [root, child] = rank_[ra] < rank_[rb] ? std::pair(rb, ra) : std::pair(ra, rb);
    parent_[child] = root, parity_[child] = pa ^ pb ^ parity;  // the relation is symmetric
    if (rank_[ra] == rank_[rb]) ++rank_[root];
    return true;
  }

 private:
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint8_t> parity_;
  std::vector<std::uint8_t> rank_;  // at most log2 of the faces
};

// Six times the signed volume of the cone from o over face f (fanned about
// its first vertex): sum of det(a-o, b-o, c-o).
double face_volume6(const PolygonMesh& mesh, std::uint32_t f, const glm::dvec3& o) {
  const auto idx = mesh.face(f);
  double v = 0.0;
  for (std::size_t i = 1; i + 1 < idx.size(); ++i) {
    const glm::dvec3 a = mesh.positions[idx[0]] - o, b = mesh.positions[idx[i]] - o,
                     c = mesh.positions[idx[i + 1]] - o;
    v += glm::dot(a, glm::cross(b, c));
  }
  return v;
}

// Components (numbered by their lowest face, as the BFS numbers them) and
// orientability from the forest; contradictions: faces whose edge contradicted.
void label_from_forest(ParityForest& forest, const std::vector<std::uint32_t>& contradictions,
                       OrientationReport& r) {
  constexpr std::uint32_t kNoComponent = ~0u;
  const std::size_t nf = r.face_component.size();
  std::vector<std::uint32_t> root_component(nf, kNoComponent);
  for (std::uint32_t f = 0; f < nf; ++f) {
    std::uint32_t& c = root_component[forest.find(f).first];
    if (c == kNoComponent) c = static_cast<std::uint32_t>(r.components++);
    r.face_component[f] = c;
  }
  std::vector<char> bad(r.components, 0);
  for (const std::uint32_t f : contradictions) bad[r.face_component[f]] = 1;
  r.non_orientable_components = static_cast<std::size_t>(std::count(bad.begin(), bad.end(), 1));
}

// Six times each component's signed volume, relative to its lowest face's first vertex.
std::vector<double> component_volumes6(const PolygonMesh& mesh, const OrientationReport& r) {
  std::vector<double> v(r.components, 0.0);
  std::vector<glm::dvec3> origin(r.components);
  std::vector<char> seen(r.components, 0);
  for (std::uint32_t f = 0; f < mesh.face_count(); ++f) {
    const std::uint32_t c = r.face_component[f];
    if (!seen[c]) seen[c] = 1, origin[c] = mesh.positions[mesh.face(f)[0]];
    v[c] += face_volume6(mesh, f, origin[c]);
  }
  return v;
}

}  // namespace

double signed_volume6(const PolygonMesh& mesh, const std::vector<std::uint32_t>& faces) {
  if (faces.empty()) return 0.0;
  const glm::dvec3 o = mesh.positions[mesh.face(faces[0])[0]];
  double v = 0.0;
  for (const std::uint32_t f : faces) v += face_volume6(mesh, f, o);
  return v;
}

OrientationReport analyze_orientation(const PolygonMesh& mesh) {
  OrientationReport r;
  const std::size_t nf = mesh.face_count();
  const EdgeBuckets eb = edge_buckets(mesh);
  ParityForest forest(nf);
  std::vector<std::uint32_t> contradictions;
  std::vector<char> on_bad(nf, 0);
  walk_edges(eb, r, on_bad, [&](std::span<const EdgeUse> e) {
    if (e.size() == 2 && e[0].face != e[1].face &&
        !forest.join(e[0].face, e[1].face, e[0].forward == e[1].forward))
      contradictions.push_back(e[0].face);
  });
  list_inconsistent_faces(on_bad, r);
  r.face_component.resize(nf);
  if (r.non_manifold_edges == 0) {
    label_from_forest(forest, contradictions, r);
  } else {  // non-manifold edges connect without a constraint: the BFS's labelling decides
    OrientationReport again;
    std::vector<char> open_face;
    const Labels l = label_faces(build_adjacency(mesh, eb, again, open_face), nf);
    r.components = l.orientable.size();
    r.non_orientable_components =
        static_cast<std::size_t>(std::count(l.orientable.begin(), l.orientable.end(), 0));
    r.face_component = l.component;
  }
  r.closed_and_consistent =
      nf > 0 && r.boundary_edges == 0 && r.non_manifold_edges == 0 && r.inconsistent_edges == 0;
  if (r.closed_and_consistent) {
    const std::vector<double> v = component_volumes6(mesh, r);
    r.closed_consistent_outward = std::all_of(v.begin(), v.end(), [](double x) { return x > 0.0; });
  }
  return r;
}

bool orientation_closed(const OrientationReport& r) {
  return r.edges > 0 && r.boundary_edges == 0 && r.non_manifold_edges == 0;
}

const char* orientation_verdict(const OrientationReport& r) {
  if (r.inconsistent_edges > 0) return "inconsistent";
  if (!orientation_closed(r)) return "open";
  return r.closed_consistent_outward ? "outward" : "inward";
}

ReorientResult reorient_components(PolygonMesh& mesh, OrientPolicy policy,
                                   std::optional<std::uint32_t> component) {
  OrientationReport r;
  std::vector<char> open_face;
  const Adjacency adj = build_adjacency(mesh, edge_buckets(mesh), r, open_face);
  const Labels l = label_faces(adj, mesh.face_count());
  const std::size_t nc = l.orientable.size();
  std::vector<std::vector<std::uint32_t>> members(nc);
  for (std::uint32_t f = 0; f < mesh.face_count(); ++f) members[l.component[f]].push_back(f);
  ReorientResult out;
  for (std::uint32_t c = 0; c < nc; ++c) {
    if (component && *component != c) continue;
    if (!l.orientable[c]) {
      ++out.non_orientable_components;
      continue;
    }
    const auto& m = members[c];
    const auto flipped =
        static_cast<std::size_t>(std::count_if(m.begin(), m.end(), [&](auto f) { return l.flip[f]; }));
    std::uint8_t invert = 2 * flipped > m.size();  // keep the majority's winding
    const bool closed = std::none_of(m.begin(), m.end(), [&](auto f) { return open_face[f]; });
    if (policy == OrientPolicy::Outward && closed) {
      double v = 0.0;  // the volume once consistent: a reversed face negates its term
      const glm::dvec3 o = mesh.positions[mesh.face(m[0])[0]];
      for (const std::uint32_t f : m) v += (l.flip[f] ? -1.0 : 1.0) * face_volume6(mesh, f, o);
      invert = v < 0.0;  // outward: positive signed volume
    }
    for (const std::uint32_t f : m)
      if (l.flip[f] != invert) {
        auto* b = mesh.face_indices.data() + mesh.face_offsets[f];
        std::reverse(b, mesh.face_indices.data() + mesh.face_offsets[f + 1]);
        ++out.flipped_faces;
      }
  }
  return out;
}

}  // namespace pv
