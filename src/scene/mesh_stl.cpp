// STL reader: binary when the size is exactly 84 + 50 * (the header's
// triangle count), ASCII when the text parses as solid/facet/endsolid; the
// word "solid" alone decides nothing (binary headers often start with it).
#include <cstring>

#include "scene/mesh_import_detail.hpp"
#include "scene/mesh_parallel.hpp"

namespace pv::mesh_detail {
namespace {

std::uint32_t le32(const char* p) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  return std::uint32_t(u[0]) | std::uint32_t(u[1]) << 8 | std::uint32_t(u[2]) << 16 |
         std::uint32_t(u[3]) << 24;
}

float lef32(const char* p) {
  const std::uint32_t u = le32(p);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// Corners are welded while they are read (a flat hash of bit patterns), so
// the 3 corners of every triangle are never stored apart. Triangles [t0, t1)
// go to welder; their indices are the welder's.
void weld_triangles(std::string_view bytes, std::size_t t0, std::size_t t1, PositionWelder& welder,
                    PolygonMesh& m, const std::string& name, ConsumedInput* consumed) {
  auto corner = [&](std::size_t t, int k) -> glm::dvec3 {
    const char* v = bytes.data() + 84 + 50 * t + 12 + 12 * k;  // past the stored normal
    return {lef32(v), lef32(v + 4), lef32(v + 8)};
  };
  constexpr std::size_t kAhead = 8;  // triangles whose slots are fetched ahead of their welding
  for (std::size_t t = t0; t < t1; ++t) {
    const char* rec = bytes.data() + 84 + 50 * t + 12;
    if (consumed && (t & 0xffff) == 0) consumed->release_before(rec);
    if (t + kAhead < t1)
      for (int k = 0; k < 3; ++k) welder.prefetch(corner(t + kAhead, k));
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = welder.add(corner(t, k));
      if (i == kMaxSceneVertices) check_counts(name, 0, std::uint64_t(i) + 1, 0);  // at most 1 past it
      m.face_indices[3 * t + std::size_t(k)] = i;
    }
    m.face_offsets[t + 1] = static_cast<std::uint32_t>(3 * t + 3);
  }
}

// Large files are welded in two halves on two threads, each with its own
// table; the upper half's positions are then welded into the lower half's
// table in their order, which gives the serial weld's positions and indices
// exactly (each position is numbered where it first appears in the file).
PolygonMesh parse_binary(std::string_view bytes, std::uint32_t n, const std::string& name,
                         ConsumedInput* consumed) {
  check_counts(name, 0, 0, n, 3ull * n);
  PolygonMesh m;
  m.positions.reserve(std::size_t(n) / 2 + 16);  // a closed triangle mesh has about n/2 vertices
  m.face_indices.resize(3 * std::size_t(n));
  m.face_offsets.resize(std::size_t(n) + 1);
  PositionWelder lower(m.positions, std::size_t(n) / 2 + 16);
  if (!use_two_threads(n)) {
    weld_triangles(bytes, 0, n, lower, m, name, consumed);
    return m;
  }
  const std::size_t mid = n / 2;
  std::vector<glm::dvec3> upper_positions;
  upper_positions.reserve((n - mid) / 2 + 16);
  PositionWelder upper(upper_positions, (n - mid) / 2 + 16);
  ConsumedInput upper_consumed = consumed ? consumed->from(bytes.data() + 84 + 50 * mid) : ConsumedInput{};
  run_two_parts([&](int part) {
    if (part == 0) weld_triangles(bytes, 0, mid, lower, m, name, consumed);
    else weld_triangles(bytes, mid, n, upper, m, name, consumed ? &upper_consumed : nullptr);
  });
  std::vector<std::uint32_t> remap(upper_positions.size());
  constexpr std::size_t kAhead = 16;
  for (std::size_t j = 0; j < remap.size(); ++j) {
    if (j + kAhead < remap.size()) lower.prefetch(upper_positions[j + kAhead]);
    remap[j] = lower.add(upper_positions[j]);
    if (m.positions.size() > kMaxSceneVertices) check_counts(name, 0, m.positions.size(), 0);
  }
  std::vector<glm::dvec3>().swap(upper_positions);
  for (std::size_t c = 3 * mid; c < m.face_indices.size(); ++c) m.face_indices[c] = remap[m.face_indices[c]];
  return m;
}

void expect(TextCursor& cur, std::string_view want) {
  cur.skip_space_and_comments();
  const std::string_view w = cur.word();
  if (w != want) cur.fail("expected '" + std::string(want) + "', got '" + std::string(w.substr(0, 40)) + "'");
}

PolygonMesh parse_ascii(std::string_view bytes, const std::string& name) {
  TextCursor cur(bytes, name);
  expect(cur, "solid");
  cur.next_line();  // the solid's name
  PolygonMesh m;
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
      check_counts(name, cur.line(), m.positions.size() + 1, m.face_offsets.size(), m.positions.size() + 1);
      m.face_indices.push_back(static_cast<std::uint32_t>(m.positions.size()));
      m.positions.emplace_back(x, y, z);
      ++corners;
    }
    if (corners < 3) cur.fail("a facet needs at least 3 vertices, got " + std::to_string(corners));
    m.face_offsets.push_back(static_cast<std::uint32_t>(m.face_indices.size()));
    expect(cur, "endfacet");
  }
  return m;
}

}  // namespace

PolygonMesh parse_stl(std::string_view bytes, const std::string& name, ConsumedInput* consumed) {
  PolygonMesh m;
  const bool sized_binary =
      bytes.size() >= 84 && 84 + 50 * std::uint64_t(le32(bytes.data() + 80)) == bytes.size();
  std::size_t b = 0;
  while (b < bytes.size() && (bytes[b] == ' ' || bytes[b] == '\t' || bytes[b] == '\r' || bytes[b] == '\n'))
    ++b;
  const bool says_solid = bytes.substr(b, 5) == "solid";
  if (sized_binary) {
    m = parse_binary(bytes, le32(bytes.data() + 80), name, consumed);
  } else if (says_solid && bytes.find('\0') == std::string_view::npos) {
    m = parse_ascii(bytes, name);
    weld_positions(m);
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
