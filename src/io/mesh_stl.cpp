// STL reader: binary when the size is exactly 84 + 50 * (the header's
// triangle count), ASCII when the text parses as solid/facet/endsolid; the
// word "solid" alone decides nothing (binary headers often start with it).
#include <algorithm>
#include <span>
#include <vector>

#include "base/parallel.hpp"
#include "geometry/exact_weld.hpp"
#include "geometry/little_endian.hpp"
#include "geometry/prefault.hpp"
#include "io/mesh_import_detail.hpp"

namespace pv::mesh_detail {
namespace {

// Corners are welded while they are read (geometry/exact_weld.hpp), so the
// 3 corners of every triangle are never stored apart. Large files are read in
// two halves on two threads, each in pieces copied from the file
// (MappedInput::read); either way each position is numbered where it first
// appears in the file, as a serial weld would.
PolygonMesh parse_binary(std::string_view bytes, std::uint32_t n, const std::string& name,
                         const MappedInput* input, std::size_t two_thread_min) {
  check_counts(name, 0, 0, n, 3ull * n);
  PolygonMesh m;
  resize_prefaulted(m.face_indices, 3 * std::size_t(n));
  resize_prefaulted(m.face_offsets, std::size_t(n) + 1);
  for (std::size_t t = 0; t <= n; ++t) m.face_offsets[t] = static_cast<std::uint32_t>(3 * t);
  const bool two = use_two_threads(n, two_thread_min);
  const std::size_t mid = two ? n / 2 : n;
  ExactWelder<FloatBits> welder(3 * mid, 3 * (n - mid));
  const char* records = bytes.data() + 84;
  auto weld_part = [&](int part) {
    const auto weld = [&](const char* piece, std::size_t t0, std::size_t t1) {  // triangles t0 .. t1 - 1
      const char* c = piece + 12;  // the first corner, past the stored normal
      int k = 0;                   // c's corner in its record
      const auto next = [&] {
        const FloatBits b{plus_zero_bits(le32(c)), plus_zero_bits(le32(c + 4)), plus_zero_bits(le32(c + 8))};
        c += ++k < 3 ? 12 : 12 + 2 + 12;  // past the attribute word and the next stored normal
        k = k < 3 ? k : 0;
        return b;
      };
      welder.add(part, 3 * (t1 - t0), next, &m.face_indices[3 * t0]);
      return true;
    };
    for_each_record_piece(input, records, part == 0 ? 0 : mid, part == 0 ? mid : n, 50, weld);
  };
  run_two_parts(weld_part, two);
  const std::span<std::uint32_t> ids(m.face_indices);
  if (!welder.finish(m.positions, ids.first(3 * mid), ids.subspan(3 * mid), two, kMaxSceneVertices))
    check_counts(name, 0, kMaxSceneVertices + 1, 0);  // more distinct positions than the limit
  return m;
}

void expect(TextCursor& cur, std::string_view want) {
  cur.skip_space_and_comments();
  const std::string_view w = cur.word();
  if (w != want) cur.fail("expected '" + std::string(want) + "', got '" + std::string(w.substr(0, 40)) + "'");
}

// Corners are welded while they are read, as in the binary reader; the
// corner count is checked against the vertex limit, as if each corner were a
// vertex of its own (the limit on what the file may hold before welding).
PolygonMesh parse_ascii(std::string_view bytes, const std::string& name) {
  TextCursor cur(bytes, name);
  expect(cur, "solid");
  cur.next_line();  // the solid's name
  PolygonMesh m;
  ExactWelder<DoubleBits> welder(bytes.size() / 64, 0);  // a corner takes some 64 bytes of text
  for (;;) {
    cur.skip_space_and_comments();
    if (cur.at_end()) cur.fail("truncated: no 'endsolid'");
    const std::string_view w = cur.word();
    if (w == "endsolid") break;
    if (w != "facet") cur.fail("expected 'facet' or 'endsolid', got '" + std::string(w.substr(0, 40)) + "'");
    expect(cur, "normal");
    for (int k = 0; k < 3; ++k) cur.number("the facet normal");
    expect(cur, "outer");
    expect(cur, "loop");
    std::size_t corners = 0;
    for (;;) {
      cur.skip_space_and_comments();
      const std::string_view v = cur.word();
      if (v == "endloop") break;
      if (v != "vertex")
        cur.fail("expected 'vertex' or 'endloop', got '" + std::string(v.substr(0, 40)) + "'");
      const double x = cur.number("vertex x"), y = cur.number("vertex y"), z = cur.number("vertex z");
      check_face_size(name, cur.line(), corners + 1);
      check_counts(name, cur.line(), m.face_indices.size() + 1, m.face_offsets.size(),
                   m.face_indices.size() + 1);
      m.face_indices.push_back(welder.add(0, bits_of({x, y, z})));
      ++corners;
    }
    if (corners < 3) cur.fail("a facet needs at least 3 vertices, got " + std::to_string(corners));
    m.face_offsets.push_back(static_cast<std::uint32_t>(m.face_indices.size()));
    expect(cur, "endfacet");
  }
  welder.finish(m.positions, m.face_indices, {}, true);
  return m;
}

}  // namespace

PolygonMesh parse_stl(std::string_view bytes, const std::string& name, MappedInput* input,
                      std::size_t two_thread_min) {
  PolygonMesh m;
  const bool sized_binary =
      bytes.size() >= 84 && 84 + 50 * std::uint64_t(le32(bytes.data() + 80)) == bytes.size();
  std::size_t b = 0;
  while (b < bytes.size() && (bytes[b] == ' ' || bytes[b] == '\t' || bytes[b] == '\r' || bytes[b] == '\n'))
    ++b;
  const bool says_solid = bytes.substr(b, 5) == "solid";
  if (sized_binary) {
    m = parse_binary(bytes, le32(bytes.data() + 80), name, input, two_thread_min);
  } else if (says_solid && bytes.find('\0') == std::string_view::npos) {
    m = parse_ascii(bytes, name);
  } else if (bytes.size() >= 84) {
    const std::uint64_t n = le32(bytes.data() + 80);
    fail(name, 0,
         "binary STL header says " + std::to_string(n) + " triangles (" + std::to_string(84 + 50 * n) +
             " bytes) but the file has " + std::to_string(bytes.size()) + " bytes");
  } else {
    fail(name, 0, "not an STL file (too short for binary, no 'solid' for ASCII)");
  }
  return m;
}

}  // namespace pv::mesh_detail
