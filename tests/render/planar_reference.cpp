// The render tests' independent CPU evaluation and pixel comparison.
#include "planar_reference.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <glm/geometric.hpp>

#include "geometry/face_normals.hpp"
#include "lighting/phong.hpp"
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

PixelComparison compare_interiors(const PlanarReference& ref, const std::vector<std::uint8_t>& actual) {
  PixelComparison cmp;
  double sum_sq = 0;
  int channels = 0;
  for (int y = 1; y + 1 < ref.height; ++y) {
    for (int x = 1; x + 1 < ref.width; ++x) {
      const int id = ref.face_id[std::size_t(y) * ref.width + x];
      bool interior = true;
      for (int dy = -1; dy <= 1 && interior; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (ref.face_id[std::size_t(y + dy) * ref.width + x + dx] != id) interior = false;
      if (!interior) continue;
      ++cmp.compared;
      if (id >= 0) ++cmp.face_pixels;
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = (std::size_t(y) * ref.width + x) * 3 + c;
        const int e = std::abs(int(actual[i]) - int(ref.rgb8[i]));
        sum_sq += double(e) * e;
        ++channels;
        if (e > cmp.max_error) {
          cmp.max_error = e;
          cmp.worst_x = x;
          cmp.worst_y = y;
        }
      }
    }
  }
  cmp.rmse = channels ? std::sqrt(sum_sq / channels) : 0.0;
  return cmp;
}

std::string write_failure_images(const std::string& name, const PlanarReference& ref,
                                 const std::vector<std::uint8_t>& actual) {
  const std::filesystem::path dir(PV_TEST_OUT);
  std::filesystem::create_directories(dir);
  std::vector<std::uint8_t> diff(actual.size());
  for (std::size_t i = 0; i < diff.size(); ++i) {
    const int e = std::abs(int(actual[i]) - int(ref.rgb8[i]));
    diff[i] = static_cast<std::uint8_t>(std::min(255, e * 32));  // 8 levels saturate
  }
  const std::string base = (dir / name).string();
  write_png(base + "_actual.png", ref.width, ref.height, 3, actual.data());
  write_png(base + "_expected.png", ref.width, ref.height, 3, ref.rgb8.data());
  write_png(base + "_diff.png", ref.width, ref.height, 3, diff.data());
  return base + "_{actual,expected,diff}.png";
}

}  // namespace pv::test
