// Uploading meshes: indexed positions with a per-triangle normal buffer, or flat vertices.
#include "render/gpu_mesh.hpp"
#include "context/gl_context.hpp"
#include "gl/gl.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <memory>
#include <optional>
#include <unordered_map>
#include <utility>

#include <glm/vec2.hpp>

#include "geometry/face_cut.hpp"
#include "geometry/octahedral_normal.hpp"
#include "base/parallel.hpp"

namespace pv {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Texture units of the pulled draw's index and position views (0: the normals,
// 1 and 2: the shadow maps, 3: the coincident pass's depth).
constexpr GLint kCornerUnit = 4, kVertexUnit = 5;

// A float position relative to the origin, from a double (or a float equal to it).
template <typename P>
glm::vec3 relative(const P& p, const glm::dvec3& origin) {
  return glm::vec3(glm::dvec3(p) - origin);
}

// out[i] = relative(pos[i]) for i in [0, n).
void relative_positions(const glm::dvec3* pos, std::size_t n, const glm::dvec3& origin, glm::vec3* out) {
  in_two_halves(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) out[i] = relative(pos[i], origin);
    return true;
  });
}

// One Newell normal per triangle, as the flat buffer computes it (double), in
// the octahedral encoding (8 bytes instead of an RGBA32F texel's 16), for the
// triangles [0, n). pos: the double positions, or float copies equal to them.
template <typename P>
void triangle_normals(const P* pos, const std::uint32_t* idx, std::size_t n, glm::vec2* out) {
  in_two_halves(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t f = b; f < e; ++f)
      out[f] = encode_octahedral(triangle_normal(glm::dvec3(pos[idx[3 * f]]), glm::dvec3(pos[idx[3 * f + 1]]),
                                                 glm::dvec3(pos[idx[3 * f + 2]]))
                                     .normal);
    return true;
  });
}

// Whether every coordinate is exactly a float (binary PLY and STL data always
// are): then float copies, promoted back, give every double computation the same bits.
bool float_exact(const std::vector<glm::dvec3>& positions) {
  auto exact = [](double v) { return double(float(v)) == v; };
  return std::all_of(positions.begin(), positions.end(),
                     [&](const glm::dvec3& p) { return exact(p.x) && exact(p.y) && exact(p.z); });
}

// Fills the bound buffer of target with count T written by fill(out): straight
// into the driver's copy through a mapping (no CPU staging array), else, when the
// driver gives no mapping or loses its contents, through a CPU copy (fill's
// source must still be there when this returns).
template <typename T, typename Fill>
void fill_buffer(GLenum target, std::size_t count, Fill fill) {
  const auto bytes = GLsizeiptr(count * sizeof(T));
  glBufferData(target, bytes, nullptr, GL_STATIC_DRAW);
  if (T* dst = static_cast<T*>(
          glMapBufferRange(target, 0, bytes, GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT))) {
    fill(dst);
    if (glUnmapBuffer(target)) return;
  }
  std::vector<T> copy(count);
  fill(copy.data());
  glBufferData(target, bytes, copy.data(), GL_STATIC_DRAW);
}

// convert(src[i]) for every element, into an array of its own.
template <typename T, typename S, typename Convert>
std::unique_ptr<T[]> converted_copy(const S* src, std::size_t n, Convert convert) {
  auto out = std::make_unique_for_overwrite<T[]>(n);  // untouched until written
  for (std::size_t i = 0; i < n; ++i) out[i] = convert(src[i]);
  return out;
}

// Runs body(indices) on the contents of an index buffer: mapped for reading
// where the driver allows it, else read back into a CPU copy.
template <typename Body>
void read_index_buffer(GLuint buffer, std::size_t n, Body body) {
  glBindBuffer(GL_COPY_READ_BUFFER, buffer);
  const auto bytes = GLsizeiptr(n * sizeof(std::uint32_t));
  if (const auto* mapped = static_cast<const std::uint32_t*>(
          glMapBufferRange(GL_COPY_READ_BUFFER, 0, bytes, GL_MAP_READ_BIT))) {
    body(mapped);
    const bool intact = glUnmapBuffer(GL_COPY_READ_BUFFER);
    glBindBuffer(GL_COPY_READ_BUFFER, 0);
    if (!intact) throw GlContextError("the driver lost the index buffer while it was mapped");
    return;
  }
  std::vector<std::uint32_t> copy(n);
  glGetBufferSubData(GL_COPY_READ_BUFFER, 0, bytes, copy.data());
  glBindBuffer(GL_COPY_READ_BUFFER, 0);
  body(copy.data());
}

// Frees a vector's storage (clear() keeps it).
template <typename T>
void free_vector(std::vector<T>& v) {
  std::vector<T>().swap(v);
}

}  // namespace

GpuMesh::GpuMesh(const PolygonMesh& mesh, const glm::dvec3& origin, UploadTimings& timings,
                 const MeshUploadOptions& options)
    : faces_(mesh.face_count()), rgb32_allowed_(options.rgb32_positions), origin_(origin) {
  if (can_index(mesh)) {
    upload_indexed(mesh, timings);
    return;
  }
  // A polygon mesh goes up indexed as the consuming upload sends it, cut into
  // triangles that carry their polygon's normal; the mesh stays as it is.
  if (options.index_polygons && can_index_cut(mesh)) {
    const auto t_cut = std::chrono::steady_clock::now();
    CutTriangles cut;
    if (cut_faces(mesh, cut) && cut.count > 0) {
      timings.normals_ms += ms_since(t_cut);
      upload_indexed(mesh, timings, &cut);
      return;
    }
  }
  upload_flat(mesh, &timings);
}

GpuMesh::GpuMesh(PolygonMesh&& consumed, const glm::dvec3& origin, UploadTimings& timings,
                 const MeshUploadOptions& options, const WindowMapping* frame)
    : faces_(consumed.face_count()), rgb32_allowed_(options.rgb32_positions), origin_(origin) {
  PolygonMesh mesh = std::exchange(consumed, PolygonMesh{});  // freed here, whatever happens
  // A polygon mesh is cut into triangles first (geometry/face_cut.hpp), each
  // with its polygon's normal: then it goes up as a triangle mesh does.
  CutTriangles cut;
  if (!can_index(mesh)) {
    if (!can_index_cut(mesh)) {
      upload_flat(mesh, &timings);
      return;
    }
    // The frame's tests run as the faces are cut: what goes is never made.
    const auto t_test = std::chrono::steady_clock::now();
    std::optional<UndrawnTest> test;
    if (frame) test.emplace(mesh.positions.data(), mesh.positions.size(), origin_, *frame);
    timings.undrawn_ms += ms_since(t_test);
    const auto t_cut = std::chrono::steady_clock::now();
    if (!cut_faces(mesh, cut, test ? &*test : nullptr, &not_sent_)) {  // a face of fewer than 3 corners
      not_sent_ = {};
      cut = {};
      test.reset();
      upload_flat(mesh, &timings);
      return;
    }
    free_vector(mesh.face_indices);
    timings.normals_ms += ms_since(t_cut);
  }
  const auto t0 = std::chrono::steady_clock::now();
  // Mesa's llvmpipe zero-fills a GL buffer when it is made: each buffer is
  // resident whole from then on, however it is filled. The order below holds
  // the fewest CPU arrays at each buffer's making, each freed with its last use.
  free_vector(mesh.face_offsets);  // all triangles now: offsets 3f, known without them
  std::uint32_t* idx = cut.corners ? cut.corners.get() : mesh.face_indices.data();
  begin_indexed(cut.corners ? cut.count : mesh.face_indices.size() / 3);
  const std::size_t n = mesh.positions.size();
  // Exactly floats: float copies (half the size) stand for the doubles in every computation.
  std::unique_ptr<glm::vec3[]> floats;
  if (float_exact(mesh.positions)) {
    floats =
        converted_copy<glm::vec3>(mesh.positions.data(), n, [](const glm::dvec3& p) { return glm::vec3(p); });
    free_vector(mesh.positions);
  }
  if (frame && !cut.corners) {  // a polygon mesh's went as it was cut
    const auto t1 = std::chrono::steady_clock::now();
    not_sent_ = floats ? keep_possibly_drawn(floats.get(), n, origin_, idx, triangles_, *frame)
                       : keep_possibly_drawn(mesh.positions.data(), n, origin_, idx, triangles_, *frame);
    triangles_ = not_sent_.kept;
    timings.undrawn_ms += ms_since(t1);
    timings.upload_ms -= ms_since(t1);  // counted on its own, not as upload
  }
  // All left out, but GL buffers are not empty: a zero triangle, which draws nothing either.
  if (triangles_ == 0) {
    std::fill(idx, idx + 3, 0u);
    if (cut.normals) cut.normals[0] = encode_octahedral(glm::dvec3(0.0));
    triangles_ = not_sent_.kept = 1;
    if (not_sent_.back_faces) --not_sent_.back_faces;  // its kind is not recorded
    else if (not_sent_.no_centre) --not_sent_.no_centre;
  }
  if (cut.normals) {  // known: no index buffer to read back
    upload_normals(
        timings, [&](glm::vec2* out) { std::copy(cut.normals.get(), cut.normals.get() + triangles_, out); });
    cut.normals.reset();
    upload_indices(idx, 3 * triangles_);
    cut.corners.reset();
  } else {
    // The indices first, beside the positions alone; the normals read them back from the GPU.
    upload_indices(idx, 3 * triangles_);
    free_vector(mesh.face_indices);
    read_index_buffer(indices_.get(), 3 * triangles_, [&](const std::uint32_t* gpu_idx) {
      upload_normals(timings, [&](glm::vec2* out) {
        if (floats) triangle_normals(floats.get(), gpu_idx, triangles_, out);
        else triangle_normals(mesh.positions.data(), gpu_idx, triangles_, out);
      });
    });
  }
  // The relative float positions: the float copies in place (no second
  // array), the doubles written straight into the GL buffer, then freed.
  if (floats) {
    in_two_halves(n, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) floats[i] = relative(floats[i], origin_);
      return true;
    });
    upload_positions(n, [&](glm::vec3* out) { std::copy(floats.get(), floats.get() + n, out); });
  } else {
    upload_positions(n, [&](glm::vec3* out) { relative_positions(mesh.positions.data(), n, origin_, out); });
    free_vector(mesh.positions);
  }
  end_indexed(timings, t0);
}

namespace {

// Whether the buffer textures hold a normal per triangle, a texel per corner
// and three per vertex (the pulled draw), and every position is finite
// (otherwise the flat path, which collapses such faces).
bool fits_indexed(const PolygonMesh& mesh, std::size_t triangles) {
  GLint max_texels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_texels);
  const auto texels = std::size_t(max_texels);
  if (triangles == 0 || 3 * triangles > texels || 3 * mesh.positions.size() > texels) return false;
  return std::all_of(mesh.positions.begin(), mesh.positions.end(), [](const glm::dvec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  });
}

}  // namespace

bool GpuMesh::can_index(const PolygonMesh& mesh) {
  return all_triangles(mesh) && fits_indexed(mesh, mesh.face_count());
}

bool GpuMesh::can_index_cut(const PolygonMesh& mesh) {
  if (all_triangles(mesh)) return can_index(mesh);
  const std::size_t faces = mesh.face_count();
  for (std::size_t f = 0; f < faces; ++f)
    if (mesh.face_offsets[f + 1] - mesh.face_offsets[f] < 3) return false;
  return fits_indexed(mesh, mesh.face_indices.size() - 2 * faces);
}

void GpuMesh::upload_indexed(const PolygonMesh& mesh, UploadTimings& t, const CutTriangles* cut) {
  const auto t0 = std::chrono::steady_clock::now();
  begin_indexed(cut ? cut->count : faces_);
  const glm::dvec3* pos = mesh.positions.data();
  const std::uint32_t* idx = cut ? cut->corners.get() : mesh.face_indices.data();
  upload_positions(mesh.positions.size(),
                   [&](glm::vec3* out) { relative_positions(pos, mesh.positions.size(), origin_, out); });
  upload_normals(t, [&](glm::vec2* out) {
    if (cut) std::copy(cut->normals.get(), cut->normals.get() + triangles_, out);
    else triangle_normals(pos, idx, triangles_, out);
  });
  upload_indices(idx, 3 * triangles_);
  end_indexed(t, t0);
}

void GpuMesh::begin_indexed(std::size_t triangles) {
  triangles_ = triangles;
  indexed_vao_ = gl::make_vertex_array();
  positions_ = gl::make_buffer();
  indices_ = gl::make_buffer();
  normal_buffer_ = gl::make_buffer();
  GLuint tex = 0;
  glGenTextures(1, &tex);
  normal_texture_ = gl::Texture(tex);
}

// A buffer texture over buf with one format-sized texel per element.
static gl::Texture buffer_texture(GLuint buf, GLenum format) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_BUFFER, tex);
  glTexBuffer(GL_TEXTURE_BUFFER, format, buf);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  return gl::Texture(tex);
}

void GpuMesh::end_indexed(UploadTimings& t, std::chrono::steady_clock::time_point t0) {
  glBindVertexArray(0);
  // The lit passes pull their corners through these (shaders/lit.vert): no copy, views of the buffers.
  corner_texture_ = buffer_texture(indices_.get(), GL_R32UI);
  rgb32_positions_ = rgb32_allowed_ && gl::has_rgb32_buffer_textures();
  vertex_texture_ = buffer_texture(positions_.get(), rgb32_positions_ ? GL_RGB32F : GL_R32F);
  pull_vao_ = gl::make_vertex_array();  // no attributes: the vertex shader fetches its own
  PV_GL_CHECK("GpuMesh indexed upload");
  t.upload_ms += ms_since(t0);
}

template <typename Fill>
void GpuMesh::upload_positions(std::size_t n, Fill fill) {
  glBindVertexArray(indexed_vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, positions_.get());
  fill_buffer<glm::vec3>(GL_ARRAY_BUFFER, n, fill);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glBindVertexArray(0);
}

template <typename Fill>
void GpuMesh::upload_normals(UploadTimings& t, Fill fill) {
  const auto t1 = std::chrono::steady_clock::now();
  glBindBuffer(GL_TEXTURE_BUFFER, normal_buffer_.get());
  fill_buffer<glm::vec2>(GL_TEXTURE_BUFFER, triangles_, fill);
  glBindTexture(GL_TEXTURE_BUFFER, normal_texture_.get());
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RG32F, normal_buffer_.get());
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  t.normals_ms += ms_since(t1);
  t.upload_ms -= ms_since(t1);  // counted as normals, not upload
}

void GpuMesh::upload_indices(const std::uint32_t* indices, std::size_t n) {
  glBindVertexArray(indexed_vao_.get());
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get());
  fill_buffer<std::uint32_t>(GL_ELEMENT_ARRAY_BUFFER, n,
                             [&](std::uint32_t* out) { std::copy(indices, indices + n, out); });
  glBindVertexArray(0);
}

void GpuMesh::upload_flat(const PolygonMesh& mesh, UploadTimings* t) {
  auto t0 = std::chrono::steady_clock::now();
  FlatVertexBuffer flat;
  build_flat_vertex_buffer(mesh, origin_, flat);
  if (t) t->normals_ms += ms_since(t0);
  t0 = std::chrono::steady_clock::now();
  // Built later beside the indexed buffers (per-vertex or per-face shading),
  // it has its own count; the cut makes it the same one (geometry/face_cut.hpp).
  flat_triangles_ = flat.triangle_count();
  if (!indexed()) triangles_ = flat_triangles_;
  triangle_face_ = std::move(flat.triangle_face);
  flat_vao_ = gl::make_vertex_array();
  flat_vbo_ = gl::make_buffer();
  glBindVertexArray(flat_vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, flat_vbo_.get());
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(flat.vertices.size() * sizeof(FlatVertex)), flat.vertices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(FlatVertex),
                        reinterpret_cast<const void*>(offsetof(FlatVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(FlatVertex),
                        reinterpret_cast<const void*>(offsetof(FlatVertex, normal)));
  glVertexAttrib3f(2, 0.f, 0.f, 0.f);
  glBindVertexArray(0);
  PV_GL_CHECK("GpuMesh flat upload");
  if (t) t->upload_ms += ms_since(t0);
}

void GpuMesh::ensure_face_data(const PolygonMesh& mesh) {
  if (face_centroids_.size() == mesh.face_count()) return;
  face_normals_ = pv::face_normals(mesh);
  face_centroids_.resize(mesh.face_count());
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    glm::dvec3 c(0.0);
    const auto idx = mesh.face(f);
    for (auto i : idx) c += mesh.positions[i];
    face_centroids_[f] = idx.empty() ? c : c / static_cast<double>(idx.size());  // vertex average
  }
}

void GpuMesh::ensure_centroid_attribute(const PolygonMesh& mesh) {
  if (centroid_vbo_) return;
  ensure_face_data(mesh);
  std::vector<glm::vec3> per_vertex;
  per_vertex.reserve(flat_triangles_ * 3);
  for (auto f : triangle_face_) {
    const glm::vec3 c(face_centroids_[f] - origin_);
    per_vertex.insert(per_vertex.end(), {c, c, c});
  }
  centroid_vbo_ = gl::make_buffer();
  glBindVertexArray(flat_vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, centroid_vbo_.get());
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(per_vertex.size() * sizeof(glm::vec3)), per_vertex.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glBindVertexArray(0);
}

bool GpuMesh::draw_with_adjacency() {
  if (!indexed()) return false;
  if (!adjacency_vao_) {
    // Directed edge (a, b) -> the third vertex of its triangle, or a marker when used twice.
    constexpr std::uint32_t kShared = 0xffffffffu;
    std::unordered_map<std::uint64_t, std::uint32_t> opposite;
    // The triangles are read back from the index buffer: no CPU copy is kept for this rare pass.
    std::vector<std::uint32_t> triangles(3 * triangles_);
    glBindBuffer(GL_COPY_READ_BUFFER, indices_.get());
    glGetBufferSubData(GL_COPY_READ_BUFFER, 0, GLsizeiptr(triangles.size() * sizeof(std::uint32_t)),
                       triangles.data());
    glBindBuffer(GL_COPY_READ_BUFFER, 0);
    opposite.reserve(triangles.size());
    auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; };
    const std::uint32_t* t = triangles.data();
    for (std::size_t f = 0; f < triangles_; ++f)
      for (int k = 0; k < 3; ++k) {
        auto [it, inserted] =
            opposite.try_emplace(key(t[3 * f + k], t[3 * f + (k + 1) % 3]), t[3 * f + (k + 2) % 3]);
        if (!inserted) it->second = kShared;  // non-manifold or inconsistent: no neighbour
      }
    std::vector<std::uint32_t> adj(6 * triangles_);
    for (std::size_t f = 0; f < triangles_; ++f)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = t[3 * f + k], b = t[3 * f + (k + 1) % 3];
        const auto forward = opposite.find(key(a, b)), back = opposite.find(key(b, a));
        const bool neighbour =
            forward->second != kShared && back != opposite.end() && back->second != kShared;
        adj[6 * f + 2 * k] = a;
        adj[6 * f + 2 * k + 1] = neighbour ? back->second : a;  // a: no neighbour (the shader tests for it)
      }
    adjacency_vao_ = gl::make_vertex_array();
    adjacency_ = gl::make_buffer();
    glBindVertexArray(adjacency_vao_.get());
    glBindBuffer(GL_ARRAY_BUFFER, positions_.get());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, adjacency_.get());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(adj.size() * sizeof(std::uint32_t)), adj.data(),
                 GL_STATIC_DRAW);
  }
  glBindVertexArray(adjacency_vao_.get());
  glDrawElements(GL_TRIANGLES_ADJACENCY, GLsizei(triangles_ * 6), GL_UNSIGNED_INT, nullptr);
  return true;
}

void release_cpu_meshes(Scene& scene) {
  for (auto& o : scene.objects) o.mesh = PolygonMesh{};
}

// Triangles [first, end) in calls of `chunk`, each flushed after it is sent:
// llvmpipe bins a whole draw before rasterising it, so one call holds the
// binning memory of all its triangles, a chunk only a chunk's. A flush, not a
// finish: the next chunk is binned while the last one is rasterised. The
// size is the plan's (DriverProfile's draw chunks, chosen with
// bench/gl_frame_bench.cpp, BM_DrawChunks).
void draw_triangle_chunks(std::size_t first, std::size_t end, std::size_t chunk, bool pulled) {
  for (; first < end; first += chunk) {
    const std::size_t count = std::min(chunk, end - first);
    if (pulled)  // gl_VertexID counts from first: the corner's number in the mesh
      glDrawArrays(GL_TRIANGLES, GLint(first * 3), GLsizei(count * 3));
    else
      glDrawElements(GL_TRIANGLES, GLsizei(count * 3), GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(first * 3 * sizeof(std::uint32_t)));
    if (count < end - first) glFlush();
  }
}

void GpuMesh::draw(const PolygonMesh& mesh, ShadingFrequency shading, std::size_t chunk,
                   std::size_t max_triangles) {
  auto limit = [&](std::size_t count) { return max_triangles ? std::min(max_triangles, count) : count; };
  if (uses_normal_buffer(shading)) {
    const std::size_t n = limit(triangles_);
    GLint program = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    const GLint corners = glGetUniformLocation(GLuint(program), "u_corner_vertex");
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, normal_texture_.get());
    if (corners >= 0) {  // the lit passes: corners pulled by gl_VertexID, no gl_PrimitiveID
      glUniform1i(corners, kCornerUnit);
      glUniform1i(glGetUniformLocation(GLuint(program), "u_vertex_floats"), kVertexUnit);
      glActiveTexture(GL_TEXTURE0 + kCornerUnit);
      glBindTexture(GL_TEXTURE_BUFFER, corner_texture_.get());
      glActiveTexture(GL_TEXTURE0 + kVertexUnit);
      glBindTexture(GL_TEXTURE_BUFFER, vertex_texture_.get());
      glActiveTexture(GL_TEXTURE0);
      glBindVertexArray(pull_vao_.get());
    } else {  // a depth-only pass with its own vertex shader (the shadow maps): indexed
      glBindVertexArray(indexed_vao_.get());
    }
    draw_triangle_chunks(0, n, chunk, corners >= 0);
    return;
  }
  if (!flat_vao_) upload_flat(mesh, nullptr);
  if (shading == ShadingFrequency::Face) ensure_centroid_attribute(mesh);
  glBindVertexArray(flat_vao_.get());
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(limit(flat_triangles_) * 3));
}

}  // namespace pv
