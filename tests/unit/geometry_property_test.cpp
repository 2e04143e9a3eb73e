// Property tests over random polygons (fixed seed): Newell's normal against
// a long-double reference, cyclic invariance, reversal; ear clipping areas.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "geometry/face_normals.hpp"
#include "geometry/orientation.hpp"
#include "geometry/uv_sphere.hpp"
#include "geometry/triangulate.hpp"
#include "../support/angles.hpp"

namespace pv {
namespace geometry_property_test {
namespace {

using P = std::vector<glm::dvec3>;

using test::angle;

struct Reference {
  glm::dvec3 normal;
  double condition;  // s^2 / |A|: how much rounding the area can amplify
};

// Newell's sum about the centroid in long double (64-bit mantissa).
Reference reference_normal(const P& p) {
  using L = long double;
  L c[3] = {0, 0, 0};
  for (const auto& q : p)
    for (int k = 0; k < 3; ++k) c[k] += static_cast<L>(q[k]) / p.size();
  L a[3] = {0, 0, 0}, s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& u = p[i];
    const auto& w = p[(i + 1) % p.size()];
    const L ux = u.x - c[0], uy = u.y - c[1], uz = u.z - c[2];
    const L wx = w.x - c[0], wy = w.y - c[1], wz = w.z - c[2];
    a[0] += uy * wz - uz * wy;
    a[1] += uz * wx - ux * wz;
    a[2] += ux * wy - uy * wx;
    s = std::max({s, std::fabs(ux), std::fabs(uy), std::fabs(uz)});
  }
  const L len = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return {glm::dvec3(double(a[0] / len), double(a[1] / len), double(a[2] / len)), double(s * s / len)};
}

// A random polygon: star-shaped about a centre far out, in a random tilted
// plane, with some noise out of plane and occasional repeated vertices.
P random_polygon(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 3 + static_cast<int>(rng() % 10);
  std::vector<double> ang(n);
  for (auto& a : ang) a = (u(rng) + 1.0) * M_PI;
  std::sort(ang.begin(), ang.end());
  const glm::dvec3 e1 = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
  const glm::dvec3 e2 = glm::normalize(glm::cross(e1, glm::dvec3(u(rng), u(rng), u(rng))));
  const glm::dvec3 centre = glm::dvec3(u(rng), u(rng), u(rng)) * std::pow(10.0, 4 * u(rng));
  const double size = std::pow(10.0, 3 * u(rng)), noise = (rng() % 4 == 0) ? 0.1 : 0.0;
  P p;
  for (int i = 0; i < n; ++i) {
    const double r = size * (0.3 + 0.7 * (u(rng) + 1.0) / 2);
    p.push_back(centre + r * (std::cos(ang[i]) * e1 + std::sin(ang[i]) * e2) +
                noise * size * u(rng) * glm::cross(e1, e2));
  }
  return p;
}

TEST(GeometryProperty, NewellAgainstLongDoubleRotationReversal) {
  std::mt19937_64 rng(12345);
  constexpr double eps = 2.220446049250313e-16;
  int checked = 0;
  for (int t = 0; t < 5000; ++t) {
    const P p = random_polygon(rng);
    const Reference ref = reference_normal(p);
    const FaceNormal n = polygon_normal(p);
    if (ref.condition > 1e8) continue;  // a near-degenerate draw (sorted angles bunched)
    ASSERT_FALSE(n.degenerate) << t;
    // Bound: each of n cross terms rounds by a few eps * s^2.
    const double bound = 32.0 * p.size() * eps * ref.condition;
    EXPECT_LE(angle(n.normal, ref.normal), bound) << t;
    P rot(p.begin() + 1, p.end());
    rot.push_back(p[0]);
    EXPECT_LE(angle(polygon_normal(rot).normal, n.normal), 2 * bound) << t;
    P rev(p.rbegin(), p.rend());
    EXPECT_LE(angle(polygon_normal(rev).normal, -n.normal), 2 * bound) << t;
    ++checked;
  }
  EXPECT_GT(checked, 4500);
}

// Area of a planar polygon (z = 0) by the shoelace formula.
double shoelace(const P& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto &u = p[i], &w = p[(i + 1) % p.size()];
    a += u.x * w.y - w.x * u.y;
  }
  return 0.5 * a;
}

// Even-odd rule: is q strictly inside the planar polygon p?
bool inside(const P& p, const glm::dvec3& q) {
  bool in = false;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    const auto &a = p[i], &b = p[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

TEST(GeometryProperty, EarClippingCoversRandomSimplePolygons) {
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int t = 0; t < 2000; ++t) {
    // Star-shaped about the origin (so simple), mostly concave, with an
    // inserted collinear midpoint and a repeated vertex now and then.
    const int n = 3 + static_cast<int>(rng() % 14);
    std::vector<double> ang(n);
    for (auto& a : ang) a = u(rng) * 2 * M_PI;
    std::sort(ang.begin(), ang.end());
    double gap = ang[0] + 2 * M_PI - ang[n - 1];  // an angular gap over pi would not be simple
    for (int i = 1; i < n; ++i) gap = std::max(gap, ang[i] - ang[i - 1]);
    if (gap >= 0.9 * M_PI) continue;
    P p;
    for (int i = 0; i < n; ++i) {
      const double r = 0.1 + u(rng);
      p.push_back({r * std::cos(ang[i]), r * std::sin(ang[i]), 0});
      if (rng() % 5 == 0) p.push_back(p.back());
    }
    if (rng() % 3 == 0) p.insert(p.begin() + 1, 0.5 * (p[0] + p[1]));
    const double area = shoelace(p);
    if (area < 1e-3) continue;
    std::vector<std::uint32_t> tri;
    triangulate_polygon(p, {0, 0, 1}, tri);
    double sum = 0;
    for (std::size_t k = 0; k < tri.size(); k += 3) {
      const P t3 = {p[tri[k]], p[tri[k + 1]], p[tri[k + 2]]};
      const double a = shoelace(t3);
      EXPECT_GE(a, -1e-15) << "inverted triangle, polygon " << t;
      sum += a;
      if (a > 1e-9) {
        EXPECT_TRUE(inside(p, (t3[0] + t3[1] + t3[2]) / 3.0)) << "outside, polygon " << t;
      }
    }
    EXPECT_NEAR(sum, area, 1e-12 * std::max(1.0, area)) << t;
  }
}

TEST(GeometryProperty, EarClippingInTiltedPlaneKeepsWinding) {
  // The L in the plane x = 3 seen along -x: ear clipping projects onto (y, z)
  // and keeps the winding, so every triangle's normal is the polygon's.
  const P l = {{3, 2, 1}, {3, 1, 1}, {3, 1, 2}, {3, 0, 2}, {3, 0, 0}, {3, 2, 0}};
  const FaceNormal n = polygon_normal(l);
  ASSERT_FALSE(n.degenerate);
  std::vector<std::uint32_t> tri;
  ASSERT_EQ(triangulate_polygon(l, n.normal, tri), 4u);
  double area = 0;
  for (std::size_t k = 0; k < tri.size(); k += 3) {
    const glm::dvec3 c = glm::cross(l[tri[k + 1]] - l[tri[k]], l[tri[k + 2]] - l[tri[k]]);
    EXPECT_GT(glm::dot(c, n.normal), 0.0);
    area += 0.5 * glm::length(c);
  }
  EXPECT_DOUBLE_EQ(area, 3.0);  // 2x2 square less a 1x1 notch
}

// The benchmark sphere: 2*slices*rings triangles, closed, outward, one
// component, and its volume approaches 4/3 pi from below as it is refined.
TEST(GeometryProperty, UvSphereIsClosedAndOutward) {
  for (auto [rings, slices] : {std::pair<std::size_t, std::size_t>{1, 3}, {5, 12}, {40, 80}}) {
    const PolygonMesh m = uv_sphere(rings, slices);
    EXPECT_EQ(m.face_count(), 2 * slices * rings);
    EXPECT_EQ(m.positions.size(), rings * slices + 2);
    const OrientationReport r = analyze_orientation(m);
    EXPECT_EQ(r.boundary_edges, 0u);
    EXPECT_EQ(r.inconsistent_edges, 0u);
    EXPECT_EQ(r.components, 1u);
    EXPECT_TRUE(r.closed_consistent_outward);
    std::vector<std::uint32_t> all(m.face_count());
    for (std::uint32_t f = 0; f < all.size(); ++f) all[f] = f;
    const double volume = signed_volume6(m, all) / 6;
    EXPECT_GT(volume, 0);
    EXPECT_LT(volume, 4.0 / 3.0 * std::numbers::pi);
    if (rings == 40) {
      EXPECT_NEAR(volume, 4.0 / 3.0 * std::numbers::pi, 0.02);  // inscribed: error O(1/rings^2)
    }
  }
}

}  // namespace
}  // namespace geometry_property_test
}  // namespace pv
