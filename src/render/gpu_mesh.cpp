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

#include <sys/mman.h>
#include <unistd.h>

#include <glm/vec2.hpp>

#include "geometry/face_cut.hpp"
#include "geometry/octahedral_normal.hpp"
#include "base/parallel.hpp"
#include "render/second_half.hpp"

namespace pv {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Triangles per indexed draw call (see GpuMesh::draw): set by the renderer's
// choice each frame, or held by set_draw_chunk.
std::size_t g_draw_chunk = GpuMesh::kDrawChunkTriangles;  // GpuMesh::set_draw_chunk
bool g_draw_chunk_set = false;  // set_draw_chunk with a size: use_tuned_draw_chunk then leaves it
// Texture units of the pulled draw's index and position views (0: the normals,
// 1 and 2: the shadow maps, 3: the coincident pass's depth).
constexpr GLint kCornerUnit = 4, kVertexUnit = 5;
bool g_rgb32_allowed = true;   // GpuMesh::allow_rgb32_positions
bool g_index_polygons = true;  // GpuMesh::index_polygons_when_kept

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

// Gives the whole pages of [begin, end) back to the system (they read as zeros after).
template <typename T>
void give_back_pages(const T* begin, const T* end) {
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const auto lo = (reinterpret_cast<std::uintptr_t>(begin) + page - 1) / page * page;
  const auto hi = reinterpret_cast<std::uintptr_t>(end) / page * page;
  if (hi > lo) ::madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_DONTNEED);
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

// convert(src[i]) for every element, giving src's pages back 4 MiB at a time
// as they are read (the copy and its source are never both held whole).
template <typename T, typename S, typename Convert>
std::unique_ptr<T[]> consuming_copy(const S* src, std::size_t n, Convert convert) {
  auto out = std::make_unique_for_overwrite<T[]>(n);  // untouched until written
  constexpr std::size_t step = (std::size_t(4) << 20) / sizeof(S);
  for (std::size_t b = 0; b < n; b += step) {
    const std::size_t e = std::min(n, b + step);
    for (std::size_t i = b; i < e; ++i) out[i] = convert(src[i]);
    give_back_pages(src + b, src + e);
  }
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

GpuMesh::GpuMesh(const PolygonMesh& mesh, const glm::dvec3& origin, UploadTimings& timings)
    : faces_(mesh.face_count()), origin_(origin) {
  if (can_index(mesh)) {
    upload_indexed(mesh, timings);
    return;
  }
  // A polygon mesh goes up indexed as the consuming upload sends it, cut into
  // triangles that carry their polygon's normal; the mesh stays as it is.
  if (g_index_polygons && can_index_cut(mesh)) {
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
                 const WindowMapping* frame)
    : faces_(consumed.face_count()), origin_(origin) {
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
  // the fewest CPU arrays at each buffer's making (README "Speed").
  free_vector(mesh.face_offsets);  // all triangles now: offsets 3f, known without them
  std::uint32_t* idx = cut.corners ? cut.corners.get() : mesh.face_indices.data();
  begin_indexed(cut.corners ? cut.count : mesh.face_indices.size() / 3);
  const std::size_t n = mesh.positions.size();
  // Exactly floats: float copies (half the size) stand for the doubles in every computation.
  std::unique_ptr<glm::vec3[]> floats;
  if (float_exact(mesh.positions)) {
    floats =
        consuming_copy<glm::vec3>(mesh.positions.data(), n, [](const glm::dvec3& p) { return glm::vec3(p); });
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
  // The relative float positions replace their source before the position
  // buffer is made: the float copies in place (no second array, and no hole of
  // given-back pages left in the heap for the frame's allocations to fault
  // back in: README "Speed"), the doubles through a consuming copy.
  auto rel = [&](const auto& p) { return relative(p, origin_); };
  std::unique_ptr<glm::vec3[]> positions;
  if (floats) {
    in_two_halves(n, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) floats[i] = rel(floats[i]);
      return true;
    });
    positions = std::move(floats);
  } else {
    positions = consuming_copy<glm::vec3>(mesh.positions.data(), n, rel);
  }
  free_vector(mesh.positions);
  upload_positions(n, [&](glm::vec3* out) { std::copy(positions.get(), positions.get() + n, out); });
  end_indexed(timings, t0);
}

void GpuMesh::allow_rgb32_positions(bool allowed) { g_rgb32_allowed = allowed; }

void GpuMesh::index_polygons_when_kept(bool indexed) { g_index_polygons = indexed; }

void GpuMesh::set_draw_chunk(std::size_t triangles) {
  g_draw_chunk_set = triangles != 0;
  g_draw_chunk = triangles ? triangles : kDrawChunkTriangles;
}

void GpuMesh::use_tuned_draw_chunk(std::size_t triangles) {
  if (!g_draw_chunk_set) g_draw_chunk = triangles;
}

std::size_t GpuMesh::draw_chunk() { return g_draw_chunk; }

bool GpuMesh::draw_chunk_held() { return g_draw_chunk_set; }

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
  rgb32_positions_ = g_rgb32_allowed && gl::has_rgb32_buffer_textures();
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

bool frame_reads_cpu_meshes(const std::vector<GpuMesh>& meshes, const Scene& scene,
                            const EffectSet& effects) {
  if (effects.normals_overlay || scene.render.show_edges) return true;
  // An indexed mesh drawn per fragment (also the shadow volumes' case) needs only its GPU buffers.
  return std::any_of(meshes.begin(), meshes.end(),
                     [&](const GpuMesh& m) { return m.draws_from_cpu_mesh(effects.shading); });
}

bool upload_may_consume(const Scene& scene) {
  return scene.render.shading == ShadingFrequency::Fragment && !scene.render.show_normals &&
         !scene.render.show_edges &&
         std::all_of(scene.objects.begin(), scene.objects.end(),
                     [](const SceneObject& o) { return GpuMesh::can_index_cut(o.mesh); });
}

void release_cpu_meshes(Scene& scene) {
  for (auto& o : scene.objects) o.mesh = PolygonMesh{};
}

// Triangles [first, end) in chunks, each flushed after it is sent: llvmpipe
// bins a whole draw before rasterising it, which held up to ~100 MiB for a
// 4M-triangle draw, against ~30 MiB in chunks (README "Speed"). A flush, not a
// finish: the next chunk is binned while the last one is rasterised (a
// quarter off the 4M and 10M frames, for 4-12 MiB more).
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

std::size_t GpuMesh::draw(const PolygonMesh& mesh, ShadingFrequency shading, std::size_t max_triangles,
                          SecondHalf* split) {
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
    // A large pulled draw: its last triangles on a second context beside this one.
    const std::size_t split_at =
        split && corners >= 0 && !max_triangles ? SecondHalf::split_point(n, g_draw_chunk) : n;
    if (split_at < n) {
      const PulledDraw rest{gl::Id(program),
                            normal_texture_.get(),
                            corner_texture_.get(),
                            vertex_texture_.get(),
                            kCornerUnit,
                            kVertexUnit,
                            split_at,
                            n - split_at,
                            g_draw_chunk};
      if (split->start(rest)) {
        draw_triangle_chunks(0, split_at, g_draw_chunk, true);
        if (split->finish()) return n - split_at;
        // The helper failed: the rest here, after the first ones, as one draw.
        draw_triangle_chunks(split_at, n, g_draw_chunk, true);
        return 0;
      }
    }
    draw_triangle_chunks(0, n, g_draw_chunk, corners >= 0);
    return 0;
  }
  if (!flat_vao_) upload_flat(mesh, nullptr);
  if (shading == ShadingFrequency::Face) ensure_centroid_attribute(mesh);
  glBindVertexArray(flat_vao_.get());
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(limit(flat_triangles_) * 3));
  return 0;
}

}  // namespace pv
