// One object's geometry on the GPU. Triangle meshes with finite coordinates
// go up indexed: shared float positions plus one normal per triangle in a
// buffer texture (two floats, octahedral) that the fragment shader reads by
// triangle number; nothing of the mesh stays on the CPU side. So do polygon
// meshes of faces of three or more corners, cut into triangles (each with its
// polygon's normal). Other meshes, and per-vertex or per-face shading, use
// the flat vertex buffer.
#pragma once
#include <chrono>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/flat_vertex_buffer.hpp"
#include "geometry/undrawn_triangles.hpp"
#include "gl/handles.hpp"
#include "analysis/effects.hpp"
#include "scene/scene.hpp"

namespace pv {

struct CutTriangles;  // geometry/face_cut.hpp

// Draws triangles [first, end) of the bound pulled (glDrawArrays, gl_VertexID
// the corner) or indexed draw in calls of `chunk`, each flushed after it is
// sent but the last (render/gpu_mesh.cpp says why).
void draw_triangle_chunks(std::size_t first, std::size_t end, std::size_t chunk, bool pulled);

struct UploadTimings {
  double normals_ms = 0;  // face normals, triangulation, expansion (CPU)
  double upload_ms = 0;   // GL buffer creation and transfer
  double undrawn_ms = 0;  // finding the triangles a consuming upload leaves out (CPU)
};

// The upload's choices (analysis/frame_plan.hpp, UploadChoice).
struct MeshUploadOptions {
  bool index_polygons = true;   // the upload that keeps the mesh cuts polygon meshes (else flat); the
                                // consuming upload cuts them whatever
  bool rgb32_positions = true;  // one RGB32F texel per position where the context has them (GL 4.0
                                // or its extension), else three R32F ones
};

class GpuMesh {
 public:
  GpuMesh(const PolygonMesh& mesh, const glm::dvec3& origin, UploadTimings& timings,
          const MeshUploadOptions& options = {});
  // The consuming upload: takes the mesh (leaving it empty) and frees it while
  // it goes up, so that the CPU mesh and the driver's copies are never both
  // held whole. The GPU buffers are bit for bit those of the
  // upload above (but for a polygon mesh whose cut gives no triangle: there
  // flat, here one zero triangle): a polygon mesh is cut as the flat buffer cuts it (the same
  // triangles; against the flat buffer a colour may differ by one level, the
  // normal stored otherwise).
  // Only a frame that draws nothing from the CPU mesh may follow.
  // frame (the one frame to be drawn, through this mapping): the triangles it
  // draws no fragment of whatever its rounding are not uploaded
  // (geometry/undrawn_triangles.hpp); the others keep their order, so that
  // frame's image is the same, bit for bit, and no other frame may be drawn from it.
  GpuMesh(PolygonMesh&& consumed, const glm::dvec3& origin, UploadTimings& timings,
          const MeshUploadOptions& options = {}, const WindowMapping* frame = nullptr);
  // Whether the mesh goes up indexed as it is (triangles only, finite, within
  // the buffer texture's size); needs a current context.
  static bool can_index(const PolygonMesh& mesh);
  // Whether a mesh may go up indexed in either upload: a triangle mesh as
  // above, or a polygon mesh of faces of three or more corners, cut into triangles
  // that carry their polygon's normal (geometry/face_cut.hpp; a face that
  // cut_face refuses is cut as the flat buffer's general path draws it).
  static bool can_index_cut(const PolygonMesh& mesh);
  // True when the indexed representation exists: the per-fragment program
  // then reads normals from the buffer texture (PV_NORMAL_BUFFER).
  bool indexed() const { return indexed_vao_.get() != 0; }
  bool uses_normal_buffer(ShadingFrequency s) const { return indexed() && s == ShadingFrequency::Fragment; }
  // Whether the pulled corners read a position as one RGB32F texel rather
  // than three R32F ones (PV_PULL_RGB32).
  bool pulls_rgb32_positions() const { return rgb32_positions_; }
  // Draws with the representation the shading frequency needs, building the
  // flat one (and per-face centroids) the first time it is asked for. chunk:
  // triangles per call of the indexed draws (draw_triangle_chunks).
  // max_triangles: 0 draws all, otherwise at most that many (a warm-up draw).
  void draw(const PolygonMesh& mesh, ShadingFrequency shading, std::size_t chunk,
            std::size_t max_triangles = 0);
  // Draws the triangles with their edge neighbours (GL_TRIANGLES_ADJACENCY) for the
  // shadow volumes' silhouette test; false (nothing drawn) for a mesh that is not indexed.
  // A neighbour exists across an edge used by exactly two triangles in opposite directions.
  bool draw_with_adjacency();
  // Builds the world-space centroids and double normals the overlay reads.
  void ensure_face_data(const PolygonMesh& mesh);
  std::size_t triangle_count() const { return triangles_; }   // uploaded
  const UndrawnCount& not_sent() const { return not_sent_; }  // left out for the frame (its kept: uploaded)
  std::size_t face_count() const { return faces_; }
  const std::vector<glm::dvec3>& face_centroids() const { return face_centroids_; }  // after ensure_face_data
  const std::vector<FaceNormal>& face_normals() const { return face_normals_; }      // after ensure_face_data

 private:
  // A triangle mesh as it is, or (cut) a polygon mesh's triangles with their polygons' normals.
  void upload_indexed(const PolygonMesh& mesh, UploadTimings& t, const CutTriangles* cut = nullptr);
  // The indexed upload's steps. fill(out) writes the relative float positions;
  // P: glm::dvec3, or glm::vec3 copies equal to the doubles.
  void begin_indexed(std::size_t triangles);
  template <typename Fill>
  void upload_positions(std::size_t n, Fill fill);
  template <typename Fill>  // fill(out) writes one encoded normal per triangle
  void upload_normals(UploadTimings& t, Fill fill);
  void upload_indices(const std::uint32_t* indices, std::size_t n);
  void end_indexed(UploadTimings& t, std::chrono::steady_clock::time_point t0);
  void upload_flat(const PolygonMesh& mesh, UploadTimings* t);
  void ensure_centroid_attribute(const PolygonMesh& mesh);

  gl::VertexArray indexed_vao_, flat_vao_;
  gl::Buffer positions_, indices_, normal_buffer_, flat_vbo_, centroid_vbo_;
  gl::Texture normal_texture_, corner_texture_, vertex_texture_;  // views of normal, index, position buffers
  gl::VertexArray pull_vao_;                                      // the lit passes' draw: no attributes
  gl::VertexArray adjacency_vao_;
  gl::Buffer adjacency_;
  std::size_t triangles_ = 0;  // the indexed buffers' when they exist, else the flat one's
  std::size_t faces_ = 0;
  std::size_t flat_triangles_ = 0;  // the flat buffer's, once built
  UndrawnCount not_sent_;
  bool rgb32_allowed_ = true;  // MeshUploadOptions::rgb32_positions
  bool rgb32_positions_ = false;
  std::vector<std::uint32_t> triangle_face_;  // flat representation only
  std::vector<glm::dvec3> face_centroids_;
  std::vector<FaceNormal> face_normals_;
  glm::dvec3 origin_;
};

// Frees every object's CPU mesh (it is left empty, with no faces).
void release_cpu_meshes(Scene& scene);

}  // namespace pv
