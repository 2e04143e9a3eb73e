// Uploading meshes: indexed positions with a per-triangle normal buffer, or flat vertices.
#include "render/gpu_mesh.hpp"
#include "context/gl_context.hpp"
#include "gl/gl.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <thread>
#include <unordered_map>

#include <sys/mman.h>
#include <unistd.h>

#include <glm/vec2.hpp>

#include "geometry/octahedral_normal.hpp"

namespace pv {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Triangles per indexed draw call (see GpuMesh::draw).
constexpr std::size_t kDrawChunkTriangles = 16384;

bool all_triangles(const PolygonMesh& mesh) {
  const std::size_t nf = mesh.face_count();
  if (mesh.face_indices.size() != 3 * nf) return false;
  for (std::size_t f = 0; f <= nf; ++f)
    if (mesh.face_offsets[f] != 3 * f) return false;
  return true;
}

// Runs body(begin, end) over [0, n) on two threads when n is large.
template <typename Body>
void parallel_range(std::size_t n, Body body) {
  if (n < 200000 || std::thread::hardware_concurrency() < 2) return body(std::size_t(0), n);
  std::thread helper([&] { body(n / 2, n); });
  body(std::size_t(0), n / 2);
  helper.join();
}

// Float positions relative to the origin, written to out.
void relative_positions(const PolygonMesh& mesh, const glm::dvec3& origin, glm::vec3* out) {
  parallel_range(mesh.positions.size(), [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) out[i] = glm::vec3(mesh.positions[i] - origin);
  });
}

// One Newell normal per triangle, as the flat buffer computes it (double),
// written to n in the octahedral encoding (8 bytes instead of an RGBA32F texel's 16).
void triangle_normals(const PolygonMesh& mesh, glm::vec2* n) {
  const std::uint32_t* idx = mesh.face_indices.data();
  const glm::dvec3* pos = mesh.positions.data();
  parallel_range(mesh.face_count(), [&](std::size_t b, std::size_t e) {
    for (std::size_t f = b; f < e; ++f)
      n[f] = encode_octahedral(
          triangle_normal(pos[idx[3 * f]], pos[idx[3 * f + 1]], pos[idx[3 * f + 2]]).normal);
  });
}

// Allocates the bound buffer of target with bytes and maps it for writing:
// the data is computed straight into the driver's copy, with no CPU-side
// staging array. nullptr when the driver cannot map it.
template <typename T>
T* map_new_buffer(GLenum target, std::size_t count) {
  glBufferData(target, GLsizeiptr(count * sizeof(T)), nullptr, GL_STATIC_DRAW);
  return static_cast<T*>(glMapBufferRange(target, 0, GLsizeiptr(count * sizeof(T)),
                                          GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT));
}

// Copies indices into the bound element buffer. consumed (the same array):
// its pages are given back to the system as they are copied, then it is
// freed, so the CPU and the driver never hold the whole index list both.
void upload_indices(const std::vector<std::uint32_t>& indices, std::vector<std::uint32_t>* consumed) {
  std::uint32_t* dst =
      consumed ? map_new_buffer<std::uint32_t>(GL_ELEMENT_ARRAY_BUFFER, indices.size()) : nullptr;
  if (!dst) {
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
    return;
  }
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const std::uint32_t* src = indices.data();
  constexpr std::size_t kChunk = std::size_t(1) << 20;  // indices (4 MiB) per step
  for (std::size_t b = 0; b < indices.size(); b += kChunk) {
    const std::size_t e = std::min(indices.size(), b + kChunk);
    std::memcpy(dst + b, src + b, (e - b) * sizeof(std::uint32_t));
    const auto lo = (reinterpret_cast<std::uintptr_t>(src + b) + page - 1) / page * page;
    const auto hi = reinterpret_cast<std::uintptr_t>(src + e) / page * page;  // whole pages copied
    if (hi > lo) ::madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_DONTNEED);
  }
  std::vector<std::uint32_t>().swap(*consumed);
  // The CPU copy is gone: a mapping the driver lost cannot be refilled.
  if (!glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER))
    throw GlContextError("the driver lost the index buffer while it was mapped");
}

}  // namespace

GpuMesh::GpuMesh(const PolygonMesh& mesh, const glm::dvec3& origin, UploadTimings& timings,
                 std::vector<std::uint32_t>* consumed_indices)
    : faces_(mesh.face_count()), origin_(origin) {
  if (!upload_indexed(mesh, timings, consumed_indices)) upload_flat(mesh, &timings);
}

bool GpuMesh::upload_indexed(const PolygonMesh& mesh, UploadTimings& t,
                             std::vector<std::uint32_t>* consumed_indices) {
  GLint max_texels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_texels);
  if (!all_triangles(mesh) || mesh.face_count() == 0 || mesh.face_count() > std::size_t(max_texels))
    return false;
  if (!std::all_of(mesh.positions.begin(), mesh.positions.end(), [](const glm::dvec3& p) {
        return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
      }))
    return false;  // the flat path collapses such faces
  const auto t0 = std::chrono::steady_clock::now();
  triangles_ = mesh.face_count();
  indexed_vao_ = gl::make_vertex_array();
  positions_ = gl::make_buffer();
  indices_ = gl::make_buffer();
  glBindVertexArray(indexed_vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, positions_.get());
  glm::vec3* pos = map_new_buffer<glm::vec3>(GL_ARRAY_BUFFER, mesh.positions.size());
  if (pos) relative_positions(mesh, origin_, pos);
  if (!pos || !glUnmapBuffer(GL_ARRAY_BUFFER)) {  // no mapping: upload from a CPU copy
    std::vector<glm::vec3> copy(mesh.positions.size());
    relative_positions(mesh, origin_, copy.data());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(copy.size() * sizeof(glm::vec3)), copy.data(), GL_STATIC_DRAW);
  }
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glBindVertexArray(0);
  const auto t1 = std::chrono::steady_clock::now();
  normal_buffer_ = gl::make_buffer();
  glBindBuffer(GL_TEXTURE_BUFFER, normal_buffer_.get());
  glm::vec2* normals = map_new_buffer<glm::vec2>(GL_TEXTURE_BUFFER, mesh.face_count());
  if (normals) triangle_normals(mesh, normals);
  if (!normals || !glUnmapBuffer(GL_TEXTURE_BUFFER)) {
    std::vector<glm::vec2> copy(mesh.face_count());
    triangle_normals(mesh, copy.data());
    glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(copy.size() * sizeof(glm::vec2)), copy.data(), GL_STATIC_DRAW);
  }
  t.normals_ms += ms_since(t1);
  t.upload_ms -= ms_since(t1);  // counted as normals, not upload
  GLuint tex = 0;
  glGenTextures(1, &tex);
  normal_texture_ = gl::Texture(tex);
  glBindTexture(GL_TEXTURE_BUFFER, tex);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RG32F, normal_buffer_.get());
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  // Last: the normals above read the CPU indices, which a consuming upload frees here.
  glBindVertexArray(indexed_vao_.get());
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get());
  upload_indices(mesh.face_indices, consumed_indices);
  glBindVertexArray(0);
  PV_GL_CHECK("GpuMesh indexed upload");
  t.upload_ms += ms_since(t0);
  return true;
}

void GpuMesh::upload_flat(const PolygonMesh& mesh, UploadTimings* t) {
  auto t0 = std::chrono::steady_clock::now();
  FlatVertexBuffer flat;
  build_flat_vertex_buffer(mesh, origin_, flat);
  if (t) t->normals_ms += ms_since(t0);
  t0 = std::chrono::steady_clock::now();
  triangles_ = flat.triangle_count();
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
  per_vertex.reserve(triangles_ * 3);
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

bool upload_may_consume_indices(const Scene& scene) {
  return scene.render.shading == ShadingFrequency::Fragment && !scene.render.show_normals &&
         !scene.render.show_edges;
}

void release_cpu_meshes(Scene& scene) {
  for (auto& o : scene.objects) o.mesh = PolygonMesh{};
}

void GpuMesh::draw(const PolygonMesh& mesh, ShadingFrequency shading, std::size_t max_triangles) {
  const std::size_t n = max_triangles ? std::min(max_triangles, triangles_) : triangles_;
  if (uses_normal_buffer(shading)) {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, normal_texture_.get());
    glBindVertexArray(indexed_vao_.get());
    GLint program = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    const GLint face_base = glGetUniformLocation(GLuint(program), "u_face_base");
    // In chunks, each finished before the next is sent: llvmpipe bins a whole
    // draw before rasterising it, which held up to ~100 MiB for a 4M-triangle
    // draw, against ~30 MiB in chunks (README "Speed"), for no measured loss of time.
    for (std::size_t first = 0; first < n; first += kDrawChunkTriangles) {
      const std::size_t count = std::min(kDrawChunkTriangles, n - first);
      glUniform1i(face_base, GLint(first));  // gl_PrimitiveID counts from 0 in every draw call
      glDrawElements(GL_TRIANGLES, GLsizei(count * 3), GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(first * 3 * sizeof(std::uint32_t)));
      if (count < n - first) glFinish();
    }
    return;
  }
  if (!flat_vao_) upload_flat(mesh, nullptr);
  if (shading == ShadingFrequency::Face) ensure_centroid_attribute(mesh);
  glBindVertexArray(flat_vao_.get());
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(n * 3));
}

}  // namespace pv
