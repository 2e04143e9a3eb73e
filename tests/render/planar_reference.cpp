// The render tests' independent CPU evaluation and pixel comparison.
#include "planar_reference.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <glm/geometric.hpp>

#include "geometry/face_normals.hpp"
#include "lighting/phong.hpp"
#include "reference/image_compare.hpp"
#include "render/png_write.hpp"

namespace pv::test {

namespace {

// Inside test for a convex polygon: the hit point is on the inner side of every edge.
bool inside_convex(const std::vector<glm::dvec3>& pts, const glm::dvec3& n, const glm::dvec3& p) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const glm::dvec3 a = pts[i], b = pts[(i + 1) % pts.size()];
    if (glm::dot(glm::cross(b - a, p - a), n) < 0.0) return false;
  }
  return true;
}

}  // namespace

PlanarReference planar_reference(const Scene& scene, int width, int height) {
  PlanarReference ref;
  ref.width = width;
  ref.height = height;
  ref.rgb8.assign(std::size_t(width) * height * 3, 0);
  ref.face_id.assign(std::size_t(width) * height, -1);
  const Camera cam = effective_camera(scene);
  const glm::dvec3 forward = glm::normalize(cam.target - cam.eye);
  std::vector<glm::dvec3> pts;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const Ray r = pixel_ray(cam, width, height, x + 0.5, y + 0.5);
      double best_t = INFINITY;
      int best_id = -1, id = 0;
      const SceneObject* best_obj = nullptr;
      glm::dvec3 best_n(0.0);
      for (const auto& o : scene.objects) {
        for (std::size_t f = 0; f < o.mesh.face_count(); ++f, ++id) {
          o.mesh.face_points(f, pts);
          const glm::dvec3 n = polygon_normal(pts).normal;
          const double denom = glm::dot(n, r.direction);
          if (denom == 0.0) continue;
          const double t = glm::dot(n, pts[0] - r.origin) / denom;
          const glm::dvec3 p = r.origin + t * r.direction;
          const double depth = glm::dot(p - cam.eye, forward);
          if (t <= 0 || t >= best_t || depth < cam.near_plane || depth > cam.far_plane) continue;
          if (!inside_convex(pts, n, p)) continue;
          best_t = t;
          best_id = id;
          best_obj = &o;
          best_n = n;
        }
      }
      const std::size_t i = std::size_t(y) * width + x;
      rgb I = scene.background;
      if (best_obj)
        I = phong_shade(best_obj->material, scene.lights, scene_lighting(scene),
                        r.origin + best_t * r.direction, best_n, cam.eye);
      ref.face_id[i] = best_id;
      for (int c = 0; c < 3; ++c) ref.rgb8[i * 3 + c] = to_rgb8(I[c]);
    }
  }
  return ref;
}

// The reference layer's mask and statistics (reference/image_compare), with
// the border rows and columns left out and background-only pixels counted.
static std::vector<std::uint8_t> interiors(const PlanarReference& ref) {
  const std::vector<std::int64_t> ids(ref.face_id.begin(), ref.face_id.end());
  std::vector<std::uint8_t> mask = interior_mask(ids, ref.width, ref.height, true);
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x)
      if (x == 0 || y == 0 || x + 1 == ref.width || y + 1 == ref.height)
        mask[std::size_t(y) * ref.width + x] = 0;
  return mask;
}

PixelComparison compare_interiors(const PlanarReference& ref, const std::vector<std::uint8_t>& actual) {
  const std::vector<std::uint8_t> mask = interiors(ref);
  const ImageErrorStats s = compare_rgb8(actual, ref.rgb8, mask, ref.width, ref.height);
  PixelComparison cmp;
  cmp.compared = int(s.pixels);
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i] && ref.face_id[i] >= 0) ++cmp.face_pixels;
  cmp.max_error = s.max_error;
  cmp.rmse = s.rmse;
  cmp.worst_x = s.worst_x;
  cmp.worst_y = s.worst_y;
  return cmp;
}

std::string write_failure_images(const std::string& name, const PlanarReference& ref,
                                 const std::vector<std::uint8_t>& actual) {
  const std::filesystem::path dir(PV_TEST_OUT);
  std::filesystem::create_directories(dir);
  const std::vector<std::uint8_t> diff =
      diff_image_rgb8(actual, ref.rgb8, interiors(ref), ref.width, ref.height);
  const std::string base = (dir / name).string();
  write_png(base + "_actual.png", ref.width, ref.height, 3, actual.data());
  write_png(base + "_expected.png", ref.width, ref.height, 3, ref.rgb8.data());
  write_png(base + "_diff.png", ref.width, ref.height, 3, diff.data());
  return base + "_{actual,expected,diff}.png";
}

}  // namespace pv::test
