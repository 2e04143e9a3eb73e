// PLY reader: ASCII, binary little and big endian; vertex x/y/z of any
// scalar type, the face list vertex_indices (or vertex_index) with any
// count and index types; other elements and properties are skipped.
#include <cstring>

#include "scene/mesh_import_detail.hpp"

namespace pv::mesh_detail {
namespace {

enum class Format { Ascii, Little, Big };

struct Property {
  std::string name;
  int size = 0;     // bytes of the value (or of a list's items)
  char kind = 'i';  // 'i' signed, 'u' unsigned, 'f' float
  bool list = false;
  int count_size = 0;  // bytes of a list's count
  char count_kind = 'u';
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> props;
};

bool scalar_type(std::string_view t, int& size, char& kind) {
  struct T {
    const char* n;
    int s;
    char k;
  };
  static const T types[] = {{"char", 1, 'i'},  {"int8", 1, 'i'},    {"uchar", 1, 'u'},  {"uint8", 1, 'u'},
                            {"short", 2, 'i'}, {"int16", 2, 'i'},   {"ushort", 2, 'u'}, {"uint16", 2, 'u'},
                            {"int", 4, 'i'},   {"int32", 4, 'i'},   {"uint", 4, 'u'},   {"uint32", 4, 'u'},
                            {"float", 4, 'f'}, {"float32", 4, 'f'}, {"double", 8, 'f'}, {"float64", 8, 'f'}};
  for (const auto& x : types)
    if (t == x.n) return size = x.s, kind = x.k, true;
  return false;
}

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
};

Header parse_header(TextCursor& cur) {
  if (cur.word() != "ply") cur.fail("not a PLY file (no 'ply' magic)");
  Header h;
  bool have_format = false;
  for (;;) {
    cur.next_line();
    if (cur.at_end()) cur.fail("truncated header: no 'end_header'");
    const std::string_view k = cur.word();
    if (k == "end_header") break;
    // Blender's old exporter writes "Created by Blender3D ..." without "comment": read as one.
    if (k == "comment" || k == "obj_info" || k == "Created" || k.empty()) continue;
    if (k == "format") {
      const std::string_view f = cur.word();
      if (f == "ascii") h.format = Format::Ascii;
      else if (f == "binary_little_endian") h.format = Format::Little;
      else if (f == "binary_big_endian") h.format = Format::Big;
      else cur.fail("unknown PLY format '" + std::string(f.substr(0, 40)) + "'");
      have_format = true;
    } else if (k == "element") {
      Element e;
      e.name = cur.word();
      const long long n = cur.integer("an element count");
      if (n < 0) cur.fail("negative element count");
      e.count = static_cast<std::uint64_t>(n);
      h.elements.push_back(e);
    } else if (k == "property") {
      if (h.elements.empty()) cur.fail("'property' before any 'element'");
      Property p;
      std::string_view t = cur.word();
      if (t == "list") {
        p.list = true;
        if (!scalar_type(cur.word(), p.count_size, p.count_kind) || p.count_kind == 'f')
          cur.fail("bad list count type");
        t = cur.word();
      }
      if (!scalar_type(t, p.size, p.kind))
        cur.fail("unknown property type '" + std::string(t.substr(0, 40)) + "'");
      p.name = cur.word();
      h.elements.back().props.push_back(p);
    } else {
      cur.fail("unknown header line '" + std::string(k.substr(0, 40)) + "'");
    }
  }
  if (!have_format) cur.fail("no 'format' line in the header");
  cur.next_line();
  return h;
}

// Reads values from the body: binary (either endianness) or ASCII tokens.
struct Body {
  TextCursor& cur;
  Format format;
  std::string_view bytes;
  std::size_t at;  // byte offset for binary
  const std::string& name;

  void need(std::size_t n) {
    if (at + n > bytes.size()) fail_here("truncated: the data ends at byte " + std::to_string(bytes.size()));
  }
  [[noreturn]] void fail_here(const std::string& msg) {
    if (format == Format::Ascii) cur.fail(msg);
    fail(name, 0, "byte " + std::to_string(at) + ": " + msg);
  }
  double value(int size, char kind) {
    if (format == Format::Ascii) return cur.number("a property value");
    need(static_cast<std::size_t>(size));
    unsigned char b[8];
    std::memcpy(b, bytes.data() + at, static_cast<std::size_t>(size));
    at += static_cast<std::size_t>(size);
    if (format == Format::Big)
      for (int i = 0; i < size / 2; ++i) std::swap(b[i], b[size - 1 - i]);
    std::uint64_t u = 0;
    for (int i = size - 1; i >= 0; --i) u = u << 8 | b[i];  // little endian now
    if (kind == 'f' && size == 4) {
      float f;
      const auto w = static_cast<std::uint32_t>(u);
      std::memcpy(&f, &w, 4);
      return f;
    }
    if (kind == 'f') {
      double d;
      std::memcpy(&d, &u, 8);
      return d;
    }
    if (kind == 'i' && (u >> (8 * size - 1)) & 1)  // sign-extend two's complement
      return static_cast<double>(static_cast<std::int64_t>(u) - (std::int64_t(1) << (8 * size)));
    return static_cast<double>(u);
  }
};

}  // namespace

namespace {

// Smallest number of bytes one element can take: binary fixed sizes (a list
// at least its count), ASCII at least 2 per value ("0 ").
std::uint64_t min_element_bytes(const Element& e, Format f) {
  std::uint64_t b = 0;
  for (const auto& p : e.props) b += f == Format::Ascii ? 2 : std::uint64_t(p.list ? p.count_size : p.size);
  return b;
}

// The vertex and face counts against the limits, before anything is allocated.
void check_header_counts(const Header& h, const TextCursor& cur) {
  for (const auto& e : h.elements) {
    if (e.name == "vertex") check_counts(cur.file(), 0, e.count, 0);
    if (e.name == "face") check_counts(cur.file(), 0, 0, e.count);
  }
}

struct PlyReader {
  TextCursor cur;
  PolygonMesh mesh;
  const std::string& name;
  std::string_view bytes;
  PlyReader(std::string_view data, const std::string& n) : cur(data, n), name(n), bytes(data) {}

  void read_element(Body& body, const Element& e, bool is_vertex, bool is_face) {
    int xyz[3] = {-1, -1, -1}, face_list = -1;
    for (int i = 0; i < int(e.props.size()); ++i) {
      const auto& p = e.props[std::size_t(i)];
      if (!p.list && p.name.size() == 1 && p.name[0] >= 'x' && p.name[0] <= 'z') xyz[p.name[0] - 'x'] = i;
      if (p.list && face_list < 0 && (p.name == "vertex_indices" || p.name == "vertex_index")) face_list = i;
    }
    if (is_vertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)) cur.fail("the vertex element lacks x, y or z");
    if (is_face && face_list < 0) cur.fail("the face element has no vertex_indices list");
    if (is_vertex) mesh.positions.reserve(e.count);
    if (is_face) mesh.face_offsets.reserve(e.count + 1);
    for (std::uint64_t k = 0; k < e.count; ++k) {
      if (body.format == Format::Ascii) cur.skip_space_and_comments();
      glm::dvec3 pos(0.0);
      for (int i = 0; i < int(e.props.size()); ++i) {
        const auto& p = e.props[std::size_t(i)];
        if (!p.list) {
          const double v = body.value(p.size, p.kind);
          for (int a = 0; a < 3; ++a)
            if (xyz[a] == i) pos[a] = v;
          continue;
        }
        const double n = body.value(p.count_size, p.count_kind);
        if (n < 0 || n > double(body.bytes.size()))
          body.fail_here("impossible list length " + std::to_string(n));
        if (i == face_list && is_face && n < 3)
          body.fail_here("face " + std::to_string(k) + " has fewer than 3 vertices");
        if (i == face_list && is_face) {
          if (n > double(kMaxFaceVertices))
            body.fail_here("face " + std::to_string(k) + " has more than " +
                           std::to_string(kMaxFaceVertices) + " vertices (the limit)");
          if (double(mesh.face_indices.size()) + n > double(kMaxMeshCorners))
            body.fail_here("more than " + std::to_string(kMaxMeshCorners) + " face corners (the limit)");
        }
        for (std::uint64_t j = 0; j < std::uint64_t(n); ++j) {
          const double idx = body.value(p.size, p.kind);
          if (i != face_list || !is_face) continue;
          if (!(idx >= 0 && idx < double(mesh.positions.size())))
            body.fail_here("face vertex index " + std::to_string(static_cast<long long>(idx)) +
                           " is out of range (" + std::to_string(mesh.positions.size()) + " vertices)");
          mesh.face_indices.push_back(static_cast<std::uint32_t>(idx));
        }
      }
      if (is_vertex) mesh.positions.push_back(pos);
      if (is_face) mesh.face_offsets.push_back(static_cast<std::uint32_t>(mesh.face_indices.size()));
    }
  }

  void run() {
    const Header h = parse_header(cur);
    check_header_counts(h, cur);
    // The binary body starts right after "end_header\n", where the cursor is.
    Body body{cur, h.format, bytes, static_cast<std::size_t>(cur.pos() - bytes.data()), name};
    bool have_vertices = false;
    for (const auto& e : h.elements) {
      const std::size_t left = h.format == Format::Ascii ? cur.remaining() : bytes.size() - body.at;
      const std::uint64_t need = min_element_bytes(e, h.format);
      if (need == 0 && e.count > 0) cur.fail("element '" + e.name + "' has no properties");
      if (need > 0 && e.count > left / need)
        cur.fail("the header says " + std::to_string(e.count) + " " + e.name + " elements but only " +
                 std::to_string(left) + " bytes follow");
      const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
      if (is_face && !have_vertices) cur.fail("the face element comes before the vertex element");
      read_element(body, e, is_vertex, is_face);
      have_vertices = have_vertices || is_vertex;
    }
  }
};

}  // namespace

void check_ply_header(std::string_view prefix, const std::string& name) {
  if (prefix.find("end_header") == std::string_view::npos) return;
  TextCursor cur(prefix, name);
  check_header_counts(parse_header(cur), cur);
}

PolygonMesh parse_ply(std::string_view bytes, const std::string& name) {
  PlyReader r(bytes, name);
  r.run();
  return std::move(r.mesh);
}

}  // namespace pv::mesh_detail
