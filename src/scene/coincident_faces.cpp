// Coplanar overlap detection: triangles grouped by plane, 2D separating-axis tests.
#include "scene/coincident_faces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>

#include "geometry/face_normals.hpp"
#include "geometry/triangulate.hpp"

namespace pv {
namespace {

struct PlaneTriangle {
  std::array<glm::dvec3, 3> p;
  glm::dvec3 n;                     // unit, its largest component positive (either winding)
  double d = 0;                     // dot(n, point) for points of the plane
  std::array<std::int64_t, 3> key;  // n quantized to 2^-20
  int axis = 2;                     // the dropped axis when projecting to 2D
  FaceRef face;
};

std::vector<PlaneTriangle> plane_triangles(const Scene& scene, double& max_abs) {
  std::vector<PlaneTriangle> out;
  std::size_t drawn = 0;  // at least one triangle per face: reserved once, never regrown for triangle meshes
  for (const auto& o : scene.objects)
    drawn += std::max(o.mesh.face_indices.size(), 2 * o.mesh.face_count()) - 2 * o.mesh.face_count();
  out.reserve(drawn);
  std::vector<glm::dvec3> pts;
  std::vector<std::uint32_t> idx;
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const PolygonMesh& mesh = scene.objects[o].mesh;
    for (std::size_t f = 0; f < mesh.face_count(); ++f) {
      mesh.face_points(f, pts);
      const FaceNormal fn = polygon_normal(pts);
      if (fn.degenerate) continue;
      idx.clear();
      if (pts.size() == 3) idx = {0, 1, 2};           // what triangulate_polygon gives a triangle
      else triangulate_polygon(pts, fn.normal, idx);  // the triangles the GPU draws
      for (std::size_t k = 0; k + 2 < idx.size(); k += 3) {
        PlaneTriangle t;
        t.p = {pts[idx[k]], pts[idx[k + 1]], pts[idx[k + 2]]};
        const FaceNormal tn = triangle_normal(t.p[0], t.p[1], t.p[2]);
        if (tn.degenerate) continue;
        const glm::dvec3 a = glm::abs(tn.normal);
        t.axis = a.x >= a.y ? (a.x >= a.z ? 0 : 2) : (a.y >= a.z ? 1 : 2);
        t.n = tn.normal[t.axis] < 0.0 ? -tn.normal : tn.normal;
        t.d = glm::dot(t.n, (t.p[0] + t.p[1] + t.p[2]) / 3.0);
        for (int c = 0; c < 3; ++c) t.key[c] = std::llround(t.n[c] * 1048576.0);
        t.face = {static_cast<std::uint32_t>(o), static_cast<std::uint32_t>(f)};
        for (const auto& q : t.p) max_abs = std::max({max_abs, std::abs(q.x), std::abs(q.y), std::abs(q.z)});
        out.push_back(t);
      }
    }
  }
  return out;
}

using P2 = std::array<double, 2>;

std::array<P2, 3> project(const PlaneTriangle& t, int axis) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  return {P2{t.p[0][u], t.p[0][v]}, P2{t.p[1][u], t.p[1][v]}, P2{t.p[2][u], t.p[2][v]}};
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

void record(CoincidentFaces& out, FaceRef x, FaceRef y) {
  if (y < x) std::swap(x, y);
  ++out.pairs;
  if (out.examples.size() < 8) out.examples.emplace_back(x, y);
  const std::pair<std::uint32_t, std::uint32_t> op{x.object, y.object};
  if (std::find(out.object_pairs.begin(), out.object_pairs.end(), op) == out.object_pairs.end())
    out.object_pairs.push_back(op);
}

// One plane's triangles: sorted by their smallest u, swept with an active window.
void sweep_plane(const std::vector<PlaneTriangle>& tris, std::span<const std::size_t> group, double tol,
                 CoincidentFaces& out) {
  const int axis = tris[group[0]].axis;
  struct Item {
    std::array<P2, 3> q;
    double ulo, uhi, vlo, vhi;
    std::size_t t;
  };
  std::vector<Item> items;
  for (std::size_t i : group) {
    Item it{project(tris[i], axis), 0, 0, 0, 0, i};
    it.ulo = std::min({it.q[0][0], it.q[1][0], it.q[2][0]}),
    it.uhi = std::max({it.q[0][0], it.q[1][0], it.q[2][0]});
    it.vlo = std::min({it.q[0][1], it.q[1][1], it.q[2][1]}),
    it.vhi = std::max({it.q[0][1], it.q[1][1], it.q[2][1]});
    items.push_back(it);
  }
  std::sort(items.begin(), items.end(), [](const Item& l, const Item& r) { return l.ulo < r.ulo; });
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Item& a = items[i];
    for (std::size_t j = i + 1; j < items.size() && items[j].ulo < a.uhi; ++j) {
      const Item& b = items[j];
      const PlaneTriangle &ta = tris[a.t], &tb = tris[b.t];
      if (ta.face == tb.face || b.vlo >= a.vhi || a.vlo >= b.vhi) continue;
      bool coplanar = true;
      for (const auto& p : tb.p) coplanar = coplanar && std::abs(glm::dot(ta.n, p) - ta.d) <= tol;
      if (!coplanar) continue;
      if (interiors_overlap(a.q, b.q, 1e-9 * std::max(extent(a.q), extent(b.q))))
        record(out, ta.face, tb.face);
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

// Triangle indices grouped by quantized normal in linear time: a counting
// sort on a hash of the key, then each bucket (a few triangles, unless many
// share a plane) sorted by (key, d). Equal keys end up adjacent, in d order.
std::vector<std::size_t> bucket_by_key(const std::vector<PlaneTriangle>& tris) {
  const std::size_t n = tris.size();
  int bits = 4;
  while (bits < 30 && (std::size_t(1) << bits) < n) ++bits;
  const std::uint64_t mask = (std::uint64_t(1) << bits) - 1;
  auto bucket = [&](const PlaneTriangle& t) {
    std::uint64_t h = 0;
    for (const auto k : t.key) h = (h ^ static_cast<std::uint64_t>(k)) * 0x9e3779b97f4a7c15ull;
    return static_cast<std::size_t>((h ^ (h >> 31)) & mask);
  };
  std::vector<std::uint32_t> start(mask + 2, 0);
  std::vector<std::uint32_t> which(n);
  for (std::size_t i = 0; i < n; ++i) ++start[(which[i] = std::uint32_t(bucket(tris[i]))) + 1];
  for (std::size_t b = 0; b + 1 < start.size(); ++b) start[b + 1] += start[b];
  std::vector<std::size_t> order(n);
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order[fill[which[i]]++] = i;
  for (std::size_t b = 0; b + 1 < start.size(); ++b)
    if (start[b + 1] - start[b] > 1)
      std::sort(order.begin() + start[b], order.begin() + start[b + 1], [&](std::size_t l, std::size_t r) {
        return tris[l].key != tris[r].key ? tris[l].key < tris[r].key : tris[l].d < tris[r].d;
      });
  return order;
}

}  // namespace

std::vector<ClosePair> find_close_pairs(const Scene& scene) {
  double max_abs = 0;
  return close_pairs_of(plane_triangles(scene, max_abs), max_abs);
}

CoincidentFaces find_coincident_faces(const Scene& scene, std::size_t* triangles) {
  CoincidentFaces out;
  double max_abs = 0;
  const std::vector<PlaneTriangle> tris = plane_triangles(scene, max_abs);
  if (triangles) *triangles = tris.size();
  const double tol = 1e-12 * max_abs;
  const std::vector<std::size_t> order = bucket_by_key(tris);
  // Runs of one quantized normal and offsets chained within tol, found within
  // each bucket; runs of two or more are then swept in (key, d) order.
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t begin = 0; begin < order.size();) {
    std::size_t end = begin + 1;
    while (end < order.size() && tris[order[end]].key == tris[order[begin]].key &&
           tris[order[end]].d - tris[order[end - 1]].d <= tol)
      ++end;
    if (end - begin > 1) runs.emplace_back(begin, end);
    begin = end;
  }
  std::sort(runs.begin(), runs.end(), [&](const auto& l, const auto& r) {
    const PlaneTriangle &a = tris[order[l.first]], &b = tris[order[r.first]];
    return a.key != b.key ? a.key < b.key : a.d < b.d;
  });
  for (const auto& [begin, end] : runs)
    sweep_plane(tris, std::span(order).subspan(begin, end - begin), tol, out);
  std::sort(out.object_pairs.begin(), out.object_pairs.end());
  if (scene.objects.size() > 1) out.close_pairs = close_pairs_of(tris, max_abs);  // pairs of objects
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
