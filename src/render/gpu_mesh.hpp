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

class SecondHalf;     // render/second_half.hpp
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

class GpuMesh {
 public:
  GpuMesh(const PolygonMesh& mesh, const glm::dvec3& origin, UploadTimings& timings);
  // The consuming upload: takes the mesh (leaving it empty) and frees it while
  // it goes up, so that the CPU mesh and the driver's copies are never both
  // held whole (README "Speed"). The GPU buffers are bit for bit those of the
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
          const WindowMapping* frame = nullptr);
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
  // Whether the pulled corners read a position as one RGB32F texel (GL 4.0 or
  // its extension) rather than three R32F ones (PV_PULL_RGB32).
  bool pulls_rgb32_positions() const { return rgb32_positions_; }
  // For tests and benchmarks: false makes later uploads use the three-texel
  // positions of a context without RGB32F buffer textures.
  static void allow_rgb32_positions(bool allowed);
  // For tests and benchmarks: false sends polygon meshes flat in the upload
  // that keeps the mesh (the consuming upload cuts them whatever).
  static void index_polygons_when_kept(bool indexed);
  // Triangles per draw call of the indexed draws, each call flushed (see
  // draw()); 0 restores the default. Frames drawn again and again (the
  // viewer) choose theirs from measured frames (render/draw_chunk_tuner.hpp)
  // unless a size is set here; a process's one frame of a large mesh goes
  // faster in larger chunks (render sets kSingleFrameDrawChunkTriangles above
  // kSingleFrameLargeTriangles; README "Speed").
  static constexpr std::size_t kDrawChunkTriangles = 16384;
  static constexpr std::size_t kSingleFrameDrawChunkTriangles = 65536;
  static constexpr std::size_t kSingleFrameLargeTriangles = 2'000'000;
  static void set_draw_chunk(std::size_t triangles);
  // The renderer's choice for repeated frames (render/draw_chunk_tuner.hpp),
  // ignored while set_draw_chunk holds a size of its own.
  static void use_tuned_draw_chunk(std::size_t triangles);
  static std::size_t draw_chunk();
  static bool draw_chunk_held();  // set_draw_chunk holds a size
  // Whether draw() with this shading still reads the CPU mesh (the flat representation is built from it).
  bool draws_from_cpu_mesh(ShadingFrequency s) const { return !uses_normal_buffer(s); }
  // Draws with the representation the shading frequency needs, building the
  // flat one (and per-face centroids) the first time it is asked for.
  // max_triangles: 0 draws all, otherwise at most that many (a warm-up draw).
  // split: a pulled draw of at least SecondHalf::min_triangles() hands its last
  // triangles (a little under half) to it. Returns how many the helper drew (0: all drawn here).
  std::size_t draw(const PolygonMesh& mesh, ShadingFrequency shading, std::size_t max_triangles = 0,
                   SecondHalf* split = nullptr);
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
  bool rgb32_positions_ = false;
  std::vector<std::uint32_t> triangle_face_;  // flat representation only
  std::vector<glm::dvec3> face_centroids_;
  std::vector<FaceNormal> face_normals_;
  glm::dvec3 origin_;
};

// Whether a frame with these effects draws anything from the scene's CPU
// meshes (a flat representation, the normals or edges overlay).
bool frame_reads_cpu_meshes(const std::vector<GpuMesh>& meshes, const Scene& scene, const EffectSet& effects);
// Whether no frame of this scene reads its CPU meshes once they are uploaded:
// every object goes up indexed, drawn per fragment, no normals or edges overlay.
bool upload_may_consume(const Scene& scene);
// Frees every object's CPU mesh (it is left empty, with no faces).
void release_cpu_meshes(Scene& scene);

}  // namespace pv
