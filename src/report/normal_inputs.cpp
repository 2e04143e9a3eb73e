// Input classes for the normals bench: well-shaped, slivers by aspect ratio,
// far from the origin, a collinear first corner, concave, non-planar.
#include "report/normal_inputs.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

namespace pv {
namespace {

constexpr double kTau = 2.0 * std::numbers::pi;

struct Frame {  // a random plane: centre plus orthonormal u, v, n
  glm::dvec3 c, u, v, n;
  glm::dvec3 at(double x, double y, double z = 0.0) const { return c + x * u + y * v + z * n; }
};

class Gen {
 public:
  explicit Gen(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  glm::dvec3 unit() {
    std::normal_distribution<double> g;
    return glm::normalize(glm::dvec3(g(rng_), g(rng_), g(rng_)));
  }
  Frame frame(const glm::dvec3& centre) {
    Frame f;
    f.n = unit();
    f.u = glm::normalize(glm::cross(f.n, std::abs(f.n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    f.v = glm::cross(f.n, f.u);
    f.c = centre;
    return f;
  }
  glm::dvec3 near_origin() { return {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)}; }

 private:
  std::mt19937_64 rng_;
};

void push_face(FaceSet& s, const std::vector<glm::dvec3>& pts, int start) {
  for (std::size_t i = 0; i < pts.size(); ++i) s.points.push_back(pts[(i + start) % pts.size()]);
  s.offsets.push_back(static_cast<std::uint32_t>(s.points.size()));
}

// A triangle with angles not far from 60 degrees, circumradius about 1.
std::vector<glm::dvec3> well_shaped(Gen& g, const Frame& f) {
  std::vector<glm::dvec3> p;
  for (int k = 0; k < 3; ++k) {
    const double a = kTau * k / 3 + g.uniform(-0.3, 0.3), r = g.uniform(0.7, 1.0);
    p.push_back(f.at(r * std::cos(a), r * std::sin(a)));
  }
  return p;
}

// A convex n-gon inscribed in a unit circle (sorted random angles).
std::vector<glm::dvec3> convex_ngon(Gen& g, const Frame& f, int n, double bump) {
  std::vector<double> a(n);
  for (int k = 0; k < n; ++k) a[k] = kTau * (k + g.uniform(0.1, 0.9)) / n;
  std::vector<glm::dvec3> p;
  for (int k = 0; k < n; ++k) p.push_back(f.at(std::cos(a[k]), std::sin(a[k]), bump * g.uniform(-1, 1)));
  return p;
}

// Base 1, height 1 / aspect, apex over the base: longest edge / height ~ aspect.
std::vector<glm::dvec3> sliver(Gen& g, const Frame& f, double aspect) {
  const double s = g.uniform(0.5, 2.0), apex = g.uniform(0.1, 0.9);
  return {f.at(0, 0), f.at(s, 0), f.at(s * apex, s / aspect)};
}

// A star: alternate radii 1 and 0.35, so every other vertex is reflex.
std::vector<glm::dvec3> star(Gen& g, const Frame& f) {
  const int n = 2 * g.integer(3, 6);
  std::vector<glm::dvec3> p;
  for (int k = 0; k < n; ++k) {
    const double a = kTau * k / n, r = k % 2 ? 0.35 : 1.0;
    p.push_back(f.at(r * std::cos(a), r * std::sin(a)));
  }
  return p;
}

// A convex polygon whose second point is the midpoint of its first edge:
// the first corner is (nearly) collinear, the polygon is not.
std::vector<glm::dvec3> collinear_start(Gen& g, const Frame& f) {
  auto p = convex_ngon(g, f, g.integer(3, 6), 0.0);
  p.insert(p.begin() + 1, 0.5 * (p[0] + p[1]));
  return p;
}

}  // namespace

std::vector<FaceSet> normal_bench_inputs(int n) {
  Gen g(0x5eed5eedULL);
  std::vector<FaceSet> sets;
  // Faces start at a random vertex (the triangle method uses the first
  // corner), except where the class is about that corner.
  auto make = [&](std::string name, bool planar, auto&& face, bool rotate = true) {
    FaceSet s;
    s.name = std::move(name);
    s.planar = planar;
    for (int i = 0; i < n; ++i) push_face(s, face(), rotate ? g.integer(0, 11) : 0);
    sets.push_back(std::move(s));
  };
  make("triangles", true, [&] { return well_shaped(g, g.frame(g.near_origin())); });
  make("ngons", true, [&] { return convex_ngon(g, g.frame(g.near_origin()), g.integer(4, 12), 0.0); });
  make(
      "collinear-start", true, [&] { return collinear_start(g, g.frame(g.near_origin())); }, false);
  for (int k = 2; k <= 7; ++k) {
    make("sliver-1e" + std::to_string(k), true,
         [&] { return sliver(g, g.frame(g.near_origin()), std::pow(10.0, k + g.uniform(-0.5, 0.5))); });
  }
  for (int k = 3; k <= 7; ++k) {
    make("far-1e" + std::to_string(k), true,
         [&] { return well_shaped(g, g.frame(std::pow(10.0, k) * g.unit())); });
  }
  make("concave", true, [&] { return star(g, g.frame(g.near_origin())); });
  make("nonplanar", false, [&] { return convex_ngon(g, g.frame(g.near_origin()), g.integer(4, 8), 0.2); });
  return sets;
}

}  // namespace pv
