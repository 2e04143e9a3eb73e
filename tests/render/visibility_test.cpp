// The hard cases of visibility on OSMesa and EGL (docs/contract.md, Visibility):
// thin gaps at every distance, tiny and far-off scenes, extreme near/far ratios,
// coincident faces. Every face-interior pixel within 1 level of the references.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/geometric.hpp>

#include "backends.hpp"
#include "planar_reference.hpp"
#include "reference/image_compare.hpp"
#include "reference/probe.hpp"
#include "reference/reference_renderer.hpp"
#include "render/offscreen_render.hpp"

namespace pv {
namespace visibility_test {
namespace {

constexpr int kW = 96, kH = 96;

PhongMaterial matte(rgb diffuse) {
  PhongMaterial m;
  m.ambient = rgb(0.1);
  m.diffuse = diffuse;
  m.specular = rgb(0.3);
  m.shininess = 16;
  return m;
}

// A square of half-size h about centre c in the plane spanned by u and v (normal u x v).
SceneObject square(const std::string& name, glm::dvec3 c, glm::dvec3 u, glm::dvec3 v, double h, rgb colour) {
  SceneObject o;
  o.name = name;
  const std::array<glm::dvec3, 4> p{c - h * u - h * v, c + h * u - h * v, c + h * u + h * v,
                                    c - h * u + h * v};
  o.mesh.add_polygon(p);
  o.material = matte(colour);
  return o;
}

// Eye on +z of `target` at distance d; a light beside the eye.
Scene scene_at(glm::dvec3 target, double d, double near_plane, double far_plane) {
  Scene s;
  s.has_camera = true;
  s.camera.eye = target + glm::dvec3(0, 0, d);
  s.camera.target = target;
  s.camera.fov_y_deg = 60;
  s.camera.near_plane = near_plane;
  s.camera.far_plane = far_plane;
  s.background = rgb(0.3);
  PhongLight l;
  l.position = target + glm::dvec3(0.3 * d, 0.5 * d, d);
  l.ambient = rgb(0.3);
  s.lights.push_back(l);
  return s;
}

// Two parallel squares tilted 35 degrees about y, `gap` apart along their normal:
// the smaller one (red, in front) and a larger one (green) behind it.
void add_parallel_pair(Scene& s, glm::dvec3 centre, double d, double gap) {
  const double a = 35.0 * std::numbers::pi / 180.0;
  const glm::dvec3 u{std::cos(a), 0, -std::sin(a)}, v{0, 1, 0}, n = glm::cross(u, v);
  s.objects.push_back(square("back", centre, u, v, 0.45 * d, rgb(0.1, 0.8, 0.2)));
  s.objects.push_back(square("front", centre + gap * n, u, v, 0.22 * d, rgb(0.9, 0.1, 0.1)));
}

class Visibility : public ::testing::TestWithParam<OffscreenBackend> {
 protected:
  // The GPU image against the BVH reference (and, without coincident faces, the
  // planar one): no face-interior pixel more than 1 level off.
  OffscreenImage expect_exact(const Scene& s, const std::string& name, bool coincident = false) {
    OffscreenSession session(GetParam(), kW, kH);
    const OffscreenImage img = session.render(s);
    const ReferenceImage ref = render_reference(s, kW, kH);
    const ImageErrorStats st = compare_to_reference(ref, img.rgb8);
    if (!coincident) {  // the planar reference breaks exact ties by rounding: only for separated faces
      const test::PlanarReference planar = test::planar_reference(s, kW, kH);
      const test::PixelComparison cmp = test::compare_interiors(planar, img.rgb8);
      EXPECT_LE(cmp.max_error, 1) << name << " against the planar reference at (" << cmp.worst_x << ","
                                  << cmp.worst_y << ")";
    }
    std::string where;
    if (st.above_1 > 0) {
      test::PlanarReference as_planar{kW, kH, ref.rgb8,
                                      std::vector<int>(ref.face_id.begin(), ref.face_id.end())};
      where = test::write_failure_images(name + "_" + img.backend, as_planar, img.rgb8);
    }
    EXPECT_GT(st.pixels, std::size_t(kW * kH / 5)) << name << ": too few face-interior pixels";
    EXPECT_EQ(st.above_1, 0u) << name << " on " << img.backend << ": " << st.above_1
                              << " face-interior pixels more "
                              << "than 1 level off (worst " << st.max_error << " at " << st.worst_x << ","
                              << st.worst_y << "); images: " << where;
    std::printf("[ stats    ] %s on %s: %zu interior pixels, max error %d, %s\n", name.c_str(),
                img.backend.c_str(), st.pixels, st.max_error,
                img.stats.depth.setup.mapping == DepthMapping::Reversed ? "reversed" : "classic");
    return img;
  }
};

TEST_P(Visibility, ParallelFacesAGapOf1e4OfTheirDistanceFrom1To1e4) {
  for (double d : {1.0, 10.0, 100.0, 1e3, 1e4}) {
    Scene s = scene_at(glm::dvec3(0), d, 1e-3, 4 * d);
    add_parallel_pair(s, glm::dvec3(0), d, 1e-4 * d);
    const OffscreenImage img = expect_exact(s, "parallel_" + std::to_string(int(d)));
    EXPECT_EQ(img.stats.depth.setup.mapping, DepthMapping::Reversed) << "llvmpipe has glClipControl";
    EXPECT_EQ(img.stats.depth.setup.format, DepthFormat::Float32);
  }
}

TEST_P(Visibility, SceneAThousandthAcrossSeenFromAHundredth) {
  Scene s = scene_at(glm::dvec3(0.2, -0.1, 0.05), 1e-2, 1e-4, 1.0);
  add_parallel_pair(s, glm::dvec3(0.2, -0.1, 0.05), 1e-2, 1e-6);  // squares 1e-3 across (0.045 * 2e-2)
  expect_exact(s, "tiny_scene");
}

TEST_P(Visibility, GeometryAMillionUnitsFromTheOrigin) {
  const glm::dvec3 far_away{1e6, -1e6, 1e6};
  Scene s = scene_at(far_away, 3.0, 1e-3, 100.0);
  add_parallel_pair(s, far_away, 3.0, 3e-4);
  expect_exact(s, "far_from_origin");
}

TEST_P(Visibility, NearFarRatioOf1e7) {
  Scene s = scene_at(glm::dvec3(0), 50.0, 1e-3, 1e4);  // a near/far ratio of 1e7, 1e-4 of 50 apart
  add_parallel_pair(s, glm::dvec3(0), 50.0, 5e-3);
  expect_exact(s, "near_far_1e7");
}

// A plane tilted about x and y, so depth changes across it: its in-plane axes.
struct TiltedPlane {
  glm::dvec3 u, v;
  glm::dvec3 at(double x, double y) const { return x * u + y * v; }
};
TiltedPlane tilted() {
  const double a = 35.0 * std::numbers::pi / 180.0, b = 25.0 * std::numbers::pi / 180.0;
  const glm::dvec3 u{std::cos(a), 0, -std::sin(a)};
  const glm::dvec3 v =
      glm::normalize(glm::dvec3{std::sin(a) * std::sin(b), std::cos(b), std::cos(a) * std::sin(b)});
  return {u, glm::normalize(v - glm::dot(v, u) * u)};
}

// Red: a square as one polygon. Green: an overlapping region of the same plane as
// a fan of triangles about an off-centre point (other vertices, other rounding).
// Whichever is listed first shows wherever they overlap, on the GPU, the
// reference and the probe.
TEST_P(Visibility, CoincidentSquaresListedInEitherOrder) {
  const TiltedPlane pl = tilted();
  for (int run = 0; run < 3; ++run) {
    const bool red_first = run != 1;
    Scene s = scene_at(glm::dvec3(0), 3.0, 0.01, 100.0);
    s.render.msaa_samples = run == 2 ? 4 : 0;
    SceneObject red;
    red.name = "red";
    red.material = matte(rgb(0.9, 0.1, 0.1));
    red.mesh.add_polygon(std::array{pl.at(-1, -1), pl.at(1, -1), pl.at(1, 1), pl.at(-1, 1)});
    SceneObject green;
    green.name = "green";
    green.material = matte(rgb(0.1, 0.8, 0.2));
    const std::array<glm::dvec3, 5> ring{pl.at(-1.3, -0.7), pl.at(0.9, -1.2), pl.at(1.2, 0.8),
                                         pl.at(-0.4, 1.3), pl.at(-1.3, -0.7)};
    for (int k = 0; k < 4; ++k) green.mesh.add_polygon(std::array{pl.at(0.13, -0.21), ring[k], ring[k + 1]});
    s.objects = red_first ? std::vector{red, green} : std::vector{green, red};
    if (run == 2) {
      const OffscreenImage img = OffscreenSession(GetParam(), kW, kH).render(s);
      EXPECT_FALSE(img.stats.effects.coincident_priority) << "the pass compares pixels, not samples";
      EXPECT_NE(img.stats.effects.coincident_reason.find("multisampled"), std::string::npos);
      continue;
    }
    const OffscreenImage img =
        expect_exact(s, red_first ? "coincident_red_first" : "coincident_green_first", true);
    EXPECT_TRUE(img.stats.effects.coincident_priority) << img.stats.effects.coincident_reason;
    // The probe (and picking, which is the probe at a click) names object 0 where both overlap.
    const SceneRaycaster rc(s);
    for (int x : {36, 48, 60}) {
      for (int y : {36, 48, 60}) {
        const PixelProbe p = probe_pixel(s, rc, kW, kH, x, y);
        ASSERT_TRUE(p.hit.has_value());
        EXPECT_EQ(p.hit->object, 0u) << x << "," << y;
        const std::size_t i = 3 * (std::size_t(y) * kW + x);
        for (int c = 0; c < 3; ++c) EXPECT_LE(std::abs(int(img.rgb8[i + c]) - int(p.expected_rgb8[c])), 1);
      }
    }
  }
}

// One tilted triangle three times in one object (vertex order rotated; the last
// wound the other way, so it is lit from behind) and once more as a second
// object: face 0 of object 0 shows everywhere.
TEST_P(Visibility, DuplicatedTrianglesWithRotatedVertexOrder) {
  const TiltedPlane pl = tilted();
  Scene s = scene_at(glm::dvec3(0), 3.0, 0.01, 100.0);
  const glm::dvec3 a = pl.at(-1.5, -1.3), b = pl.at(1.5, -1.2), c = pl.at(0.1, 1.5);
  SceneObject o;
  o.name = "triangles";
  o.material = matte(rgb(0.2, 0.4, 0.9));
  o.mesh.add_polygon(std::array{a, b, c});
  o.mesh.add_polygon(std::array{b, c, a});
  o.mesh.add_polygon(std::array{c, b, a});
  SceneObject copy = o;
  copy.name = "copy";
  copy.material = matte(rgb(0.9, 0.8, 0.1));
  s.objects = {copy, o};
  std::swap(s.objects[0].mesh, s.objects[1].mesh);  // the copy's material first, then the original's
  OffscreenImage img = expect_exact(s, "duplicated_triangles", true);
  EXPECT_TRUE(img.stats.effects.coincident_priority);
  // Reversed winding first: the face seen from behind (ambient only) wins.
  s.objects[0].mesh = PolygonMesh();
  for (const auto& t : {std::array{c, b, a}, std::array{a, b, c}, std::array{b, c, a}})
    s.objects[0].mesh.add_polygon(t);
  img = expect_exact(s, "duplicated_triangles_back_first", true);
  const ReferenceImage ref = render_reference(s, kW, kH);
  EXPECT_EQ(ref.face_id[48 * kW + 48], 0) << "face 0 (seen from behind) wins in the reference";
}

// The classic mapping with a 24-bit buffer loses a gap of 0.005 at 50 (near 0.01, far 1e4):
// the check above can fail.
TEST_P(Visibility, ClassicFixedDepthLosesTheThinGap) {
  Scene s = scene_at(glm::dvec3(0), 50.0, 0.01, 1e4);
  add_parallel_pair(s, glm::dvec3(0), 50.0, 5e-3);
  OffscreenSession session(GetParam(), kW, kH);
  session.set_depth_format(DepthFormat::Fixed24);
  session.renderer().set_depth_mapping(DepthMapping::Classic);
  const OffscreenImage img = session.render(s);
  EXPECT_EQ(img.stats.depth.setup.format, DepthFormat::Fixed24);
  EXPECT_EQ(img.stats.depth.setup.mapping, DepthMapping::Classic);
  const ImageErrorStats st = compare_to_reference(render_reference(s, kW, kH), img.rgb8);
  // Below the buffer's resolution rounding decides: in this scene llvmpipe loses most of the front square.
  EXPECT_GT(st.above_1, std::size_t(kW * kH / 20)) << "the front square should fall behind at 24-bit classic";
  std::printf("[ stats    ] 24-bit classic, 0.005 apart at 50, near 0.01: %zu of %zu interior pixels wrong\n",
              st.above_1, st.pixels);
}

TEST_P(Visibility, WithoutClipControlFallsBackToClassicAndSaysSo) {
  Scene s = scene_at(glm::dvec3(0), 3.0, 0.01, 100.0);
  add_parallel_pair(s, glm::dvec3(0), 3.0, 0.1);
  OffscreenSession session(GetParam(), kW, kH);
  DriverProfile driver = session.renderer().driver();  // as in a context without glClipControl
  driver.clip_control = false;
  session.renderer().set_driver(driver);
  const OffscreenImage img = session.render(s);
  EXPECT_EQ(img.stats.depth.setup.mapping, DepthMapping::Classic);
  EXPECT_NE(img.stats.depth.note.find("glClipControl"), std::string::npos) << img.stats.depth.note;
  EXPECT_NE(depth_summary(img.stats.depth).find("classic"), std::string::npos);
  const ImageErrorStats st = compare_to_reference(render_reference(s, kW, kH), img.rgb8);
  EXPECT_GT(st.pixels, std::size_t(kW * kH / 5));
  EXPECT_EQ(st.above_1, 0u) << "a gap the classic mapping resolves still draws right";
}

TEST_P(Visibility, BackgroundIsRound255TimesTheColour) {
  for (int samples : {0, 4}) {
    Scene s = scene_at(glm::dvec3(0), 3.0, 0.01, 100.0);
    s.background = rgb(0.3, 0.5, 0.9);  // 76.5, 127.5, 229.5: round half up gives 77, 128, 230
    s.render.msaa_samples = samples;
    s.objects.push_back(square("small", glm::dvec3(0), {1, 0, 0}, {0, 1, 0}, 0.2, rgb(0.5)));
    OffscreenSession session(GetParam(), 32, 32);
    const OffscreenImage img = session.render(s);
    const std::array<int, 3> want{77, 128, 230};
    for (int c = 0; c < 3; ++c) EXPECT_EQ(want[c], int(to_rgb8(s.background[c])));
    for (int p : {0, 31, 32 * 31, 32 * 32 - 1})  // the corners
      for (int c = 0; c < 3; ++c) EXPECT_EQ(int(img.rgb8[3 * p + c]), want[c]) << "samples " << samples;
  }
}

PV_INSTANTIATE_ON_BOTH_BACKENDS(Visibility);

}  // namespace
}  // namespace visibility_test
}  // namespace pv
