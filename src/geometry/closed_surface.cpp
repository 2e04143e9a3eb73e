// The quick closed-surface proof: corners gathered per vertex, one vertex
// range at a time (the faces that touch a range are re-read, which is cheap
// when a file keeps neighbouring faces near each other), each vertex's fan
// walked once round, vertices joined into components by union-find, and each
// component's signed volume summed; each pass in two parts on two threads.
#include "geometry/closed_surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>

#include "geometry/face_cut.hpp"
#include "base/parallel.hpp"

namespace pv {
namespace {

// One triangle at a vertex a: the vertex after a and the one before it.
struct Corner {
  std::uint32_t next, prev;
};

// The successor of corner i in the fan: the corner whose next is i's prev, or
// kNone when there is none or more than one. by_next: the corners' indices
// sorted by next (only for large fans; small ones are scanned).
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
constexpr std::size_t kScanFan = 16;
// A component's volume counts as positive only above this fraction of the sum
// of its terms' magnitudes: far above the sum's rounding, so that no other
// order or origin of the sum could give it the other sign.
constexpr double kFlatVolume = 1e-9;

std::uint32_t successor(const Corner* c, std::size_t d, std::uint32_t i,
                        const std::vector<std::uint32_t>& by_next) {
  const std::uint32_t want = c[i].prev;
  if (d <= kScanFan) {
    std::uint32_t found = kNone;
    for (std::uint32_t j = 0; j < d; ++j)
      if (c[j].next == want) {
        if (found != kNone) return kNone;
        found = j;
      }
    return found;
  }
  const auto lo = std::lower_bound(by_next.begin(), by_next.end(), want,
                                   [&](std::uint32_t j, std::uint32_t v) { return c[j].next < v; });
  if (lo == by_next.end() || c[*lo].next != want) return kNone;
  if (lo + 1 != by_next.end() && c[*(lo + 1)].next == want) return kNone;
  return *lo;
}

// Whether the d corners about one vertex form a single cycle, each corner's
// prev being exactly one corner's next. Walking succ from corner 0 comes back
// to 0 after exactly d steps only when every corner is visited once; then the
// nexts are distinct (a repeated next would give some corner two successors)
// and the prevs are the nexts: each edge at the vertex is used once each way.
bool one_cycle(const Corner* c, std::size_t d, std::vector<std::uint32_t>& by_next) {
  if (d > kScanFan) {
    by_next.resize(d);
    std::iota(by_next.begin(), by_next.end(), 0u);
    std::sort(by_next.begin(), by_next.end(),
              [&](std::uint32_t a, std::uint32_t b) { return c[a].next < c[b].next; });
  }
  std::uint32_t i = 0;
  for (std::size_t steps = 1; steps <= d; ++steps) {
    i = successor(c, d, i, by_next);
    if (i == kNone) return false;
    if (i == 0) return steps == d;
  }
  return false;  // d steps without coming back to 0: a cycle that misses it
}

// Union-find over vertices: a root is its component's lowest vertex, and
// every parent is lower than its child (so one forward pass flattens it).
class VertexForest {
 public:
  explicit VertexForest(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  std::uint32_t find(std::uint32_t v) {
    while (parent_[v] != v) v = parent_[v] = parent_[parent_[v]];  // path halving
    return v;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  // Every vertex pointing at its root: parent[v] <= v, and lower vertices are flattened first.
  void flatten() {
    for (std::size_t v = 0; v < parent_.size(); ++v) parent_[v] = parent_[parent_[v]];
  }
  std::uint32_t parent(std::uint32_t v) const { return parent_[v]; }  // the root, after flatten()

 private:
  std::vector<std::uint32_t> parent_;
};

// A mesh's faces for the passes below: all triangles (corners 3f on), or
// triangles and quads (corners from the face offsets).
struct TriangleFaces {
  const std::uint32_t* idx;
  std::size_t first(std::size_t f) const { return 3 * f; }
  std::uint32_t size(std::size_t) const { return 3; }
};
struct TriangleAndQuadFaces {
  const std::uint32_t* idx;
  const std::uint32_t* off;
  std::size_t first(std::size_t f) const { return off[f]; }
  std::uint32_t size(std::size_t f) const { return off[f + 1] - off[f]; }
};

// What the first pass learns about one vertex range: its corners, and the
// first and last face that touch it.
struct Ranges {
  std::vector<std::size_t> corners;
  std::vector<std::uint32_t> first, last;
  explicit Ranges(std::size_t n) : corners(n, 0), first(n, kNone), last(n, 0) {}
};

// The first pass over faces [fb, fe): the ranges' corners and face spans, or
// the first face that is not a triangle or quad of distinct, valid vertices.
template <class Faces>
std::uint32_t scan_faces(const Faces& faces, std::size_t nv, int shift, std::uint32_t fb, std::uint32_t fe,
                         Ranges& out) {
  for (std::uint32_t f = fb; f < fe; ++f) {
    const std::uint32_t* t = faces.idx + faces.first(f);
    const std::uint32_t n = faces.size(f);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || t[0] >= nv || t[1] >= nv || t[2] >= nv) return f;
    if (n == 4 && (t[3] >= nv || t[3] == t[0] || t[3] == t[1] || t[3] == t[2])) return f;
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::size_t r = t[k] >> shift;
      ++out.corners[r];
      out.first[r] = std::min(out.first[r], f);
      out.last[r] = f;
    }
  }
  return kNone;
}

// The fans of the vertices of ranges [rb, re), each walked once round, and
// their edges to lower vertices joined in the forest: within the part (below
// vertex `cross_below` the edge goes to `cross` instead, for another thread's
// part). Returns the first vertex whose fan is not one cycle, or kNone.
template <class Faces>
struct FanPass {
  const Faces& faces;
  std::size_t nv;
  int shift;
  const Ranges& ranges;
  VertexForest& forest;

  std::uint32_t run(std::size_t rb, std::size_t re, std::uint32_t cross_below,
                    std::vector<std::pair<std::uint32_t, std::uint32_t>>& cross) const {
    std::vector<std::uint32_t> start, cursor, by_next;
    std::vector<Corner> fan;
    for (std::size_t r = rb; r < re; ++r) {
      if (!ranges.corners[r]) continue;
      const std::size_t v0 = r << shift, n = std::min(nv - v0, std::size_t(1) << shift);
      const std::size_t fb = ranges.first[r], fe = std::size_t(ranges.last[r]) + 1;
      const std::uint32_t* idx = faces.idx;
      start.assign(n + 1, 0);
      for (std::size_t i = faces.first(fb); i < faces.first(fe); ++i)
        if ((idx[i] >> shift) == r) ++start[idx[i] - v0 + 1];
      for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
      fan.resize(ranges.corners[r]);
      cursor.assign(start.begin(), start.end() - 1);
      for (std::size_t f = fb; f < fe; ++f) {
        const std::uint32_t* t = idx + faces.first(f);
        const std::uint32_t m = faces.size(f);
        for (std::uint32_t k = 0; k < m; ++k)  // next and previous corner without a division by m
          if ((t[k] >> shift) == r)
            fan[cursor[t[k] - v0]++] = {t[k + 1 == m ? 0 : k + 1], t[k == 0 ? m - 1 : k - 1]};
      }
      for (std::size_t v = 0; v < n; ++v) {
        const std::size_t d = start[v + 1] - start[v];
        if (d == 0) continue;  // an unused vertex
        const Corner* c = fan.data() + start[v];
        const auto self = static_cast<std::uint32_t>(v0 + v);
        if (!one_cycle(c, d, by_next)) return self;
        // Each edge is a next at both of its ends (the cycle holds every neighbour): joined once, from
        // above. Most neighbours already hang off the root the first join gave self: one read.
        std::uint32_t root = kNone;
        for (std::size_t j = 0; j < d; ++j) {
          const std::uint32_t w = c[j].next;
          if (w >= self) continue;
          if (w < cross_below) {
            cross.emplace_back(self, w);
          } else if (forest.parent(w) != root) {
            forest.join(self, w);
            root = forest.find(self);
          }
        }
      }
    }
    return kNone;
  }
};

// Six times a component's signed volume, about its root vertex, and the sum
// of its terms' magnitudes (what bounds the sum's rounding). A quad adds the
// volume of its fan (0, 1, 2), (0, 2, 3); its other cut would add
// det(b - a, c - a, d - a) more or less (the tetrahedron between the two),
// whose magnitude goes to `cuts`: the volume's sign is proven only beyond it.
struct Volume {
  double v6 = 0.0, magnitude = 0.0, cuts = 0.0;
};
using Volumes = std::unordered_map<std::uint32_t, Volume>;

template <class Faces>
void add_volumes(const Faces& faces, const glm::dvec3* p, const VertexForest& forest, std::size_t fb,
                 std::size_t fe, Volumes& out) {
  std::uint32_t last_root = kNone;
  Volume* current = nullptr;
  glm::dvec3 o(0.0);
  for (std::size_t f = fb; f < fe; ++f) {
    const std::uint32_t* t = faces.idx + faces.first(f);
    const std::uint32_t root = forest.parent(t[0]);
    if (root != last_root) current = &out[root], last_root = root, o = p[root];  // nodes stay put
    const glm::dvec3 a = p[t[0]] - o, b = p[t[1]] - o, c = p[t[2]] - o;
    const double term = glm::dot(a, glm::cross(b, c));
    current->v6 += term;
    current->magnitude += std::abs(term);
    if (faces.size(f) == 4) {
      const glm::dvec3 d = p[t[3]] - o;
      const double second = glm::dot(a, glm::cross(c, d));
      current->v6 += second;
      current->magnitude += std::abs(second);
      current->cuts += std::abs(glm::dot(b - a, glm::cross(c - a, d - a)));
    }
  }
}

ClosedSurfaceProof not_proven(std::string why) {
  ClosedSurfaceProof p;
  p.why_not = std::move(why);
  return p;
}

template <class Faces>
ClosedSurfaceProof prove(const PolygonMesh& mesh, const Faces& faces, bool two_threads, int shift) {
  const std::size_t nv = mesh.positions.size(), nf = mesh.face_count();
  const std::size_t nr = (nv >> shift) + 1;

  // Pass 1, faces in two halves: each range's corners and face span.
  const auto mid_face = static_cast<std::uint32_t>(nf / 2);
  Ranges ranges(nr), upper(nr);
  std::uint32_t bad[2] = {kNone, kNone};
  in_two_parts(
      nf,
      [&](int part) {
        bad[part] = part ? scan_faces(faces, nv, shift, mid_face, static_cast<std::uint32_t>(nf), upper)
                         : scan_faces(faces, nv, shift, 0, mid_face, ranges);
      },
      two_threads);
  const std::uint32_t bad_face = std::min(bad[0], bad[1]);
  if (bad_face != kNone)
    return not_proven("has a face that repeats a vertex or names a missing one (face " +
                      std::to_string(bad_face) + ")");
  std::size_t reread = 0;
  for (std::size_t r = 0; r < nr; ++r) {
    ranges.corners[r] += upper.corners[r];
    ranges.first[r] = std::min(ranges.first[r], upper.first[r]);
    ranges.last[r] = std::max(ranges.last[r], upper.last[r]);
    if (ranges.corners[r]) reread += ranges.last[r] - ranges.first[r] + 1;
  }
  upper = Ranges(0);
  if (reread > kMaxFaceRereads * nf)
    return not_proven("has its faces too scattered through the file for the quick check");

  // Pass 2, vertex ranges in two parts: the fans, and the components. The
  // parts join disjoint halves of the forest; the upper part's edges into the
  // lower one are joined afterwards.
  VertexForest forest(nv);
  const std::size_t mid_range = nr / 2;
  const auto mid_vertex = static_cast<std::uint32_t>(std::min(nv, mid_range << shift));
  const FanPass<Faces> pass{faces, nv, shift, ranges, forest};
  std::vector<std::pair<std::uint32_t, std::uint32_t>> cross, none;
  in_two_parts(
      3 * nf,
      [&](int part) {
        bad[part] = part ? pass.run(mid_range, nr, mid_vertex, cross) : pass.run(0, mid_range, 0, none);
      },
      two_threads);
  const std::uint32_t bad_vertex = std::min(bad[0], bad[1]);
  if (bad_vertex != kNone)
    return not_proven("is open, inconsistently oriented or not manifold at vertex " +
                      std::to_string(bad_vertex));
  for (const auto& [a, b] : cross) forest.join(a, b);
  std::vector<std::pair<std::uint32_t, std::uint32_t>>().swap(cross);
  forest.flatten();

  // Pass 3, faces in two halves: each component's volume.
  Volumes volumes[2];
  in_two_parts(
      nf,
      [&](int part) {
        add_volumes(faces, mesh.positions.data(), forest, part ? nf / 2 : 0, part ? nf : nf / 2,
                    volumes[part]);
      },
      two_threads);
  for (const auto& [root, v] : volumes[1]) {
    Volume& w = volumes[0][root];
    w.v6 += v.v6;
    w.magnitude += v.magnitude;
    w.cuts += v.cuts;
  }
  std::uint32_t inward = kNone;
  for (const auto& [root, v] : volumes[0])
    if (!(v.v6 > kFlatVolume * v.magnitude + v.cuts)) inward = std::min(inward, root);
  if (inward != kNone)
    return not_proven("has a component (the one of vertex " + std::to_string(inward) +
                      ") enclosing no positive volume: oriented inward, flat or not finite");
  ClosedSurfaceProof proof;
  proof.proven = true;
  proof.components = volumes[0].size();
  return proof;
}

}  // namespace

ClosedSurfaceProof prove_closed_outward(const PolygonMesh& mesh, bool two_threads, int shift) {
  if (mesh.face_count() == 0) return not_proven("has no faces");
  if (all_triangles(mesh)) return prove(mesh, TriangleFaces{mesh.face_indices.data()}, two_threads, shift);
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const std::uint32_t n = mesh.face_offsets[f + 1] - mesh.face_offsets[f];
    if (n != 3 && n != 4) return not_proven("has faces of more than four corners (or fewer than three)");
  }
  // A quad folded over seen along its normal is drawn as one triangle: a hole in the surface drawn.
  if (const std::size_t f = first_face_drawn_short(mesh, two_threads); f < mesh.face_count())
    return not_proven("has a quad drawn as fewer than two triangles (face " + std::to_string(f) +
                      ": it folds over seen along its normal, or repeats a corner)");
  return prove(mesh, TriangleAndQuadFaces{mesh.face_indices.data(), mesh.face_offsets.data()}, two_threads,
               shift);
}

}  // namespace pv
