// Writes the benchmark UV sphere (src/geometry/uv_sphere.cpp) as OBJ, binary
// PLY, binary STL or OFF, optionally with the two triangles of each band
// quad merged into one quad: the inputs of bench/bench_vs_f3d.py and
// bench/ab_binaries.py. stl-shuffled is the binary STL with its facets in a
// random order (a fixed seed: the same file each time), which the weld must
// read about as fast as the one in row order; stl-ascii the ASCII STL.
// Usage: pv_make_mesh TRIANGLES obj|ply|stl|stl-shuffled|stl-ascii|off PATH [quads]
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <cstring>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "geometry/uv_sphere.hpp"

namespace {

struct Writer {
  std::FILE* f;
  std::string buf;
  void flush() {
    std::fwrite(buf.data(), 1, buf.size(), f);
    buf.clear();
  }
  void put(std::string_view s) {
    buf.append(s);
    if (buf.size() > (1u << 20)) flush();
  }
  void raw(const void* p, std::size_t n) { put({static_cast<const char*>(p), n}); }
  void num(double v) {
    char s[32];
    const auto r = std::to_chars(s, s + sizeof s, v, std::chars_format::fixed, 6);
    put({s, static_cast<std::size_t>(r.ptr - s)});
  }
  void num(std::uint64_t v) {
    char s[24];
    const auto r = std::to_chars(s, s + sizeof s, v);
    put({s, static_cast<std::size_t>(r.ptr - s)});
  }
};

// Faces of the sphere: triangles, or the band's triangle pairs (a,b,c)(a,c,d) as quads a,b,c,d.
std::vector<std::vector<std::uint32_t>> faces_of(const pv::PolygonMesh& m, bool quads) {
  std::vector<std::vector<std::uint32_t>> out;
  out.reserve(m.face_count());
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const auto a = m.face(f);
    if (quads && f + 1 < m.face_count()) {
      const auto b = m.face(f + 1);
      if (a[0] == b[0] && a[2] == b[1]) {  // uv_sphere emits (a,b,c) then (a,c,d)
        out.push_back({a[0], a[1], a[2], b[2]});
        ++f;
        continue;
      }
    }
    out.emplace_back(a.begin(), a.end());
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr,
                 "usage: pv_make_mesh TRIANGLES obj|ply|stl|stl-shuffled|stl-ascii|off PATH [quads]\n");
    return 2;
  }
  const pv::PolygonMesh m = pv::uv_sphere_of_about(std::strtoull(argv[1], nullptr, 10));
  const std::string fmt = argv[2];
  const bool quads = argc > 4 && std::string(argv[4]) == "quads";
  const auto faces = faces_of(m, quads);
  Writer w{std::fopen(argv[3], "wb"), {}};
  if (!w.f) return 1;
  const auto vec = [&](const glm::dvec3& p, const char* pre) {
    w.put(pre);
    w.num(p.x);
    w.put(" ");
    w.num(p.y);
    w.put(" ");
    w.num(p.z);
    w.put("\n");
  };
  if (fmt == "obj") {
    for (const auto& p : m.positions) vec(p, "v ");
    for (const auto& f : faces) {
      w.put("f");
      for (auto i : f) w.put(" "), w.num(std::uint64_t(i) + 1);
      w.put("\n");
    }
  } else if (fmt == "off") {
    w.put("OFF\n");
    w.num(std::uint64_t(m.positions.size())), w.put(" "), w.num(std::uint64_t(faces.size())), w.put(" 0\n");
    for (const auto& p : m.positions) vec(p, "");
    for (const auto& f : faces) {
      w.num(std::uint64_t(f.size()));
      for (auto i : f) w.put(" "), w.num(std::uint64_t(i));
      w.put("\n");
    }
  } else if (fmt == "ply") {
    w.put("ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(m.positions.size()) +
          "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
          std::to_string(faces.size()) + "\nproperty list uchar int vertex_indices\nend_header\n");
    for (const auto& p : m.positions) {
      const float v[3] = {float(p.x), float(p.y), float(p.z)};
      w.raw(v, sizeof v);
    }
    for (const auto& f : faces) {
      const auto n = static_cast<unsigned char>(f.size());
      w.raw(&n, 1);
      for (auto i : f) {
        const auto k = static_cast<std::int32_t>(i);
        w.raw(&k, 4);
      }
    }
  } else if (fmt == "stl-ascii") {
    w.put("solid sphere\n");
    for (std::size_t f = 0; f < m.face_count(); ++f) {
      w.put("facet normal 0 0 0\nouter loop\n");
      for (auto i : m.face(f)) vec(m.positions[i], "vertex ");
      w.put("endloop\nendfacet\n");
    }
    w.put("endsolid sphere\n");
  } else if (fmt == "stl" || fmt == "stl-shuffled") {
    char header[80] = "binary STL: UV sphere";
    w.raw(header, 80);
    const auto n = static_cast<std::uint32_t>(m.face_count());
    w.raw(&n, 4);
    std::vector<std::size_t> order(m.face_count());
    std::iota(order.begin(), order.end(), std::size_t(0));
    if (fmt == "stl-shuffled") {
      std::mt19937_64 rng(20261225);
      std::shuffle(order.begin(), order.end(), rng);
    }
    for (const std::size_t f : order) {
      const float zero[3] = {0, 0, 0};
      w.raw(zero, 12);
      for (auto i : m.face(f)) {
        const glm::dvec3& p = m.positions[i];
        const float v[3] = {float(p.x), float(p.y), float(p.z)};
        w.raw(v, 12);
      }
      const std::uint16_t attr = 0;
      w.raw(&attr, 2);
    }
  } else {
    std::fprintf(stderr, "unknown format %s\n", fmt.c_str());
    return 2;
  }
  w.flush();
  return std::fclose(w.f) == 0 ? 0 : 1;
}
