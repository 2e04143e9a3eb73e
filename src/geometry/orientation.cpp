// Orientation: sorted directed-edge records give adjacency; a BFS assigns
// each face a flip bit so neighbours traverse shared edges oppositely.
#include "geometry/orientation.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <deque>
#include <utility>

#include <glm/geometric.hpp>

#include "geometry/position_weld.hpp"

namespace pv {
namespace {

struct EdgeUse {
  std::uint64_t key;  // min(a,b) << bits | max(a,b), bits: enough for any vertex index
  std::uint32_t face;
  bool forward;  // traversed from the smaller index to the larger
};

// Sorts uses by (key, face) in linear time: uses are made in face order, so a
// stable LSD radix sort on the key alone (11-bit digits, digits on which every
// key agrees skipped) leaves equal keys in face order.
void sort_uses(std::vector<EdgeUse>& uses) {
  if (uses.size() < 2) return;
  std::uint64_t all_or = 0, all_and = ~0ull;
  for (const auto& u : uses) all_or |= u.key, all_and &= u.key;
  std::vector<EdgeUse> tmp(uses.size());
  constexpr int kBits = 11;
  constexpr std::size_t kBuckets = std::size_t(1) << kBits;
  std::vector<std::size_t> count(kBuckets);
  for (int shift = 0; shift < 64; shift += kBits) {
    const std::uint64_t mask = (kBuckets - 1) << shift;
    if (((all_or ^ all_and) & mask) == 0) continue;  // every key has the same digit here
    std::fill(count.begin(), count.end(), 0);
    for (const auto& u : uses) ++count[(u.key >> shift) & (kBuckets - 1)];
    std::size_t sum = 0;
    for (auto& c : count) sum += std::exchange(c, sum);
    for (const auto& u : uses) tmp[count[(u.key >> shift) & (kBuckets - 1)]++] = u;
    uses.swap(tmp);
  }
}

std::vector<EdgeUse> edge_uses(const PolygonMesh& mesh) {
  const std::vector<std::uint32_t> canon = canonical_vertices(mesh.positions);
  int bits = 1;
  while (bits < 32 && (std::uint64_t(1) << bits) < mesh.positions.size()) ++bits;
  std::vector<EdgeUse> uses;
  uses.reserve(mesh.face_indices.size());
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto idx = mesh.face(f);
    const std::size_t n = idx.size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t a = canon[idx[i]], b = canon[idx[(i + 1) % n]];
      if (a == b) continue;  // a repeated vertex makes no edge
      const std::uint64_t lo = std::min(a, b), hi = std::max(a, b);
      uses.push_back({lo << bits | hi, static_cast<std::uint32_t>(f), a < b});
    }
  }
  sort_uses(uses);
  return uses;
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

// Walks the sorted uses edge by edge: counts into the report, links faces.
// open_face (optional) marks faces on a boundary or non-manifold edge.
Adjacency build_adjacency(const PolygonMesh& mesh, const std::vector<EdgeUse>& uses, OrientationReport& r,
                          std::vector<char>* open_face = nullptr) {
  const std::size_t nf = mesh.face_count();
  if (open_face) open_face->assign(nf, 0);
  std::vector<std::pair<std::uint32_t, Link>> pairs;
  pairs.reserve(uses.size());  // one link per use of a manifold edge
  std::vector<char> on_bad(nf, 0);
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    const std::size_t k = j - i;
    ++r.edges;
    if (k == 1) ++r.boundary_edges;
    if (k > 2) ++r.non_manifold_edges;
    if (k != 2 && open_face)
      for (std::size_t a = i; a < j; ++a) (*open_face)[uses[a].face] = 1;
    if (k == 2 && uses[i].forward == uses[i + 1].forward) {
      ++r.inconsistent_edges;
      on_bad[uses[i].face] = on_bad[uses[i + 1].face] = 1;
    }
    for (std::size_t a = i; a < j; ++a)
      for (std::size_t b = i; b < j && k == 2; ++b)  // orientation constraints: manifold edges
        if (a != b && uses[a].face != uses[b].face)
          pairs.push_back({uses[a].face, {uses[b].face, uses[a].forward == uses[b].forward}});
    if (k > 2)  // non-manifold edges still connect their faces (no constraint)
      for (std::size_t a = i + 1; a < j; ++a) {
        pairs.push_back({uses[i].face, {uses[a].face, 2}});
        pairs.push_back({uses[a].face, {uses[i].face, 2}});
      }
    i = j;
  }
  for (std::size_t f = 0; f < nf; ++f)
    if (on_bad[f]) r.inconsistent_faces.push_back(static_cast<std::uint32_t>(f));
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
  constexpr std::uint32_t kNone = ~0u;
  l.component.assign(nf, kNone);
  l.flip.assign(nf, 0);
  std::deque<std::uint32_t> queue;
  for (std::uint32_t s = 0; s < nf; ++s) {
    if (l.component[s] != kNone) continue;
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
        if (l.component[e.to] == kNone) {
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
  const Adjacency adj = build_adjacency(mesh, edge_uses(mesh), r);
  const Labels l = label_faces(adj, mesh.face_count());
  r.components = l.orientable.size();
  r.non_orientable_components =
      static_cast<std::size_t>(std::count(l.orientable.begin(), l.orientable.end(), 0));
  r.face_component = l.component;
  r.closed_and_consistent = mesh.face_count() > 0 && r.boundary_edges == 0 && r.non_manifold_edges == 0 &&
                            r.inconsistent_edges == 0;
  if (r.closed_and_consistent) {
    std::vector<std::vector<std::uint32_t>> members(r.components);
    for (std::uint32_t f = 0; f < mesh.face_count(); ++f) members[l.component[f]].push_back(f);
    r.closed_consistent_outward = std::all_of(members.begin(), members.end(),
                                              [&](const auto& m) { return signed_volume6(mesh, m) > 0.0; });
  }
  return r;
}

ReorientResult reorient_components(PolygonMesh& mesh, OrientPolicy policy,
                                   std::optional<std::uint32_t> component) {
  OrientationReport r;
  std::vector<char> open_face;
  const Adjacency adj = build_adjacency(mesh, edge_uses(mesh), r, &open_face);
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
