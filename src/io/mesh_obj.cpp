// Wavefront OBJ reader: v and f (n-gons kept; v, v/vt, v//vn, v/vt/vn;
// negative indices count back from the last vertex); other statements are
// skipped, those that carry geometry with one warning per file. Large files
// are read as two chunks split at a line boundary, one per thread; each chunk
// is counted, then read, in pieces of whole lines copied from the file
// (for_each_line_piece), never through the mapping's pages.
#include <algorithm>
#include <cstring>
#include <exception>
#include <map>
#include <stdexcept>

#include "base/parallel.hpp"
#include "geometry/prefault.hpp"
#include "io/mesh_import_detail.hpp"
#include "base/quote.hpp"

namespace pv::mesh_detail {
namespace {

// Statements that are not geometry we draw, skipped without a warning.
bool silent_keyword(std::string_view k) {
  return k == "vt" || k == "vn" || k == "o" || k == "g" || k == "s" || k == "usemtl" || k == "mtllib" ||
         k == "vp";
}

bool ends_keyword(const char* p, const char* end) {
  return p == end || *p == ' ' || *p == '\t' || *p == '\r' || *p == '\n';
}

// A chunk's lines: how many are v and f (or fo) statements, decided as the
// reader decides them (the first word after blanks), and how many newlines.
// Exact for a chunk that reads without error, so the chunks' counts place
// each chunk's vertices and faces in the whole mesh before it is read.
struct LineCounts {
  std::size_t vertices = 0, faces = 0, newlines = 0;
};

LineCounts count_lines(std::string_view text) {
  LineCounts c;
  for (const char *p = text.data(), *end = p + text.size(); p < end;) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
    if (p < end && *p == 'v' && ends_keyword(p + 1, end)) ++c.vertices;
    if (p < end && *p == 'f' && (ends_keyword(p + 1, end) || (p[1] == 'o' && ends_keyword(p + 2, end))))
      ++c.faces;
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
    if (!nl) break;
    ++c.newlines;
    p = static_cast<const char*>(nl) + 1;
  }
  return c;
}

// count_lines of a chunk read in pieces of whole lines (the same counts: a
// line's count does not depend on what follows its newline).
LineCounts count_lines(const MappedInput* input, std::string_view text) {
  LineCounts c;
  for_each_line_piece(input, text, [&](std::string_view piece) {
    const LineCounts p = count_lines(piece);
    c.vertices += p.vertices, c.faces += p.faces, c.newlines += p.newlines;
  });
  return c;
}

// What comes before a chunk: the whole mesh's indices of its first vertex,
// face and corner, and its first line.
struct ChunkBase {
  std::size_t vertices = 0, faces = 0, corners = 0;
  int line = 1;
};

// Reads one chunk. Vertices and face offsets go straight to their places in
// the whole mesh's arrays (sized from the counts); the chunk's corners go to
// `indices`, whose first element is the mesh's corner base.corners.
struct ObjReader {
  TextCursor cur;
  std::string_view text;  // the chunk
  PolygonMesh& mesh;
  std::vector<std::uint32_t>& indices;
  ChunkBase base;
  std::size_t nv = 0, nf = 0;  // vertices and faces read in this chunk
  std::map<std::string, std::size_t> ignored;
  // Positive indices beyond the vertices read so far: checked at the end
  // (a file may define vertices after the faces that use them).
  std::vector<std::pair<std::size_t, int>> forward_refs;  // (index into indices, line)

  ObjReader(std::string_view chunk, const std::string& name, PolygonMesh& m, std::vector<std::uint32_t>& idx,
            ChunkBase b)
      : cur({}, name, b.line), text(chunk), mesh(m), indices(idx), base(b) {}

  void vertex() {
    const double x = cur.number("v x"), y = cur.number("v y"), z = cur.number("v z");
    const std::size_t g = base.vertices + nv;
    check_counts(cur.file(), cur.line(), g + 1, 0);
    if (g >= mesh.positions.size()) throw std::logic_error("OBJ chunk: more vertices than counted");
    mesh.positions[g] = {x, y, z};
    ++nv;
  }

  // One corner: v[/vt][/vn]; only v is kept.
  void corner() {
    const long long v = cur.integer("a face vertex index");
    const auto vertices = static_cast<long long>(base.vertices + nv);
    long long i = v > 0 ? v - 1 : vertices + v;  // OBJ is 1-based; -1 is the last vertex
    if (v == 0 || i < 0)
      cur.fail("face vertex index " + std::to_string(v) + " is out of range (" + std::to_string(vertices) +
               " vertices so far)");
    if (i > 0xfffffffll) cur.fail("face vertex index " + std::to_string(v) + " is too large");
    if (i >= vertices) forward_refs.emplace_back(indices.size(), cur.line());
    check_counts(cur.file(), cur.line(), 0, 0, base.corners + indices.size() + 1);
    indices.push_back(static_cast<std::uint32_t>(i));
    for (int k = 0; k < 2 && !cur.at_end() && *cur.pos() == '/'; ++k) {
      cur.set_pos(cur.pos() + 1);
      if (!cur.at_end() && *cur.pos() != '/' && *cur.pos() != ' ' && *cur.pos() != '\t' &&
          *cur.pos() != '\r' && *cur.pos() != '\n')
        cur.integer("a texture or normal index");
    }
  }

  void face() {
    const std::size_t first = indices.size();
    while (!cur.at_line_end()) {
      check_face_size(cur.file(), cur.line(), indices.size() - first + 1);
      corner();
    }
    const std::size_t n = indices.size() - first, f = base.faces + nf;
    check_counts(cur.file(), cur.line(), 0, f + 1);
    if (n < 3) cur.fail("a face needs at least 3 vertices, got " + std::to_string(n));
    if (f + 1 >= mesh.face_offsets.size()) throw std::logic_error("OBJ chunk: more faces than counted");
    mesh.face_offsets[f + 1] = static_cast<std::uint32_t>(base.corners + indices.size());
    ++nf;
  }

  void statement() {
    const std::string_view k = cur.word();
    if (k == "v") vertex();
    else if (k == "f" || k == "fo") face();
    else if (!silent_keyword(k)) ++ignored[std::string(k)];
    cur.next_line();  // the rest of the line (w, comments, ignored data)
  }

  // Reads the chunk in pieces of whole lines (through input when given).
  void run(const MappedInput* input) {
    for_each_line_piece(input, text, [&](std::string_view piece) {
      cur.restart(piece, cur.line());
      while (!cur.at_end()) {
        cur.skip_blanks();
        if (cur.at_end()) break;
        const char c = *cur.pos();
        if (c == '\n' || c == '#') cur.next_line();
        else statement();
      }
    });
  }
};

// The file as one chunk or two split at the first line break past the middle.
struct Split {
  std::string_view chunk[2];
  LineCounts counts[2];
  int parts = 1;
};

Split split_lines(std::string_view bytes, const MappedInput* input, std::size_t two_thread_min) {
  Split s;
  s.chunk[0] = bytes;
  // A line is at least 2 bytes: a file of fewer bytes than twice the threshold has fewer lines.
  if (use_two_threads(bytes.size() / 2, two_thread_min)) {
    const std::size_t nl = bytes.find('\n', bytes.size() / 2);
    if (nl != std::string_view::npos && nl + 1 < bytes.size()) {
      s.chunk[0] = bytes.substr(0, nl + 1);
      s.chunk[1] = bytes.substr(nl + 1);
      run_two_parts([&](int i) { s.counts[i] = count_lines(input, s.chunk[i]); }, true);
      if (use_two_threads(s.counts[0].vertices + s.counts[0].faces + s.counts[1].vertices + s.counts[1].faces,
                          two_thread_min)) {
        s.parts = 2;
        return s;
      }
      // Long lines and few elements: one chunk after all, with both counts.
      s.counts[0] = {s.counts[0].vertices + s.counts[1].vertices, s.counts[0].faces + s.counts[1].faces,
                     s.counts[0].newlines + s.counts[1].newlines};
      s.counts[1] = {};
      s.chunk[0] = bytes;
      s.chunk[1] = {};
      return s;
    }
  }
  s.counts[0] = count_lines(input, bytes);
  return s;
}

// The mesh's arrays sized from the counts (no more than the limits: the
// reader refuses the element past a limit before it would store it).
void size_for(const Split& s, PolygonMesh& mesh, std::vector<std::uint32_t>& second) {
  const std::size_t v = s.counts[0].vertices + s.counts[1].vertices;
  const std::size_t f = s.counts[0].faces + s.counts[1].faces;
  resize_prefaulted(mesh.positions, std::min(v, kMaxSceneVertices));
  mesh.face_offsets.clear();
  resize_prefaulted(mesh.face_offsets, std::min(f, kMaxSceneFaces) + 1);  // zeros
  reserve_prefaulted(mesh.face_indices, std::min(3 * f, kMaxMeshCorners));
  second.reserve(std::min(3 * s.counts[1].faces, kMaxMeshCorners));
}

// Positive indices past the vertices read so far, against all the vertices:
// the first, in file order, that is out of range is the error.
void check_forward_refs(const ObjReader& r, std::size_t corner_base, const PolygonMesh& mesh,
                        const std::string& name) {
  for (const auto& [at, line] : r.forward_refs)
    if (const std::uint32_t i = mesh.face_indices[corner_base + at]; i >= mesh.positions.size())
      fail(name, line,
           "face vertex index " + std::to_string(i + 1ull) + " is out of range (" +
               std::to_string(mesh.positions.size()) + " vertices)");
}

// Appends the second chunk's corners to the first's, its offsets shifted by
// the first's corner count; the ignored statements counted together.
void join_chunks(ObjReader& first, const ObjReader& rest, PolygonMesh& mesh,
                 std::vector<std::uint32_t>& second) {
  const auto c0 = static_cast<std::uint32_t>(mesh.face_indices.size());
  for (std::size_t f = rest.base.faces + 1; f < mesh.face_offsets.size(); ++f) mesh.face_offsets[f] += c0;
  mesh.face_indices.insert(mesh.face_indices.end(), second.begin(), second.end());
  std::vector<std::uint32_t>().swap(second);
  for (const auto& [k, n] : rest.ignored) first.ignored[k] += n;
}

}  // namespace

PolygonMesh parse_obj(std::string_view bytes, const std::string& name, std::vector<std::string>* warnings,
                      MappedInput* input, std::size_t two_thread_min) {
  const Split s = split_lines(bytes, input, two_thread_min);
  PolygonMesh mesh;
  std::vector<std::uint32_t> second;  // the second chunk's corners, appended at the end
  size_for(s, mesh, second);
  // The second chunk's corner base is the first's corner count, known only
  // once the first is read: it reads with base 0, its offsets are shifted after.
  const ChunkBase second_base{s.counts[0].vertices, s.counts[0].faces, 0, 1 + int(s.counts[0].newlines)};
  ObjReader first(s.chunk[0], name, mesh, mesh.face_indices, ChunkBase{});
  ObjReader rest(s.chunk[1], name, mesh, second, second_base);
  std::size_t c0 = 0;  // the first chunk's corners
  if (s.parts == 1) {
    first.run(input);
  } else {
    // The second chunk's error waits: the first chunk's corners may have put
    // it past the corner limit earlier, and it is then read again, placed
    // after the first, to name the line where it passed the limit.
    std::exception_ptr rest_error;
    run_two_parts(
        [&](int i) {
          if (i == 0) return first.run(input);
          try {
            rest.run(input);
          } catch (...) {
            rest_error = std::current_exception();
          }
        },
        true);
    c0 = mesh.face_indices.size();
    if (c0 + second.size() > kMaxMeshCorners) {
      second.clear();
      ObjReader placed(s.chunk[1], name, mesh, second,
                       {rest.base.vertices, rest.base.faces, c0, rest.base.line});
      placed.run(input);  // throws at the first error, in file order
    }
    if (rest_error) std::rethrow_exception(rest_error);
    join_chunks(first, rest, mesh, second);
  }
  check_forward_refs(first, 0, mesh, name);
  check_forward_refs(rest, c0, mesh, name);
  if (warnings && !first.ignored.empty()) {
    std::string w = quote_input(name) + ": ignored statements that are not polygons:";
    for (const auto& [k, n] : first.ignored) w += " " + quote_input(k, 40) + " (" + std::to_string(n) + ")";
    warnings->push_back(w);
  }
  return mesh;
}

}  // namespace pv::mesh_detail
