// Coplanar overlap detection: triangles grouped by plane, 2D separating-axis tests.
#include "analysis/coincident_faces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>

#include <glm/geometric.hpp>

#include "geometry/face_normals.hpp"
#include "geometry/radix_sort.hpp"
#include "geometry/triangulate.hpp"

namespace pv {
namespace {

struct PlaneTriangle {
  std::array<glm::dvec3, 3> p;
  glm::dvec3 n;                     // unit, its largest component positive (either winding)
  double d = 0;                     // dot(n, point) for points of the plane
  std::array<std::int64_t, 3> key;  // n quantized to 2^-20
  std::uint32_t hash = 0;           // of key
  int axis = 2;                     // the dropped axis when projecting to 2D
  FaceRef face;
};

std::uint32_t key_hash(const std::array<std::int64_t, 3>& key) {
  std::uint64_t h = 0;
  for (const auto k : key) h = (h ^ static_cast<std::uint64_t>(k)) * 0x9e3779b97f4a7c15ull;
  return static_cast<std::uint32_t>((h ^ (h >> 29)) >> 32);
}

// What a triangle's plane is grouped by: its normal with the largest component
// made positive (either winding is one plane), quantised to 2^-20.
struct PlaneKey {
  glm::dvec3 n;
  int axis;  // of the largest component
  std::array<std::int64_t, 3> key;
  std::uint32_t hash;  // of key: compared first
};

// std::llround(x), inline: the library call was a tenth of the cheap pass.
// Below 2^52 the truncation is exact and so is the fraction x - t.
std::int64_t round_half_away(double x) {
  if (!(std::abs(x) < 0x1p52)) return std::llround(x);
  const auto t = static_cast<std::int64_t>(x);  // toward zero
  const double r = x - static_cast<double>(t);
  return t + (r >= 0.5) - (r <= -0.5);
}

PlaneKey plane_key(const glm::dvec3& normal) {
  PlaneKey k;
  const glm::dvec3 a = glm::abs(normal);
  k.axis = a.x >= a.y ? (a.x >= a.z ? 0 : 2) : (a.y >= a.z ? 1 : 2);
  k.n = normal[k.axis] < 0.0 ? -normal : normal;
  for (int c = 0; c < 3; ++c) k.key[c] = round_half_away(k.n[c] * 1048576.0);
  k.hash = key_hash(k.key);
  return k;
}

struct FaceScratch {
  std::vector<glm::dvec3> pts;
  std::vector<std::uint32_t> idx;
};

// Calls on_triangle(a, b, c, unit normal) for each non-degenerate triangle the
// GPU draws for face f (none for a degenerate face).
template <class OnTriangle>
void drawn_triangles(const PolygonMesh& mesh, std::size_t f, FaceScratch& s, OnTriangle on_triangle) {
  const auto face = mesh.face(f);
  if (face.size() == 3) {  // polygon_normal of a triangle is triangle_normal; it is drawn as given
    const glm::dvec3 &a = mesh.positions[face[0]], &b = mesh.positions[face[1]], &c = mesh.positions[face[2]];
    const FaceNormal tn = triangle_normal(a, b, c);
    if (!tn.degenerate) on_triangle(a, b, c, tn.normal);
    return;
  }
  mesh.face_points(f, s.pts);
  const FaceNormal fn = polygon_normal(s.pts);
  if (fn.degenerate) return;
  s.idx.clear();
  triangulate_polygon(s.pts, fn.normal, s.idx);  // the triangles the GPU draws
  for (std::size_t k = 0; k + 2 < s.idx.size(); k += 3) {
    const glm::dvec3 &a = s.pts[s.idx[k]], &b = s.pts[s.idx[k + 1]], &c = s.pts[s.idx[k + 2]];
    const FaceNormal tn = triangle_normal(a, b, c);
    if (!tn.degenerate) on_triangle(a, b, c, tn.normal);
  }
}

void widen(double& max_abs, const glm::dvec3& q) {
  max_abs = std::max({max_abs, std::abs(q.x), std::abs(q.y), std::abs(q.z)});
}

PlaneTriangle plane_triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const PlaneKey& k,
                             FaceRef face) {
  PlaneTriangle t;
  t.p = {a, b, c};
  t.n = k.n;
  t.axis = k.axis;
  t.key = k.key;
  t.hash = k.hash;
  t.d = glm::dot(t.n, (a + b + c) / 3.0);
  t.face = face;
  return t;
}

void append_plane_triangles(const PolygonMesh& mesh, std::size_t o, std::size_t f, FaceScratch& scratch,
                            std::vector<PlaneTriangle>& out) {
  const FaceRef ref{static_cast<std::uint32_t>(o), static_cast<std::uint32_t>(f)};
  drawn_triangles(
      mesh, f, scratch,
      [&](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& normal) {
        out.push_back(plane_triangle(a, b, c, plane_key(normal), ref));
      });
}

// Every drawn triangle's plane record (140 bytes each): what the close-pairs
// check of several objects reads.
std::vector<PlaneTriangle> plane_triangles(const Scene& scene) {
  std::vector<PlaneTriangle> out;
  FaceScratch scratch;
  for (std::size_t o = 0; o < scene.objects.size(); ++o)
    for (std::size_t f = 0; f < scene.objects[o].mesh.face_count(); ++f)
      append_plane_triangles(scene.objects[o].mesh, o, f, scratch, out);
  return out;
}

using P2 = std::array<double, 2>;

std::array<P2, 3> project(const std::array<glm::dvec3, 3>& p, int axis) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  return {P2{p[0][u], p[0][v]}, P2{p[1][u], p[1][v]}, P2{p[2][u], p[2][v]}};
}

// Interiors overlap: no edge direction of either triangle separates them by
// more than -eps (touching along an edge is a separation).
bool interiors_overlap(const std::array<P2, 3>& a, const std::array<P2, 3>& b, double eps) {
  for (const auto* tri : {&a, &b}) {
    for (int e = 0; e < 3; ++e) {
      const P2& p = (*tri)[e];
      const P2& q = (*tri)[(e + 1) % 3];
      const double ax = q[1] - p[1], ay = p[0] - q[0];  // edge normal
      const double len = std::hypot(ax, ay);
      if (!(len > 0.0)) continue;
      double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
      for (int k = 0; k < 3; ++k) {
        const double sa = (a[k][0] * ax + a[k][1] * ay) / len, sb = (b[k][0] * ax + b[k][1] * ay) / len;
        amin = std::min(amin, sa), amax = std::max(amax, sa);
        bmin = std::min(bmin, sb), bmax = std::max(bmax, sb);
      }
      if (std::min(amax, bmax) - std::max(amin, bmin) <= eps) return false;
    }
  }
  return true;
}

double extent(const std::array<P2, 3>& t) {
  return std::max({std::abs(t[1][0] - t[0][0]), std::abs(t[1][1] - t[0][1]), std::abs(t[2][0] - t[0][0]),
                   std::abs(t[2][1] - t[0][1])});
}

// The overlap test of two projected triangles of one plane, as the sweep applies it.
bool projections_overlap(const std::array<P2, 3>& a, const std::array<P2, 3>& b) {
  return interiors_overlap(a, b, 1e-9 * std::max(extent(a), extent(b)));
}

// The cheap filter ahead of the plane records, 12 bytes per drawn triangle:
// a 32-bit hash of its quantised normal, its offset d rounded to float, its
// face over all objects and its projection axis. Triangles of one plane have one key, so one hash, and
// offsets chained within the tolerance, so floats chained within that plus
// their rounding.
struct PlaneHash {
  std::uint32_t hash;
  float d;
  std::uint32_t face : 30;
  std::uint32_t axis : 2;  // the plane key's: what the pair test projects on
};

// Two faces (over all objects) alone in a chain of the cheap pass, with their axes.
struct FacePair {
  std::uint32_t f : 30;
  std::uint32_t axis_f : 2;
  std::uint32_t g : 30;
  std::uint32_t axis_g : 2;
};

// The triangle faces of a scene by index over all objects, for the pair test of the cheap pass.
class TriangleFaces {
 public:
  explicit TriangleFaces(const Scene& scene) : scene_(scene) {
    std::uint32_t n = 0;
    for (const auto& o : scene.objects)
      first_.push_back(n), n += static_cast<std::uint32_t>(o.mesh.face_count());
  }
  // False only when the sweep could not record faces f and g (each one drawn
  // triangle, projected on axis_f and axis_g, their plane keys' axes) as a
  // pair: both are projected on one axis, as the sweep would project them,
  // and the sweep's own overlap test fails. A quad's two halves lie on either
  // side of their shared edge, which separates them.
  bool may_overlap(std::uint32_t f, int axis_f, std::uint32_t g, int axis_g) const {
    std::array<glm::dvec3, 3> pf, pg;
    if (!triangle(f, pf) || !triangle(g, pg)) return true;  // polygons: left to the sweep
    if (axis_f != axis_g) return true;
    return projections_overlap(project(pf, axis_f), project(pg, axis_f));
  }

 private:
  bool triangle(std::uint32_t global, std::array<glm::dvec3, 3>& p) const {
    const auto o =
        static_cast<std::size_t>(std::upper_bound(first_.begin(), first_.end(), global) - first_.begin()) - 1;
    const PolygonMesh& mesh = scene_.objects[o].mesh;
    const auto face = mesh.face(global - first_[o]);
    if (face.size() != 3) return false;
    for (int k = 0; k < 3; ++k) p[k] = mesh.positions[face[k]];
    return true;
  }
  const Scene& scene_;
  std::vector<std::uint32_t> first_;  // each object's first face
};

// Marks the faces of each chain of offsets (floats at most their rounding plus
// tol apart) within one hash that holds two faces or more: only they can be
// coincident with anything. A chain of exactly two triangles is left in pairs
// instead, for the pair test (a quad's halves, the commonest case, cannot
// overlap and mark nothing). Every run of the sweep (one key, offsets chained
// within tol) lies within one chain, so the two are the only pair the sweep
// could test there.
void mark_chains(std::span<PlaneHash> group, double tol, std::vector<char>& candidate,
                 std::vector<FacePair>& pairs) {
  std::sort(group.begin(), group.end(), [](const PlaneHash& l, const PlaneHash& r) { return l.d < r.d; });
  // Offsets within tol round to floats within tol plus 2^-24 of each (2^-149
  // below the normal range): the slack covers that with room, and NaN (inf - inf) is near.
  const auto near = [&](const PlaneHash& l, const PlaneHash& r) {
    const double slack = 2 * tol + 1e-6 * (std::abs(double(l.d)) + std::abs(double(r.d))) + 1e-40;
    return !(double(r.d) - double(l.d) > slack);
  };
  for (std::size_t i = 0; i < group.size();) {
    std::size_t j = i + 1;
    bool several = false;
    for (; j < group.size() && near(group[j - 1], group[j]); ++j)
      several = several || group[j].face != group[i].face;
    if (several && j - i == 2)
      pairs.push_back({group[i].face, group[i].axis, group[i + 1].face, group[i + 1].axis});
    else
      for (std::size_t k = i; several && k < j; ++k) candidate[group[k].face] = 1;
    i = j;
  }
}

// The pair test of the two-face chains, in the order of their first face: the
// records came sorted by hash, in no order of faces, and the test reads both
// faces' vertices, which then come from nearby memory (a quad's halves are
// neighbours in the face list). may_overlap is symmetric in its two faces.
void mark_overlapping_pairs(std::vector<FacePair>& pairs, const TriangleFaces& faces,
                            std::vector<char>& candidate) {
  for (auto& p : pairs)
    if (p.g < p.f) p = {p.g, p.axis_g, p.f, p.axis_f};
  radix_sort_by_key(pairs, [](const FacePair& p) { return std::uint32_t{p.f}; });
  for (const FacePair& p : pairs)
    if (faces.may_overlap(p.f, p.axis_f, p.g, p.axis_g)) candidate[p.f] = candidate[p.g] = 1;
}

struct Candidates {
  std::vector<char> face;  // per face over all objects
  std::size_t triangles = 0;
  double max_abs = 0;  // the largest coordinate magnitude of the drawn triangles
};

Candidates candidate_faces(const Scene& scene) {
  std::size_t faces = 0, corners = 0;
  for (const auto& o : scene.objects) faces += o.mesh.face_count(), corners += o.mesh.face_indices.size();
  if (faces >= (std::size_t(1) << 30)) throw std::length_error("too many faces to group by plane");
  std::vector<PlaneHash> records;
  records.reserve(std::max(corners, 2 * faces) - 2 * faces);  // the triangles of a triangulation
  Candidates c;
  FaceScratch scratch;
  std::uint32_t global = 0;
  for (const auto& o : scene.objects)
    for (std::size_t f = 0; f < o.mesh.face_count(); ++f, ++global)
      drawn_triangles(
          o.mesh, f, scratch,
          [&](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& q, const glm::dvec3& normal) {
            for (const auto* p : {&a, &b, &q}) widen(c.max_abs, *p);
            const PlaneKey k = plane_key(normal);
            records.push_back({k.hash, static_cast<float>(glm::dot(k.n, (a + b + q) / 3.0)), global,
                               static_cast<std::uint32_t>(k.axis)});
          });
  c.triangles = records.size();
  radix_sort_by_key(records, [](const PlaneHash& r) { return r.hash; });
  c.face.assign(faces, 0);
  const double tol = 1e-12 * c.max_abs;
  std::vector<FacePair> pairs;
  for (std::size_t i = 0; i < records.size();) {
    std::size_t j = i + 1;
    while (j < records.size() && records[j].hash == records[i].hash) ++j;
    if (j - i > 1) mark_chains(std::span(records).subspan(i, j - i), tol, c.face, pairs);
    i = j;
  }
  std::vector<PlaneHash>().swap(records);
  mark_overlapping_pairs(pairs, TriangleFaces(scene), c.face);
  return c;
}

void note_object_pair(CoincidentFaces& out, std::uint32_t a, std::uint32_t b) {
  const std::pair<std::uint32_t, std::uint32_t> op{a, b};
  if (std::find(out.object_pairs.begin(), out.object_pairs.end(), op) == out.object_pairs.end())
    out.object_pairs.push_back(op);
}

void record(CoincidentFaces& out, FaceRef x, FaceRef y) {
  if (y < x) std::swap(x, y);
  ++out.pairs;
  note_object_pair(out, x.object, y.object);
  // The lowest few pairs, kept sorted: the same whatever order the planes are examined in.
  constexpr std::size_t kExamples = 8;
  auto& ex = out.examples;
  const std::pair<FaceRef, FaceRef> pair{x, y};
  if (ex.size() == kExamples && !(pair < ex.back())) return;
  ex.insert(std::upper_bound(ex.begin(), ex.end(), pair), pair);
  if (ex.size() > kExamples) ex.pop_back();
}

// A triangle projected to 2D for the sweep, with its bounding box.
struct SweepItem {
  std::array<P2, 3> q;
  double ulo, uhi, vlo, vhi;
  std::size_t t;
};

// One plane's triangles: sorted by their smallest u, swept with an active window.
void sweep_plane(const std::vector<PlaneTriangle>& tris, std::span<const std::size_t> group, double tol,
                 std::vector<SweepItem>& items, CoincidentFaces& out) {
  const int axis = tris[group[0]].axis;
  items.clear();
  for (std::size_t i : group) {
    SweepItem it{project(tris[i].p, axis), 0, 0, 0, 0, i};
    it.ulo = std::min({it.q[0][0], it.q[1][0], it.q[2][0]}),
    it.uhi = std::max({it.q[0][0], it.q[1][0], it.q[2][0]});
    it.vlo = std::min({it.q[0][1], it.q[1][1], it.q[2][1]}),
    it.vhi = std::max({it.q[0][1], it.q[1][1], it.q[2][1]});
    items.push_back(it);
  }
  std::sort(items.begin(), items.end(), [](const SweepItem& l, const SweepItem& r) { return l.ulo < r.ulo; });
  for (std::size_t i = 0; i < items.size(); ++i) {
    const SweepItem& a = items[i];
    for (std::size_t j = i + 1; j < items.size() && items[j].ulo < a.uhi; ++j) {
      const SweepItem& b = items[j];
      const PlaneTriangle &ta = tris[a.t], &tb = tris[b.t];
      if (ta.face == tb.face || b.vlo >= a.vhi || a.vlo >= b.vhi) continue;
      bool coplanar = true;
      for (const auto& p : tb.p) coplanar = coplanar && std::abs(glm::dot(ta.n, p) - ta.d) <= tol;
      if (!coplanar) continue;
      if (projections_overlap(a.q, b.q)) record(out, ta.face, tb.face);
    }
  }
}

struct ObjectPlane {
  std::uint32_t object = 0;
  glm::dvec3 n{0.0};
  double d = 0;
  Bounds box;
  std::array<std::int64_t, 3> coarse;  // n quantized to 2^-10
};

// Each object's triangles merged into its distinct planes (a tessellated floor is one plane).
std::vector<ObjectPlane> object_planes(const std::vector<PlaneTriangle>& tris, double tol) {
  std::vector<std::size_t> order(tris.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t l, std::size_t r) {
    const auto& a = tris[l];
    const auto& b = tris[r];
    if (a.face.object != b.face.object) return a.face.object < b.face.object;
    return a.key != b.key ? a.key < b.key : a.d < b.d;
  });
  std::vector<ObjectPlane> planes;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const PlaneTriangle& t = tris[order[k]];
    const PlaneTriangle* prev = k ? &tris[order[k - 1]] : nullptr;
    if (!prev || prev->face.object != t.face.object || prev->key != t.key || t.d - prev->d > tol) {
      ObjectPlane p;
      p.object = t.face.object;
      p.n = t.n;
      p.d = t.d;
      for (int c = 0; c < 3; ++c) p.coarse[c] = std::llround(t.n[c] * 1024.0);
      planes.push_back(p);
    }
    for (const auto& q : t.p) planes.back().box.add(q);
  }
  return planes;
}

std::vector<ClosePair> close_pairs_of(const std::vector<PlaneTriangle>& tris, double max_abs) {
  const double tol = 1e-12 * max_abs, max_gap = 1e-2 * max_abs;
  std::vector<ObjectPlane> planes = object_planes(tris, tol);
  std::sort(planes.begin(), planes.end(), [](const ObjectPlane& l, const ObjectPlane& r) {
    return l.coarse != r.coarse ? l.coarse < r.coarse : l.d < r.d;
  });
  std::vector<ClosePair> out;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    for (std::size_t j = i + 1; j < planes.size() && planes[j].coarse == planes[i].coarse; ++j) {
      const ObjectPlane &p = planes[i], &q = planes[j];
      const double gap = q.d - p.d;
      if (gap > max_gap) break;
      if (p.object == q.object || gap <= tol) continue;
      const glm::dvec3 lo = glm::max(p.box.lo, q.box.lo) - gap, hi = glm::min(p.box.hi, q.box.hi) + gap;
      if (lo.x >= hi.x || lo.y >= hi.y || lo.z >= hi.z) continue;
      ClosePair c{std::min(p.object, q.object), std::max(p.object, q.object), gap, (lo + hi) * 0.5};
      auto it =
          std::find_if(out.begin(), out.end(), [&](const ClosePair& e) { return e.a == c.a && e.b == c.b; });
      if (it == out.end()) out.push_back(c);
      else if (gap < it->gap) *it = c;
    }
  }
  return out;
}

// The largest coordinate magnitude of the records' points.
double max_abs_of(const std::vector<PlaneTriangle>& tris) {
  double max_abs = 0;
  for (const auto& t : tris)
    for (const auto& q : t.p) widen(max_abs, q);
  return max_abs;
}

// The plane records of the candidate faces, in face order.
std::vector<PlaneTriangle> candidate_triangles(const Scene& scene, const std::vector<char>& candidate) {
  std::vector<PlaneTriangle> out;
  out.reserve(static_cast<std::size_t>(
      std::count(candidate.begin(), candidate.end(), 1)));  // a triangle each, mostly
  FaceScratch scratch;
  std::size_t global = 0;
  for (std::size_t o = 0; o < scene.objects.size(); ++o)
    for (std::size_t f = 0; f < scene.objects[o].mesh.face_count(); ++f, ++global)
      if (candidate[global]) append_plane_triangles(scene.objects[o].mesh, o, f, scratch, out);
  return out;
}

// What ordering the records reads, copied out of them so that the sort and the
// walk over runs stay in one compact array.
struct PlaneEntry {
  std::uint32_t hash;
  std::uint32_t index;  // into the records
  double d;
  std::array<std::int64_t, 3> key;
};

// The records in (hash, key, d, index) order: sorted by (hash, d, index), then
// the spans of one hash that hold several keys (hash collisions, rare) ordered
// by key, stably.
std::vector<PlaneEntry> plane_order(const std::vector<PlaneTriangle>& tris) {
  std::vector<PlaneEntry> e(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i)
    e[i] = {tris[i].hash, static_cast<std::uint32_t>(i), tris[i].d, tris[i].key};
  std::sort(e.begin(), e.end(), [](const PlaneEntry& l, const PlaneEntry& r) {
    return l.hash != r.hash ? l.hash < r.hash : l.d != r.d ? l.d < r.d : l.index < r.index;
  });
  for (std::size_t i = 0; i < e.size();) {
    std::size_t j = i + 1;
    bool keys = false;
    for (; j < e.size() && e[j].hash == e[i].hash; ++j) keys = keys || e[j].key != e[i].key;
    if (keys)
      std::stable_sort(e.begin() + std::ptrdiff_t(i), e.begin() + std::ptrdiff_t(j),
                       [](const PlaneEntry& l, const PlaneEntry& r) { return l.key < r.key; });
    i = j;
  }
  return e;
}

}  // namespace

std::vector<ClosePair> find_close_pairs(const Scene& scene) {
  const std::vector<PlaneTriangle> tris = plane_triangles(scene);
  return close_pairs_of(tris, max_abs_of(tris));
}

CoincidentFaces find_coincident_faces(const Scene& scene, std::size_t* triangles) {
  CoincidentFaces out;
  const Candidates c = candidate_faces(scene);
  if (triangles) *triangles = c.triangles;
  const double tol = 1e-12 * c.max_abs;
  const std::vector<PlaneTriangle> tris = candidate_triangles(scene, c.face);
  out.plane_records = tris.size();
  const std::vector<PlaneEntry> e = plane_order(tris);
  // Runs of one quantised normal with offsets chained within tol; each run of two or more is swept.
  std::vector<std::size_t> run;
  std::vector<SweepItem> items;
  for (std::size_t begin = 0; begin < e.size();) {
    std::size_t end = begin + 1;
    while (end < e.size() && e[end].key == e[begin].key && e[end].d - e[end - 1].d <= tol) ++end;
    if (end - begin > 1) {
      run.clear();
      for (std::size_t k = begin; k < end; ++k) run.push_back(e[k].index);
      sweep_plane(tris, run, tol, items, out);
    }
    begin = end;
  }
  std::sort(out.object_pairs.begin(), out.object_pairs.end());
  if (scene.objects.size() > 1) out.close_pairs = close_pairs_of(plane_triangles(scene), c.max_abs);
  return out;
}

std::string describe_object_pairs(const Scene& scene, const CoincidentFaces& c, std::size_t max_pairs) {
  std::string s;
  auto name = [&](std::uint32_t o) { return std::to_string(o) + " (" + scene.objects.at(o).name + ")"; };
  for (std::size_t i = 0; i < c.object_pairs.size() && i < max_pairs; ++i) {
    const auto [a, b] = c.object_pairs[i];
    if (!s.empty()) s += ", ";
    s += a == b ? "object " + name(a) + " with itself" : "objects " + name(a) + " and " + name(b);
  }
  if (c.object_pairs.size() > max_pairs)
    s += " and " + std::to_string(c.object_pairs.size() - max_pairs) + " more";
  return s;
}

}  // namespace pv
