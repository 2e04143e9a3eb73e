// Building the flat-shaded vertex buffer: parallel fast paths for meshes of
// triangles and of polygons that each give size - 2 triangles (cut as
// geometry/face_cut.hpp cuts them), the general path for the rest.
#include "geometry/flat_vertex_buffer.hpp"

#include <algorithm>

#include "geometry/face_cut.hpp"
#include "geometry/triangulate.hpp"
#include "base/parallel.hpp"

namespace pv {
namespace {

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
  in_two_halves(nf, [&](std::size_t begin, std::size_t end) {
    triangles_range(mesh, origin, out, begin, end);
    return true;
  });
}

// Writes one face's triangles from triangle t on, cut as cut_face cuts it;
// false when cut_face refuses the face (the mesh then takes the general path).
struct FaceWriter {
  const glm::dvec3& origin;
  FlatVertexBuffer& out;

  bool face(std::size_t f, std::size_t t, std::span<const glm::dvec3> pts) {
    thread_local std::vector<std::uint32_t> ears;
    FaceCut cut;
    if (!cut_face(pts, cut, ears)) return false;
    out.face_normals[f] = cut.normal;
    const glm::vec3 n(cut.normal.normal);
    for (std::size_t k = 0; k + 2 < pts.size(); ++k) out.triangle_face[t + k] = static_cast<std::uint32_t>(f);
    FlatVertex* v = out.vertices.data() + 3 * t;
    if (!cut.fanned) {
      for (std::size_t k = 0; k < ears.size(); ++k) v[k] = {glm::vec3(pts[ears[k]] - origin), n};
      return true;
    }
    const glm::vec3 first(pts[0] - origin);  // each corner's float position made once
    glm::vec3 last(pts[1] - origin);
    for (std::size_t i = 1; i + 1 < pts.size(); ++i, v += 3) {
      const glm::vec3 next(pts[i + 1] - origin);
      v[0] = {first, n};
      v[1] = {last, n};
      v[2] = {next, n};
      last = next;
    }
    return true;
  }
};

// Faces [begin, end) of a mesh whose every face has at least 3 corners:
// face f's triangles start at face_offsets[f] - 2f (each face before it gave
// its size - 2). False at the first face that needs the general path (a
// non-finite face, a polygon closed on its first vertex or with a repeated
// corner, an ear-clipped one that loses a corner).
bool fanned_faces_range(const PolygonMesh& mesh, const glm::dvec3& origin, FlatVertexBuffer& out,
                        std::size_t begin, std::size_t end) {
  const std::uint32_t* idx = mesh.face_indices.data();
  const std::uint32_t* off = mesh.face_offsets.data();
  const glm::dvec3* pos = mesh.positions.data();
  FaceWriter w{origin, out};
  FacePoints pts;
  for (std::size_t f = begin; f < end; ++f)
    if (!w.face(f, off[f] - 2 * f, pts.gather(pos, idx + off[f], off[f + 1] - off[f]))) return false;
  return true;
}

// Meshes whose faces all have 3 or more corners, in place on two threads;
// false (the buffer then half written) when a face needs the general path.
bool build_fanned_faces(const PolygonMesh& mesh, const glm::dvec3& origin, FlatVertexBuffer& out) {
  const std::size_t nf = mesh.face_count();
  const std::uint32_t* off = mesh.face_offsets.data();
  for (std::size_t f = 0; f < nf; ++f)
    if (off[f + 1] - off[f] < 3) return false;
  const std::size_t triangles = mesh.face_indices.size() - 2 * nf;
  out.vertices.resize(3 * triangles);
  out.triangle_face.resize(triangles);
  out.face_normals.resize(nf);
  return in_two_halves(nf, [&](std::size_t begin, std::size_t end) {
    return fanned_faces_range(mesh, origin, out, begin, end);
  });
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
  else if (method != NormalMethod::NewellDouble || !build_fanned_faces(mesh, origin, out))
    build_polygons(mesh, origin, out, method);
}

}  // namespace pv
