// The CPU reference renderer: BVH ray casting and the shared Phong function.
#include "reference/reference_renderer.hpp"

#include <algorithm>
#include <atomic>
#include <thread>

#include <glm/geometric.hpp>

#include "geometry/face_normals.hpp"
#include "geometry/triangulate.hpp"
#include "reference/bvh.hpp"
#include "reference/shadow_rays.hpp"

namespace pv {

struct SceneRaycaster::Impl {
  TriangleBvh bvh;
  std::vector<std::vector<glm::dvec3>> normals;  // [object][face], unit or zero
  std::vector<std::int64_t> face_base;           // global id of each object's face 0
};

namespace {

// Every face cut into the triangles that the GL path draws.
std::vector<BvhTriangle> scene_triangles(const Scene& scene,
                                         const std::vector<std::vector<glm::dvec3>>& normals) {
  std::vector<BvhTriangle> tris;
  std::vector<glm::dvec3> pts;
  std::vector<std::uint32_t> idx;
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const PolygonMesh& mesh = scene.objects[o].mesh;
    for (std::size_t f = 0; f < mesh.face_count(); ++f) {
      mesh.face_points(f, pts);
      idx.clear();
      triangulate_polygon(pts, normals[o][f], idx);
      for (std::size_t k = 0; k + 2 < idx.size(); k += 3)
        tris.push_back({pts[idx[k]], pts[idx[k + 1]], pts[idx[k + 2]], static_cast<std::uint32_t>(o),
                        static_cast<std::uint32_t>(f)});
    }
  }
  return tris;
}

}  // namespace

SceneRaycaster::SceneRaycaster(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  std::int64_t base = 0;
  for (const auto& obj : scene.objects) {
    std::vector<glm::dvec3> n;
    n.reserve(obj.mesh.face_count());
    for (const FaceNormal& fn : face_normals(obj.mesh, NormalMethod::NewellDouble))
      n.push_back(fn.degenerate ? glm::dvec3(0.0) : fn.normal);
    impl_->normals.push_back(std::move(n));
    impl_->face_base.push_back(base);
    base += static_cast<std::int64_t>(obj.mesh.face_count());
  }
  impl_->bvh = TriangleBvh(scene_triangles(scene, impl_->normals));
}

SceneRaycaster::~SceneRaycaster() = default;
SceneRaycaster::SceneRaycaster(SceneRaycaster&&) noexcept = default;
SceneRaycaster& SceneRaycaster::operator=(SceneRaycaster&&) noexcept = default;

std::optional<SurfaceHit> SceneRaycaster::intersect(const Ray& ray, double t_min, double t_max) const {
  const auto h = impl_->bvh.intersect(ray, t_min, t_max);
  if (!h) return std::nullopt;
  const BvhTriangle& tri = impl_->bvh.triangles()[h->triangle];
  return SurfaceHit{tri.object, tri.face, ray.origin + h->t * ray.direction, h->t};
}

std::optional<SurfaceHit> SceneRaycaster::intersect_skipping(const Ray& ray, double t_min, double t_max,
                                                             std::size_t object, std::size_t face) const {
  const FaceRef skip{static_cast<std::uint32_t>(object), static_cast<std::uint32_t>(face)};
  const auto h = impl_->bvh.intersect(ray, t_min, t_max, &skip);
  if (!h) return std::nullopt;
  const BvhTriangle& tri = impl_->bvh.triangles()[h->triangle];
  return SurfaceHit{tri.object, tri.face, ray.origin + h->t * ray.direction, h->t};
}

const glm::dvec3& SceneRaycaster::face_normal(std::size_t object, std::size_t face) const {
  return impl_->normals.at(object).at(face);
}

std::int64_t SceneRaycaster::global_face_id(std::size_t object, std::size_t face) const {
  return impl_->face_base.at(object) + static_cast<std::int64_t>(face);
}

std::size_t SceneRaycaster::triangle_count() const { return impl_->bvh.triangles().size(); }

std::pair<double, double> view_depth_range(const Camera& cam, const Ray& ray, bool honour_near_far) {
  if (!honour_near_far) return {0.0, 1e300};
  const double c = glm::dot(ray.direction, glm::normalize(cam.target - cam.eye));  // > 0 inside the frustum
  if (!(c > 0.0)) return {1.0, 0.0};  // empty range: no hit can be in front of the camera
  return {cam.near_plane / c, cam.far_plane / c};
}

ReferenceImage render_reference(const Scene& scene, int width, int height, const ReferenceOptions& opt) {
  const SceneRaycaster caster(scene);
  return render_reference(scene, caster, width, height, opt);
}

namespace {

void shade_row(const Scene& scene, const SceneRaycaster& caster, const Camera& cam,
               const ReferenceOptions& opt, int y, ReferenceImage& img) {
  for (int x = 0; x < img.width; ++x) {
    const std::size_t p = static_cast<std::size_t>(y) * img.width + x;
    const Ray ray = pixel_ray(cam, img.width, img.height, x + 0.5, y + 0.5);
    const auto [t0, t1] = view_depth_range(cam, ray, opt.honour_near_far);
    const auto hit = caster.intersect(ray, t0, t1);
    rgb I = scene.background;
    if (hit) {
      const PhongMaterial& m = scene.objects[hit->object].material;
      const std::vector<double> vis = light_visibility(scene, caster, *hit);  // empty: shadows off
      I = phong_shade(m, scene.lights, scene_lighting(scene), hit->point,
                      caster.face_normal(hit->object, hit->face), cam.eye, opt.terms, nullptr, vis);
      img.face_id[p] = caster.global_face_id(hit->object, hit->face);
    }
    img.linear[p] = glm::vec3(I);
    for (int c = 0; c < 3; ++c) img.rgb8[3 * p + c] = to_rgb8(I[c]);
  }
}

}  // namespace

ReferenceImage render_reference(const Scene& scene, const SceneRaycaster& caster, int width, int height,
                                const ReferenceOptions& opt) {
  ReferenceImage img;
  img.width = std::max(width, 0);
  img.height = std::max(height, 0);
  const std::size_t n = static_cast<std::size_t>(img.width) * img.height;
  img.linear.assign(n, glm::vec3(0.0f));
  img.rgb8.assign(3 * n, 0);
  img.face_id.assign(n, -1);
  if (n == 0) return img;
  const Camera cam = effective_camera(scene);
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = std::clamp(opt.threads > 0 ? opt.threads : hw, 1, img.height);
  std::atomic<int> next_row{0};
  auto worker = [&] {
    for (int y = next_row++; y < img.height; y = next_row++) shade_row(scene, caster, cam, opt, y, img);
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return img;
}

}  // namespace pv
