// Wavefront OBJ reader: v and f (n-gons kept; v, v/vt, v//vn, v/vt/vn;
// negative indices count back from the last vertex); other statements are
// skipped, those that carry geometry with one warning per file.
#include <algorithm>
#include <cstring>
#include <map>

#include "scene/mesh_import_detail.hpp"
#include "scene/quote.hpp"

namespace pv::mesh_detail {
namespace {

// Statements that are not geometry we draw, skipped without a warning.
bool silent_keyword(std::string_view k) {
  return k == "vt" || k == "vn" || k == "o" || k == "g" || k == "s" || k == "usemtl" || k == "mtllib" ||
         k == "vp";
}

struct ObjReader {
  TextCursor cur;
  PolygonMesh mesh;
  std::map<std::string, std::size_t> ignored;
  // Positive indices beyond the vertices read so far: checked at the end
  // (a file may define vertices after the faces that use them).
  std::vector<std::pair<std::size_t, int>> forward_refs;  // (index into face_indices, line)

  ObjReader(std::string_view bytes, const std::string& name) : cur(bytes, name) {}

  void vertex() {
    const double x = cur.number("v x"), y = cur.number("v y"), z = cur.number("v z");
    check_counts(cur.file(), cur.line(), mesh.positions.size() + 1, 0);
    mesh.positions.emplace_back(x, y, z);
  }

  // One corner: v[/vt][/vn]; only v is kept.
  void corner() {
    const long long v = cur.integer("a face vertex index");
    const auto nv = static_cast<long long>(mesh.positions.size());
    long long i = v > 0 ? v - 1 : nv + v;  // OBJ is 1-based; -1 is the last vertex
    if (v == 0 || i < 0)
      cur.fail("face vertex index " + std::to_string(v) + " is out of range (" + std::to_string(nv) +
               " vertices so far)");
    if (i > 0xfffffffell) cur.fail("face vertex index " + std::to_string(v) + " is too large");
    if (i >= nv) forward_refs.emplace_back(mesh.face_indices.size(), cur.line());
    check_counts(cur.file(), cur.line(), 0, 0, mesh.face_indices.size() + 1);
    mesh.face_indices.push_back(static_cast<std::uint32_t>(i));
    for (int k = 0; k < 2 && !cur.at_end() && *cur.pos() == '/'; ++k) {
      cur.set_pos(cur.pos() + 1);
      if (!cur.at_end() && *cur.pos() != '/' && *cur.pos() != ' ' && *cur.pos() != '\t' &&
          *cur.pos() != '\r' && *cur.pos() != '\n')
        cur.integer("a texture or normal index");
    }
  }

  void face() {
    const std::size_t first = mesh.face_indices.size();
    while (!cur.at_line_end()) {
      check_face_size(cur.file(), cur.line(), mesh.face_indices.size() - first + 1);
      corner();
    }
    const std::size_t n = mesh.face_indices.size() - first;
    check_counts(cur.file(), cur.line(), 0, mesh.face_offsets.size());  // offsets hold faces + 1
    if (n < 3) cur.fail("a face needs at least 3 vertices, got " + std::to_string(n));
    mesh.face_offsets.push_back(static_cast<std::uint32_t>(mesh.face_indices.size()));
  }

  void statement() {
    const std::string_view k = cur.word();
    if (k == "v") vertex();
    else if (k == "f" || k == "fo") face();
    else if (!silent_keyword(k)) ++ignored[std::string(k)];
    cur.next_line();  // the rest of the line (w, comments, ignored data)
  }

  void run(ConsumedInput* consumed) {
    for (std::size_t n = 0; !cur.at_end(); ++n) {
      if (consumed && (n & 0xffff) == 0) consumed->release_before(cur.pos());
      cur.skip_blanks();
      if (cur.at_end()) break;
      const char c = *cur.pos();
      if (c == '\n' || c == '#') cur.next_line();
      else statement();
    }
  }
};

// Lines that start with "v " and "f ": what the arrays are reserved for, so
// that they are not regrown and copied while reading (a fast memchr pass).
void reserve_for(std::string_view bytes, PolygonMesh& mesh) {
  std::size_t v = 0, f = 0;
  for (const char *p = bytes.data(), *end = p + bytes.size(); p < end;) {
    if (end - p > 1 && (p[1] == ' ' || p[1] == '\t')) v += p[0] == 'v', f += p[0] == 'f';
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
    p = nl ? static_cast<const char*>(nl) + 1 : end;
  }
  mesh.positions.reserve(std::min(v, kMaxSceneVertices));
  mesh.face_offsets.reserve(std::min(f, kMaxSceneFaces) + 1);
  mesh.face_indices.reserve(std::min(3 * f, kMaxMeshCorners));
}

}  // namespace

PolygonMesh parse_obj(std::string_view bytes, const std::string& name, std::vector<std::string>* warnings,
                      ConsumedInput* consumed) {
  ObjReader r(bytes, name);
  reserve_for(bytes, r.mesh);
  r.run(consumed);
  for (const auto& [at, line] : r.forward_refs)
    if (r.mesh.face_indices[at] >= r.mesh.positions.size())
      fail(name, line,
           "face vertex index " + std::to_string(r.mesh.face_indices[at] + 1ull) + " is out of range (" +
               std::to_string(r.mesh.positions.size()) + " vertices)");
  if (warnings && !r.ignored.empty()) {
    std::string w = quote_input(name) + ": ignored statements that are not polygons:";
    for (const auto& [k, n] : r.ignored) w += " " + quote_input(k, 40) + " (" + std::to_string(n) + ")";
    warnings->push_back(w);
  }
  return std::move(r.mesh);
}

}  // namespace pv::mesh_detail
