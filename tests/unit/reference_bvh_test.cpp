// The triangle BVH against brute force, and its watertightness on shared edges.
#include <gtest/gtest.h>

#include <random>

#include <glm/geometric.hpp>

#include "reference/bvh.hpp"
#include "reference/reference_renderer.hpp"

namespace pv {
namespace reference_bvh_test {
namespace {

TEST(ReferenceBvh, NearestHitMatchesBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<BvhTriangle> tris;
  for (std::uint32_t i = 0; i < 3000; ++i) {
    const glm::dvec3 c(U(rng), U(rng), U(rng));
    tris.push_back({c, c + 0.1 * glm::dvec3(U(rng), U(rng), U(rng)),
                    c + 0.1 * glm::dvec3(U(rng), U(rng), U(rng)), 0, i});
  }
  const TriangleBvh bvh(tris);
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const Ray r{glm::dvec3(U(rng), U(rng), 3.0),
                glm::normalize(glm::dvec3(0.3 * U(rng), 0.3 * U(rng), -1.0))};
    double best = 1e300;
    for (const auto& t : tris)
      if (auto h = intersect_triangle(r, t.a, t.b, t.c, 0.0, 1e300)) best = std::min(best, *h);
    const auto h = bvh.intersect(r, 0.0, 1e300);
    ASSERT_EQ(h.has_value(), best < 1e300) << "ray " << k;
    if (!h) continue;
    ++hits;
    EXPECT_EQ(h->t, best);
  }
  EXPECT_GT(hits, 500);
}

TEST(ReferenceBvh, RaysThroughSharedEdgesAndVerticesNeverFallThrough) {
  // A 16 x 16 grid of unit squares in z = 0, each cut along a diagonal, and
  // rays straight down through every vertex, edge midpoint and diagonal
  // midpoint; also slanted rays aimed at the same points.
  std::vector<BvhTriangle> tris;
  for (std::uint32_t j = 0; j < 16; ++j)
    for (std::uint32_t i = 0; i < 16; ++i) {
      const glm::dvec3 a(i, j, 0), b(i + 1, j, 0), c(i + 1, j + 1, 0), d(i, j + 1, 0);
      tris.push_back({a, b, c, 0, 2 * (16 * j + i)});
      tris.push_back({a, c, d, 0, 2 * (16 * j + i) + 1});
    }
  const TriangleBvh bvh(tris);
  for (int j = 1; j < 32; ++j)
    for (int i = 1; i < 32; ++i) {
      const glm::dvec3 target(0.5 * i, 0.5 * j, 0.0);
      for (const glm::dvec3 from :
           {glm::dvec3(0, 0, 5), glm::dvec3(0.37, -0.21, 3), glm::dvec3(-1.3, 2.9, 0.7)}) {
        const glm::dvec3 o = target + from;
        const Ray r{o, glm::normalize(target - o)};
        EXPECT_TRUE(bvh.intersect(r, 0.0, 1e300).has_value()) << "target " << target.x << "," << target.y;
      }
    }
}

TEST(ReferenceBvh, RaycasterReportsFaceAndNormal) {
  // A concave L-shaped hexagon (a fan from vertex 0 would be wrong for some
  // shapes): every ray into its area hits face 0 with N = +z.
  Scene s;
  SceneObject o;
  const std::vector<glm::dvec3> L{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  o.mesh.add_polygon(L);
  s.objects.push_back(std::move(o));
  const SceneRaycaster rc(s);
  for (const glm::dvec2 p : {glm::dvec2(0.5, 0.5), glm::dvec2(1.5, 0.5), glm::dvec2(0.5, 1.5)}) {
    const auto h = rc.intersect({glm::dvec3(p, 1.0), {0, 0, -1}});
    ASSERT_TRUE(h.has_value());
    EXPECT_EQ(h->face, 0u);
    EXPECT_NEAR(h->t, 1.0, 1e-15);
  }
  EXPECT_FALSE(rc.intersect({glm::dvec3(1.5, 1.5, 1.0), {0, 0, -1}}).has_value());  // the notch
  EXPECT_EQ(rc.face_normal(0, 0), glm::dvec3(0, 0, 1));
}

}  // namespace
}  // namespace reference_bvh_test
}  // namespace pv
