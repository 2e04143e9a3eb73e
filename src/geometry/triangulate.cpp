// Polygon triangulation: a fan for convex polygons, ear clipping in the
// polygon's plane (seen along its normal) for the others.
#include "geometry/triangulate.hpp"

#include <glm/geometric.hpp>

#include "geometry/face_normals.hpp"
#include "geometry/polygon_projection.hpp"

namespace pv {
namespace {

void emit(std::vector<std::uint32_t>& out, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  out.push_back(a);
  out.push_back(b);
  out.push_back(c);
}

std::size_t fan(const std::vector<std::uint32_t>& idx, std::vector<std::uint32_t>& out) {
  for (std::size_t i = 1; i + 1 < idx.size(); ++i) emit(out, idx[0], idx[i], idx[i + 1]);
  return idx.size() - 2;
}

// Ear clipping over a doubly linked ring of the vertices of q (CCW).
class EarClipper {
 public:
  EarClipper(const std::vector<glm::dvec2>& q, const std::vector<std::uint32_t>& idx)
      : q_(q), idx_(idx), prev_(idx.size()), next_(idx.size()), remaining_(idx.size()) {
    const std::size_t n = idx.size();
    for (std::size_t i = 0; i < n; ++i) {
      prev_[i] = (i + n - 1) % n;
      next_[i] = (i + 1) % n;
    }
  }

  std::size_t run(std::vector<std::uint32_t>& out) {
    std::size_t count = 0, v = 0;
    while (remaining_ > 3) {
      std::size_t tries = 0;
      while (tries < remaining_ && !is_ear(v)) {
        v = next_[v];
        ++tries;
      }
      if (tries == remaining_) v = least_bad_vertex(v);  // no ear: self-touching input
      if (turn(v) > 0.0) {
        emit(out, idx_[prev_[v]], idx_[v], idx_[next_[v]]);
        ++count;
      }
      const std::size_t c = next_[v];  // a collinear vertex is dropped with no triangle
      unlink(v);
      v = c;
    }
    if (turn(v) > 0.0) {
      emit(out, idx_[prev_[v]], idx_[v], idx_[next_[v]]);
      ++count;
    }
    return count;
  }

 private:
  const glm::dvec2& at(std::size_t i) const { return q_[idx_[i]]; }
  double turn(std::size_t v) const { return orient2d(at(prev_[v]), at(v), at(next_[v])); }

  void unlink(std::size_t v) {
    next_[prev_[v]] = next_[v];
    prev_[next_[v]] = prev_[v];
    --remaining_;
  }

  // An ear: a strictly convex corner whose triangle holds no other vertex
  // (on its boundary counts as inside, a copy of a corner does not).
  bool is_ear(std::size_t v) const {
    const std::size_t a = prev_[v], c = next_[v];
    if (!(turn(v) > 0.0)) return false;
    const glm::dvec2 &pa = at(a), &pb = at(v), &pc = at(c);
    for (std::size_t p = next_[c]; p != a; p = next_[p]) {
      const glm::dvec2& x = at(p);
      if (x == pa || x == pb || x == pc) continue;
      if (orient2d(pa, pb, x) >= 0.0 && orient2d(pb, pc, x) >= 0.0 && orient2d(pc, pa, x) >= 0.0)
        return false;
    }
    return true;
  }

  // The vertex to remove when no ear exists: a collinear one if any (no area
  // lost), else the most convex corner.
  std::size_t least_bad_vertex(std::size_t v) const {
    std::size_t best = v;
    double best_turn = -1e300;
    for (std::size_t k = 0; k < remaining_; ++k, v = next_[v]) {
      const double t = turn(v);
      if (t == 0.0) return v;
      if (t > best_turn) best_turn = t, best = v;
    }
    return best;
  }

  const std::vector<glm::dvec2>& q_;
  const std::vector<std::uint32_t>& idx_;
  std::vector<std::size_t> prev_, next_;
  std::size_t remaining_;
};

// Ear clipping is O(n^2); beyond this many vertices a polygon is fanned.
constexpr std::size_t kMaxEarClipVertices = 20000;

}  // namespace

// Four turns each under pi that all go one way can only sum to 2 pi.
bool quad_is_convex(std::span<const glm::dvec3, 4> p, const glm::dvec3& n) {
  for (int i = 0; i < 4; ++i) {
    const glm::dvec3 &a = p[(i + 3) % 4], &b = p[i], &c = p[(i + 1) % 4];
    if (!(glm::dot(glm::cross(b - a, c - b), n) > 0.0)) return false;
  }
  return true;
}

std::size_t triangulate_polygon(std::span<const glm::dvec3> all, const glm::dvec3& normal,
                                std::vector<std::uint32_t>& out) {
  const std::span<const glm::dvec3> pts = all.first(open_point_count(all));
  if (pts.size() < 3) return 0;
  if (pts.size() == 3) {
    emit(out, 0, 1, 2);
    return 1;
  }
  if (pts.size() == 4 && quad_is_convex(pts.first<4>(), normal)) {
    emit(out, 0, 1, 2);
    emit(out, 0, 2, 3);
    return 2;
  }
  thread_local std::vector<std::uint32_t> idx;
  idx.clear();  // vertices without consecutive repeats
  for (std::uint32_t i = 0; i < pts.size(); ++i)
    if (idx.empty() || pts[i] != pts[idx.back()]) idx.push_back(i);
  while (idx.size() > 1 && pts[idx.back()] == pts[idx.front()]) idx.pop_back();
  if (idx.size() < 3) return 0;
  if (normal == glm::dvec3(0.0) || idx.size() > kMaxEarClipVertices || polygon_is_convex(pts, normal))
    return fan(idx, out);
  thread_local std::vector<glm::dvec2> q;
  project_polygon(pts, normal, q);
  return EarClipper(q, idx).run(out);
}

}  // namespace pv
