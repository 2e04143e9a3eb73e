// OFF reader (also COFF, NOFF, STOFF...: the extra per-vertex data is
// skipped): counts, vertices, then faces "n i1 .. in [colour]".
#include "io/mesh_import_detail.hpp"

namespace pv::mesh_detail {

PolygonMesh parse_off(std::string_view bytes, const std::string& name) {
  TextCursor cur(bytes, name);
  cur.skip_space_and_comments();
  const std::string_view magic = cur.word();
  if (magic.size() < 3 || magic.substr(magic.size() - 3) != "OFF" || magic.find_first_of("4n") != magic.npos)
    cur.fail("not an OFF file (expected the header OFF, got '" + std::string(magic.substr(0, 40)) + "')");
  if (cur.word() == "BINARY") cur.fail("binary OFF is not supported");
  cur.skip_space_and_comments();
  const long long nv = cur.integer("the vertex count");
  const long long nf = cur.integer("the face count");
  cur.integer("the edge count");
  // Each vertex takes at least 6 bytes ("0 0 0\n"), each face 8 ("3 0 1 2\n").
  if (nv < 0 || nf < 0 || static_cast<double>(nv) * 6 + static_cast<double>(nf) * 8 > double(cur.remaining()))
    cur.fail("the header's counts (" + std::to_string(nv) + " vertices, " + std::to_string(nf) +
             " faces) do not fit in the file's " + std::to_string(bytes.size()) + " bytes");
  check_counts(name, cur.line(), static_cast<std::uint64_t>(nv), static_cast<std::uint64_t>(nf));
  PolygonMesh m;
  m.positions.reserve(static_cast<std::size_t>(nv));
  for (long long i = 0; i < nv; ++i) {
    cur.skip_space_and_comments();
    const double x = cur.number("vertex x"), y = cur.number("vertex y"), z = cur.number("vertex z");
    m.positions.emplace_back(x, y, z);
    cur.next_line();  // normals, colours, texture coordinates
  }
  m.face_offsets.reserve(static_cast<std::size_t>(nf) + 1);
  for (long long f = 0; f < nf; ++f) {
    cur.skip_space_and_comments();
    if (cur.at_end())
      cur.fail("truncated: face " + std::to_string(f) + " of " + std::to_string(nf) + " missing");
    const long long n = cur.integer("a face's vertex count");
    if (n < 3 || static_cast<std::size_t>(n) > cur.remaining() / 2)
      cur.fail("face " + std::to_string(f) + " has an impossible vertex count " + std::to_string(n));
    check_face_size(name, cur.line(), static_cast<std::uint64_t>(n));
    check_counts(name, cur.line(), 0, 0, m.face_indices.size() + static_cast<std::uint64_t>(n));
    for (long long k = 0; k < n; ++k) {
      const long long i = cur.integer("a face vertex index");
      if (i < 0 || i >= nv)
        cur.fail("face vertex index " + std::to_string(i) + " is out of range (" + std::to_string(nv) +
                 " vertices)");
      m.face_indices.push_back(static_cast<std::uint32_t>(i));
    }
    m.face_offsets.push_back(static_cast<std::uint32_t>(m.face_indices.size()));
    cur.next_line();  // an optional colour
  }
  return m;
}

}  // namespace pv::mesh_detail
