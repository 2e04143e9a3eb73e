// The triangle BVH: median-split build and stack-based nearest-hit traversal.
#include "reference/bvh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <utility>

#include <glm/common.hpp>

namespace pv {
namespace {

constexpr std::uint32_t kLeafSize = 4;

// The per-ray part of the sheared test: permutation and shear constants.
struct ShearedRay {
  glm::dvec3 origin;
  int kx = 0, ky = 1, kz = 2;  // kz: the dominant axis of the direction
  double sx = 0, sy = 0, sz = 1;
  explicit ShearedRay(const Ray& r) : origin(r.origin) {
    const glm::dvec3 ad = glm::abs(r.direction);
    kz = ad.x >= ad.y ? (ad.x >= ad.z ? 0 : 2) : (ad.y >= ad.z ? 1 : 2);
    kx = (kz + 1) % 3;
    ky = (kx + 1) % 3;
    if (r.direction[kz] < 0.0) std::swap(kx, ky);  // keep the winding of the 2D edge functions
    sx = r.direction[kx] / r.direction[kz];
    sy = r.direction[ky] / r.direction[kz];
    sz = 1.0 / r.direction[kz];
  }
};

std::optional<double> sheared_hit(const ShearedRay& s, const glm::dvec3& a, const glm::dvec3& b,
                                  const glm::dvec3& c, double t_min, double t_max) {
  const glm::dvec3 A = a - s.origin, B = b - s.origin, C = c - s.origin;
  const double ax = A[s.kx] - s.sx * A[s.kz], ay = A[s.ky] - s.sy * A[s.kz];
  const double bx = B[s.kx] - s.sx * B[s.kz], by = B[s.ky] - s.sy * B[s.kz];
  const double cx = C[s.kx] - s.sx * C[s.kz], cy = C[s.ky] - s.sy * C[s.kz];
  double u = cx * by - cy * bx;  // 2D edge functions: signed areas seen from the ray
  double v = ax * cy - ay * cx;
  double w = bx * ay - by * ax;
  if (u == 0.0 || v == 0.0 || w == 0.0) {  // on an edge in double: decide with more bits
    using L = long double;
    u = static_cast<double>(L(cx) * L(by) - L(cy) * L(bx));
    v = static_cast<double>(L(ax) * L(cy) - L(ay) * L(cx));
    w = static_cast<double>(L(bx) * L(ay) - L(by) * L(ax));
  }
  if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return std::nullopt;
  const double det = u + v + w;  // twice the signed projected area
  if (det == 0.0) return std::nullopt;
  const double T = u * s.sz * A[s.kz] + v * s.sz * B[s.kz] + w * s.sz * C[s.kz];
  const double t = T / det;
  if (!(t >= t_min && t <= t_max)) return std::nullopt;
  return t;
}

// Entry distance of the ray into the box, or +inf when it misses.
double box_entry(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dvec3& o, const glm::dvec3& inv_d,
                 double t_min, double t_max) {
  double t0 = t_min, t1 = t_max;
  for (int k = 0; k < 3; ++k) {
    const double ta = (lo[k] - o[k]) * inv_d[k], tb = (hi[k] - o[k]) * inv_d[k];
    t0 = std::max(t0, std::min(ta, tb));  // NaN (0 * inf) is dropped by the order of arguments
    t1 = std::min(t1, std::max(ta, tb));
  }
  return t0 <= t1 * (1.0 + 1e-12) ? t0 : INFINITY;  // padded: rounding must not lose a hit
}

}  // namespace

std::optional<double> intersect_triangle(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b,
                                         const glm::dvec3& c, double t_min, double t_max) {
  return sheared_hit(ShearedRay(ray), a, b, c, t_min, t_max);
}

TriangleBvh::TriangleBvh(std::vector<BvhTriangle> triangles) : tris_(std::move(triangles)) {
  if (tris_.empty()) return;
  std::vector<glm::dvec3> centroids(tris_.size());
  for (std::size_t i = 0; i < tris_.size(); ++i) centroids[i] = (tris_[i].a + tris_[i].b + tris_[i].c) / 3.0;
  nodes_.reserve(2 * tris_.size() / kLeafSize + 2);
  nodes_.emplace_back();
  build(centroids);
}

// Splits at the median centroid of the widest axis until leaves are small;
// children of a node are adjacent, so a node stores only its first child.
void TriangleBvh::build(std::vector<glm::dvec3>& centroids) {
  struct Task {
    std::uint32_t node, begin, end;
  };
  std::vector<Task> todo{{0, 0, static_cast<std::uint32_t>(tris_.size())}};
  while (!todo.empty()) {
    const Task t = todo.back();
    todo.pop_back();
    Node n;
    n.lo = glm::dvec3(INFINITY);
    n.hi = glm::dvec3(-INFINITY);
    glm::dvec3 clo(INFINITY), chi(-INFINITY);
    for (std::uint32_t i = t.begin; i < t.end; ++i) {
      for (const auto& p : {tris_[i].a, tris_[i].b, tris_[i].c}) {
        n.lo = glm::min(n.lo, p);
        n.hi = glm::max(n.hi, p);
      }
      clo = glm::min(clo, centroids[i]);
      chi = glm::max(chi, centroids[i]);
    }
    const glm::dvec3 ext = chi - clo;
    const int axis = ext.x >= ext.y ? (ext.x >= ext.z ? 0 : 2) : (ext.y >= ext.z ? 1 : 2);
    if (t.end - t.begin <= kLeafSize || !(ext[axis] > 0.0)) {
      n.first = t.begin;
      n.count = t.end - t.begin;
      nodes_[t.node] = n;
      continue;
    }
    const std::uint32_t mid = t.begin + (t.end - t.begin) / 2;
    std::vector<std::uint32_t> order(t.end - t.begin);
    std::iota(order.begin(), order.end(), t.begin);
    std::nth_element(
        order.begin(), order.begin() + (mid - t.begin), order.end(),
        [&](std::uint32_t l, std::uint32_t r) { return centroids[l][axis] < centroids[r][axis]; });
    std::vector<BvhTriangle> tri_tmp(order.size());
    std::vector<glm::dvec3> cen_tmp(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      tri_tmp[k] = tris_[order[k]];
      cen_tmp[k] = centroids[order[k]];
    }
    std::copy(tri_tmp.begin(), tri_tmp.end(), tris_.begin() + t.begin);
    std::copy(cen_tmp.begin(), cen_tmp.end(), centroids.begin() + t.begin);
    n.first = static_cast<std::uint32_t>(nodes_.size());
    n.count = 0;
    nodes_[t.node] = n;
    nodes_.emplace_back();
    nodes_.emplace_back();
    todo.push_back({n.first, t.begin, mid});
    todo.push_back({n.first + 1, mid, t.end});
  }
}

std::optional<BvhHit> TriangleBvh::intersect(const Ray& ray, double t_min, double t_max,
                                             const FaceRef* skip) const {
  if (nodes_.empty()) return std::nullopt;
  const ShearedRay s(ray);
  const glm::dvec3 inv_d = 1.0 / ray.direction;
  std::optional<BvhHit> best;
  // Hits within kCoincidentRelative of each other are one coincident surface
  // (two triangulations of one plane differ by rounding): the lower (object, face)
  // wins (docs/contract.md, Visibility). Otherwise the nearer hit wins.
  auto better = [&](std::size_t i, double t) {
    if (!best) return true;
    const double tie = kCoincidentRelative * std::max(t, best->t);
    if (t < best->t - tie) return true;
    if (t > best->t + tie) return false;
    const BvhTriangle &x = tris_[i], &y = tris_[best->triangle];
    const auto kx = std::pair(x.object, x.face), ky = std::pair(y.object, y.face);
    return kx < ky || (kx == ky && t < best->t);
  };
  // Candidates may lie up to the tie distance behind the best hit.
  auto limit_of = [&] { return best ? best->t * (1.0 + kCoincidentRelative) : t_max; };
  std::array<std::uint32_t, 128> stack{};
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    const double limit = std::min(limit_of(), t_max);
    if (box_entry(n.lo, n.hi, ray.origin, inv_d, t_min, limit) == INFINITY) continue;
    if (n.count > 0) {
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
        if (skip && tris_[i].object == skip->object && tris_[i].face == skip->face) continue;
        const auto t = sheared_hit(s, tris_[i].a, tris_[i].b, tris_[i].c, t_min, limit);
        if (t && better(i, *t)) best = BvhHit{i, *t};
      }
      continue;
    }
    const double dl = box_entry(nodes_[n.first].lo, nodes_[n.first].hi, ray.origin, inv_d, t_min, limit);
    const double dr =
        box_entry(nodes_[n.first + 1].lo, nodes_[n.first + 1].hi, ray.origin, inv_d, t_min, limit);
    const std::uint32_t near_child = dl <= dr ? n.first : n.first + 1;
    if (std::max(dl, dr) != INFINITY) stack[top++] = near_child == n.first ? n.first + 1 : n.first;
    if (std::min(dl, dr) != INFINITY) stack[top++] = near_child;
  }
  return best;
}

}  // namespace pv
