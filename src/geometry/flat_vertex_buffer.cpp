// Building the flat-shaded vertex buffer.
#include "geometry/flat_vertex_buffer.hpp"

#include "geometry/triangulate.hpp"

namespace pv {

void build_flat_vertex_buffer(const PolygonMesh& mesh, const glm::dvec3& origin, FlatVertexBuffer& out,
                              NormalMethod method) {
  out.vertices.clear();
  out.triangle_face.clear();
  out.face_normals = face_normals(mesh, method);
  std::vector<glm::dvec3> pts;
  std::vector<std::uint32_t> tris;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    mesh.face_points(f, pts);
    tris.clear();
    const FaceNormal& fn = out.face_normals[f];
    triangulate_polygon(pts, fn.normal, tris);
    const glm::vec3 n(fn.normal);
    for (std::size_t t = 0; t + 2 < tris.size(); t += 3) {
      for (int k = 0; k < 3; ++k) out.vertices.push_back({glm::vec3(pts[tris[t + k]] - origin), n});
      out.triangle_face.push_back(static_cast<std::uint32_t>(f));
    }
  }
}

}  // namespace pv
