// Building the flat-shaded vertex buffer: a parallel fast path for meshes of
// triangles (Newell in double), ear clipping for the other polygons.
#include "geometry/flat_vertex_buffer.hpp"

#include <algorithm>
#include <thread>

#include "geometry/triangulate.hpp"

namespace pv {
namespace {

bool all_triangles(const PolygonMesh& mesh) {
  const std::size_t nf = mesh.face_count();
  if (mesh.face_indices.size() != 3 * nf) return false;
  const std::uint32_t* off = mesh.face_offsets.data();
  for (std::size_t f = 0; f <= nf; ++f)
    if (off[f] != 3 * f) return false;
  return true;
}

// Faces [begin, end) of a triangle mesh: normal, then 3 vertices relative to
// the origin. A face with NaN/Inf coordinates collapses to the origin with a
// zero normal, so nothing non-finite reaches the GPU.
void triangles_range(const PolygonMesh& mesh, const glm::dvec3& origin, FlatVertexBuffer& out,
                     std::size_t begin, std::size_t end) {
  const std::uint32_t* idx = mesh.face_indices.data();
  const glm::dvec3* pos = mesh.positions.data();
  FlatVertex* v = out.vertices.data();
  for (std::size_t f = begin; f < end; ++f) {
    const glm::dvec3 &a = pos[idx[3 * f]], &b = pos[idx[3 * f + 1]], &c = pos[idx[3 * f + 2]];
    const FaceNormal fn = triangle_normal(a, b, c);
    out.face_normals[f] = fn;
    out.triangle_face[f] = static_cast<std::uint32_t>(f);
    const glm::vec3 n(fn.normal);
    if (fn.non_finite) {
      for (int k = 0; k < 3; ++k) v[3 * f + k] = {glm::vec3(0.0f), n};
      continue;
    }
    v[3 * f] = {glm::vec3(a - origin), n};
    v[3 * f + 1] = {glm::vec3(b - origin), n};
    v[3 * f + 2] = {glm::vec3(c - origin), n};
  }
}

void build_triangles(const PolygonMesh& mesh, const glm::dvec3& origin, FlatVertexBuffer& out) {
  const std::size_t nf = mesh.face_count();
  out.vertices.resize(3 * nf);  // a no-op when the buffer is rebuilt at the same size
  out.triangle_face.resize(nf);
  out.face_normals.resize(nf);
  const std::size_t threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 2);
  if (nf < 200000 || threads < 2) {
    triangles_range(mesh, origin, out, 0, nf);
    return;
  }
  const std::size_t mid = nf / 2;
  std::thread helper([&] { triangles_range(mesh, origin, out, mid, nf); });
  triangles_range(mesh, origin, out, 0, mid);
  helper.join();
}

void build_polygons(const PolygonMesh& mesh, const glm::dvec3& origin, FlatVertexBuffer& out,
                    NormalMethod method) {
  out.vertices.clear();
  out.triangle_face.clear();
  out.face_normals = face_normals(mesh, method);
  out.vertices.reserve(
      3 * (mesh.face_indices.size() - 2 * std::min(mesh.face_indices.size() / 2, mesh.face_count())));
  std::vector<glm::dvec3> pts;
  std::vector<std::uint32_t> tris;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const FaceNormal& fn = out.face_normals[f];
    if (fn.non_finite) continue;  // nothing non-finite is drawn
    mesh.face_points(f, pts);
    tris.clear();
    triangulate_polygon(pts, fn.normal, tris);
    const glm::vec3 n(fn.normal);
    for (std::size_t t = 0; t + 2 < tris.size(); t += 3) {
      for (int k = 0; k < 3; ++k) out.vertices.push_back({glm::vec3(pts[tris[t + k]] - origin), n});
      out.triangle_face.push_back(static_cast<std::uint32_t>(f));
    }
  }
}

}  // namespace

void build_flat_vertex_buffer(const PolygonMesh& mesh, const glm::dvec3& origin, FlatVertexBuffer& out,
                              NormalMethod method) {
  if (method == NormalMethod::NewellDouble && all_triangles(mesh)) build_triangles(mesh, origin, out);
  else build_polygons(mesh, origin, out, method);
}

}  // namespace pv
