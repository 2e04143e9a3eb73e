// The quick closed-surface proof: closed outward solids are proven; open,
// inconsistent, inward, non-manifold and bowtie meshes are not; the answer is
// the same on one thread and two and for any vertex-range size; and it never
// proves a mesh that the full orientation analysis does not find closed,
// consistent and outward.
#include <algorithm>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "geometry/closed_surface.hpp"
#include "geometry/orientation.hpp"
#include "geometry/uv_sphere.hpp"
#include "../render/mesh_builders.hpp"

namespace pv {
namespace geometry_closed_surface_test {
namespace {

// A regular tetrahedron's corners about centre c, faces counter-clockwise seen from outside.
PolygonMesh tetrahedron(const glm::dvec3& c = glm::dvec3(0.0)) {
  PolygonMesh m;
  m.positions = {c + glm::dvec3(1, 1, 1), c + glm::dvec3(1, -1, -1), c + glm::dvec3(-1, 1, -1),
                 c + glm::dvec3(-1, -1, 1)};
  const std::uint32_t f[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  for (const auto& t : f) m.add_face(t);
  return m;
}

void flip_all(PolygonMesh& m) {
  for (std::size_t f = 0; f < m.face_count(); ++f) test::flip_face(m, f);
}

// b's faces and vertices after a's; same: pairs (vertex of b, vertex of a) that are one vertex.
PolygonMesh join(const PolygonMesh& a, const PolygonMesh& b,
                 const std::vector<std::pair<std::uint32_t, std::uint32_t>>& same = {}) {
  PolygonMesh m = a;
  std::vector<std::uint32_t> to(b.positions.size());
  for (std::uint32_t v = 0; v < b.positions.size(); ++v) {
    const auto it = std::find_if(same.begin(), same.end(), [&](const auto& p) { return p.first == v; });
    if (it != same.end()) {
      to[v] = it->second;
    } else {
      to[v] = static_cast<std::uint32_t>(m.positions.size());
      m.positions.push_back(b.positions[v]);
    }
  }
  for (std::size_t f = 0; f < b.face_count(); ++f) {
    std::vector<std::uint32_t> idx;
    for (const std::uint32_t i : b.face(f)) idx.push_back(to[i]);
    m.add_face(idx);
  }
  return m;
}

// m mirrored by p -> 2 c - p (point) or by x -> 2 c.x - x (plane), faces
// reversed so that it stays outward (a mirror reverses windings).
PolygonMesh mirrored(PolygonMesh m, const glm::dvec3& c, bool plane_x) {
  for (auto& p : m.positions) p = plane_x ? glm::dvec3(2 * c.x - p.x, p.y, p.z) : 2.0 * c - p;
  flip_all(m);
  return m;
}

TEST(ClosedSurface, TetrahedronAndSphereAreProven) {
  const PolygonMesh t = tetrahedron();
  ASSERT_TRUE(analyze_orientation(t).closed_consistent_outward);  // the construction's claim, checked
  const ClosedSurfaceProof p = prove_closed_outward(t);
  EXPECT_TRUE(p.proven) << p.why_not;
  EXPECT_EQ(p.components, 1u);
  const ClosedSurfaceProof s = prove_closed_outward(uv_sphere(20, 40));
  EXPECT_TRUE(s.proven) << s.why_not;
  EXPECT_EQ(s.components, 1u);
}

TEST(ClosedSurface, InwardOpenAndInconsistentAreNot) {
  PolygonMesh inward = tetrahedron();
  flip_all(inward);
  const ClosedSurfaceProof a = prove_closed_outward(inward);
  EXPECT_FALSE(a.proven);
  EXPECT_NE(a.why_not.find("no positive volume"), std::string::npos) << a.why_not;

  PolygonMesh open = uv_sphere(6, 8);
  open.face_indices.resize(open.face_indices.size() - 3);
  open.face_offsets.pop_back();
  const ClosedSurfaceProof b = prove_closed_outward(open);
  EXPECT_FALSE(b.proven);
  EXPECT_NE(b.why_not.find("open, inconsistently oriented or not manifold"), std::string::npos) << b.why_not;

  PolygonMesh flipped = uv_sphere(6, 8);
  test::flip_face(flipped, 17);
  EXPECT_FALSE(prove_closed_outward(flipped).proven);

  PolygonMesh doubled = tetrahedron();  // a face used twice: its edges have three faces
  doubled.add_face(std::vector<std::uint32_t>{0, 1, 2});
  EXPECT_FALSE(prove_closed_outward(doubled).proven);
}

TEST(ClosedSurface, ComponentsEachNeedAPositiveVolume) {
  const PolygonMesh two = join(tetrahedron(), tetrahedron({5, 0, 0}));
  const ClosedSurfaceProof p = prove_closed_outward(two);
  EXPECT_TRUE(p.proven) << p.why_not;
  EXPECT_EQ(p.components, 2u);
  // A large outward solid and a small inward one: the total volume is positive, one component's is not.
  PolygonMesh small = tetrahedron({5, 0, 0});
  for (auto& q : small.positions) q = glm::dvec3(5, 0, 0) + 0.1 * (q - glm::dvec3(5, 0, 0));
  flip_all(small);
  const PolygonMesh mixed = join(uv_sphere(10, 20), small);
  EXPECT_GT(signed_volume6(mixed,
                           [&] {
                             std::vector<std::uint32_t> all(mixed.face_count());
                             std::iota(all.begin(), all.end(), 0u);
                             return all;
                           }()),
            0.0);
  const ClosedSurfaceProof q = prove_closed_outward(mixed);
  EXPECT_FALSE(q.proven);
  EXPECT_NE(q.why_not.find("no positive volume"), std::string::npos) << q.why_not;
}

TEST(ClosedSurface, VerticesAndEdgesSharedBySeparateSolidsAreNotProven) {
  // Two outward tetrahedra sharing one vertex (a bowtie: the second is the
  // first mirrored through its corner 0) or one edge (mirrored in the plane
  // x = 1 through its edge 0-1): each vertex fan there is two cycles. The
  // full analysis finds the bowtie closed and outward; the quick proof is
  // stricter there, never looser.
  const PolygonMesh t = tetrahedron();
  const PolygonMesh bowtie = join(t, mirrored(t, t.positions[0], false), {{0, 0}});
  ASSERT_EQ(bowtie.positions.size(), 7u);
  EXPECT_TRUE(analyze_orientation(bowtie).closed_consistent_outward);
  const ClosedSurfaceProof a = prove_closed_outward(bowtie);
  EXPECT_FALSE(a.proven);
  EXPECT_EQ(a.why_not, "is open, inconsistently oriented or not manifold at vertex 0");
  const PolygonMesh hinge = join(t, mirrored(t, glm::dvec3(1, 0, 0), true), {{0, 0}, {1, 1}});
  ASSERT_EQ(hinge.positions.size(), 6u);
  EXPECT_FALSE(analyze_orientation(hinge).closed_consistent_outward);  // a non-manifold edge
  EXPECT_FALSE(prove_closed_outward(hinge).proven);
}

TEST(ClosedSurface, FacesBeyondQuadsOrThatRepeatAVertexAreNotProven) {
  PolygonMesh pentagon = test::unit_cube();
  pentagon.add_face(std::vector<std::uint32_t>{0, 1, 2, 3, 4});
  EXPECT_EQ(prove_closed_outward(pentagon).why_not,
            "has faces of more than four corners (or fewer than three)");
  PolygonMesh repeat = tetrahedron();
  repeat.face_indices[5] = repeat.face_indices[4];
  EXPECT_EQ(prove_closed_outward(repeat).why_not,
            "has a face that repeats a vertex or names a missing one (face 1)");
  PolygonMesh quad_repeat =
      test::unit_cube();  // face 2's last corner is its second: not consecutive, still refused
  quad_repeat.face_indices[quad_repeat.face_offsets[2] + 3] =
      quad_repeat.face_indices[quad_repeat.face_offsets[2] + 1];
  EXPECT_EQ(prove_closed_outward(quad_repeat).why_not,
            "has a face that repeats a vertex or names a missing one (face 2)");
  EXPECT_FALSE(prove_closed_outward(PolygonMesh{}).proven);
}

TEST(ClosedSurface, QuadMeshesAreProvenOrNotAsTriangleMeshesAre) {
  const ClosedSurfaceProof c = prove_closed_outward(test::unit_cube());
  EXPECT_TRUE(c.proven) << c.why_not;
  EXPECT_EQ(c.components, 1u);
  // A cube and a tetrahedron in one mesh: quads and triangles.
  const ClosedSurfaceProof both = prove_closed_outward(join(test::unit_cube(), tetrahedron({5, 0, 0})));
  EXPECT_TRUE(both.proven) << both.why_not;
  EXPECT_EQ(both.components, 2u);
  PolygonMesh inward = test::unit_cube();
  flip_all(inward);
  EXPECT_NE(prove_closed_outward(inward).why_not.find("no positive volume"), std::string::npos);
  PolygonMesh flipped = test::unit_cube();
  test::flip_face(flipped, 3);
  EXPECT_NE(prove_closed_outward(flipped).why_not.find("open, inconsistently oriented or not manifold"),
            std::string::npos);
  PolygonMesh open = test::unit_cube();
  open.face_indices.resize(open.face_indices.size() - 4);
  open.face_offsets.pop_back();
  EXPECT_FALSE(prove_closed_outward(open).proven);
}

TEST(ClosedSurface, AQuadDrawnAsOneTriangleIsNotProven) {
  // The cube's faces, its corners moved so that face 2 folds over seen along its
  // normal: the ear clipper keeps one of its halves, a hole in the surface drawn.
  PolygonMesh m = test::unit_cube();
  m.positions = {{0.049, 0.536, 0.140},  {1.236, 0.166, -0.137}, {0.188, 1.586, 0.128},
                 {0.719, 1.185, -0.154}, {0.508, -0.567, 1.887}, {0.459, -0.198, 1.824},
                 {-0.070, 1.163, 1.896}, {0.742, 1.066, 1.972}};
  const ClosedSurfaceProof p = prove_closed_outward(m);
  EXPECT_FALSE(p.proven);
  EXPECT_EQ(p.why_not,
            "has a quad drawn as fewer than two triangles (face 2: it folds over seen along its normal, or "
            "repeats a "
            "corner)");
}

TEST(ClosedSurface, AQuadsOtherCutCannotTurnTheVolumesSign) {
  // A pillow: the quad a b c d and the same quad reversed, d c b a, closed
  // along their four edges, c raised by h out of the others' plane. About
  // a, the first's fan (a, b, c), (a, c, d) adds 0; the second's, (d, c, b),
  // (d, b, a), adds det(d, c, b) = h: "positive". But each quad's other cut
  // changes the sum by det(b - a, c - a, d - a) = -h (by hand), so another
  // cut of the same faces encloses -h or 0: not proven.
  for (const double h : {0.25, 1e-3}) {
    PolygonMesh pillow;
    pillow.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, h}, {0, 1, 0}};
    pillow.add_face(std::vector<std::uint32_t>{0, 1, 2, 3});
    pillow.add_face(std::vector<std::uint32_t>{3, 2, 1, 0});
    const ClosedSurfaceProof p = prove_closed_outward(pillow);
    EXPECT_FALSE(p.proven) << h;
    EXPECT_NE(p.why_not.find("no positive volume"), std::string::npos) << p.why_not;
  }
}

// A sphere of 204,800 triangles, large enough for the two-thread passes.
const PolygonMesh& big_sphere() {
  static const PolygonMesh m = uv_sphere(320, 320);
  return m;
}

TEST(ClosedSurface, OneThreadAndTwoAndAnyRangeSizeAgree) {
  const PolygonMesh& s = big_sphere();
  ASSERT_GE(s.face_count(), 200000u);
  const PolygonMesh quads = test::quad_sphere(400, 520, 0.02);  // 208,000 faces
  ASSERT_GE(quads.face_count(), 200000u);
  for (const int shift :
       {9, 12, 16})  // ranges of at least a ring of 320 vertices: each face read a few times
    for (const bool threads : {false, true}) {
      const ClosedSurfaceProof p = prove_closed_outward(s, threads, shift);
      EXPECT_TRUE(p.proven) << shift << " " << threads << ": " << p.why_not;
      const ClosedSurfaceProof q = prove_closed_outward(quads, threads, shift);
      EXPECT_TRUE(q.proven) << "quads " << shift << " " << threads << ": " << q.why_not;
    }
  // Damage in both halves of the faces: the lowest bad vertex is named either way.
  PolygonMesh damaged = s;
  test::flip_face(damaged, damaged.face_count() - 1000);
  test::flip_face(damaged, 1000);
  const std::string serial = prove_closed_outward(damaged, false, 10).why_not;
  EXPECT_FALSE(serial.empty());
  EXPECT_EQ(prove_closed_outward(damaged, true, 10).why_not, serial);
  EXPECT_EQ(prove_closed_outward(damaged, true, 16).why_not, serial);
}

TEST(ClosedSurface, ScatteredFacesAreNotReadOverAndOver) {
  // Vertex numbers shuffled: every small vertex range touches faces all over the file.
  PolygonMesh m = uv_sphere(30, 60);
  std::vector<std::uint32_t> perm(m.positions.size());
  std::iota(perm.begin(), perm.end(), 0u);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(7));
  std::vector<glm::dvec3> moved(m.positions.size());
  for (std::size_t v = 0; v < perm.size(); ++v) moved[perm[v]] = m.positions[v];
  m.positions = moved;
  for (auto& i : m.face_indices) i = perm[i];
  EXPECT_EQ(prove_closed_outward(m, false, 2).why_not,
            "has its faces too scattered through the file for the quick check");
  EXPECT_TRUE(prove_closed_outward(m, false, 16).proven);  // one range: each face read once more
}

// Random damage to small spheres: whenever the quick proof holds, the full
// analysis (welded edges, union-find over faces) finds the mesh closed,
// consistent and outward too; undamaged, both hold.
TEST(ClosedSurface, NeverProvesWhatTheFullAnalysisRejects) {
  std::mt19937 rng(11);
  int proven = 0, rejected = 0;
  for (int trial = 0; trial < 300; ++trial) {
    // Triangle spheres, and every third trial a sphere of quads (bumpy: not planar) with triangles at its
    // poles.
    PolygonMesh m = trial % 3 == 2 ? test::quad_sphere(3 + trial % 5, 4 + trial % 7, 0.1 * (trial % 2))
                                   : uv_sphere(3 + trial % 5, 4 + trial % 7);
    if (trial % 4 == 1) m = join(m, tetrahedron({4, 0, 0}));
    const int kind = trial % 6;
    std::uniform_int_distribution<std::size_t> face(0, m.face_count() - 1);
    if (kind == 1) test::flip_face(m, face(rng));
    if (kind == 2) {  // drop a face
      const std::size_t f = face(rng);
      const std::uint32_t b = m.face_offsets[f], e = m.face_offsets[f + 1];
      m.face_indices.erase(m.face_indices.begin() + b, m.face_indices.begin() + e);
      m.face_offsets.erase(m.face_offsets.begin() + std::ptrdiff_t(f) + 1);
      for (std::size_t g = f + 1; g < m.face_offsets.size(); ++g) m.face_offsets[g] -= e - b;
    }
    if (kind == 3) flip_all(m);
    if (kind == 4) {  // a face repeated
      const auto idx = m.face(face(rng));
      m.add_face(std::vector<std::uint32_t>(idx.begin(), idx.end()));
    }
    if (kind == 5) {  // one vertex index replaced by another: a pinch or a fold
      std::uniform_int_distribution<std::uint32_t> vertex(0, std::uint32_t(m.positions.size() - 1));
      m.face_indices[m.face_offsets[face(rng)] + 1] = vertex(rng);
    }
    const ClosedSurfaceProof p = prove_closed_outward(m, trial % 2 == 0, 2 + trial % 4);
    const OrientationReport full = analyze_orientation(m);
    if (p.proven) {
      ++proven;
      EXPECT_TRUE(full.closed_consistent_outward) << "trial " << trial;
    } else {
      ++rejected;
    }
    if (kind == 0) {
      EXPECT_TRUE(p.proven) << "trial " << trial << ": " << p.why_not;
    }
  }
  EXPECT_GT(proven, 40);
  EXPECT_GT(rejected, 150);
}

}  // namespace
}  // namespace geometry_closed_surface_test
}  // namespace pv
