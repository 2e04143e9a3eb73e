// PLY reader: ASCII, binary little and big endian; vertex x/y/z of any
// scalar type, the face list vertex_indices (or vertex_index) with any
// count and index types, triangle strips (element tristrips, -1 restarts a
// strip); other properties are skipped, other elements skipped and named in
// one warning.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "base/parallel.hpp"
#include "base/quote.hpp"
#include "geometry/prefault.hpp"
#include "io/mesh_import_detail.hpp"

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

// The unsigned integer of size bytes at p, in the file's byte order.
inline std::uint64_t binary_raw(const char* p, int size, bool big) {
  switch (size) {
    case 1:
      return static_cast<unsigned char>(*p);
    case 2: {
      std::uint16_t u;
      std::memcpy(&u, p, 2);
      return big ? __builtin_bswap16(u) : u;
    }
    case 4: {
      std::uint32_t u;
      std::memcpy(&u, p, 4);
      return big ? __builtin_bswap32(u) : u;
    }
    default: {
      std::uint64_t u;
      std::memcpy(&u, p, 8);
      return big ? __builtin_bswap64(u) : u;
    }
  }
}

// One binary scalar (size bytes, kind 'i' signed, 'u' unsigned, 'f' float) as a double.
inline double binary_value(const char* p, int size, char kind, bool big) {
  const std::uint64_t u = binary_raw(p, size, big);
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
    const double v = binary_value(bytes.data() + at, size, kind, format == Format::Big);
    at += static_cast<std::size_t>(size);
    return v;
  }
};

}  // namespace

namespace {

// A face or strip index read as a double, as text for an error: NaN and
// values beyond long long are not converted (that is undefined).
std::string index_text(double idx) {
  if (std::isnan(idx)) return "nan";
  if (!(std::fabs(idx) < 9e18)) return idx < 0 ? "-inf" : "inf";
  return std::to_string(static_cast<long long>(idx));
}

// "vertex (8), edge (12)": the elements of the header with their counts.
std::string element_list(const Header& h) {
  std::string s;
  for (const auto& e : h.elements)
    s += (s.empty() ? "" : ", ") + quote_input(e.name, 40) + " (" + std::to_string(e.count) + ")";
  return s;
}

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
  MappedInput* input = nullptr;
  std::size_t two_thread_min = kTwoThreadMinItems;
  PlyReader(std::string_view data, const std::string& n, MappedInput* in, std::size_t two_min)
      : cur(data, n), name(n), bytes(data), input(in), two_thread_min(two_min) {}

  // Binary vertices without lists: a fixed stride, the bytes checked once for
  // the whole element. false: left to the general reader (which names the byte).
  bool fast_vertices(Body& body, const Element& e, const int xyz[3]) {
    if (body.format == Format::Ascii) return false;
    std::size_t stride = 0, off[3] = {0, 0, 0};
    for (int i = 0; i < int(e.props.size()); ++i) {
      const auto& p = e.props[std::size_t(i)];
      if (p.list) return false;
      for (int a = 0; a < 3; ++a)
        if (xyz[a] == i) off[a] = stride;
      stride += std::size_t(p.size);
    }
    if (stride == 0 || e.count > (bytes.size() - body.at) / stride) return false;
    const Property* px[3] = {&e.props[std::size_t(xyz[0])], &e.props[std::size_t(xyz[1])],
                             &e.props[std::size_t(xyz[2])]};
    const bool big = body.format == Format::Big;
    const char* base = bytes.data() + body.at;
    const std::size_t first = mesh.positions.size();
    resize_prefaulted(mesh.positions, first + std::size_t(e.count));
    glm::dvec3* out = mesh.positions.data() + first;
    const auto convert = [&](const char* recs, std::size_t k0, std::size_t k1) {  // records k0 .. k1 - 1
      for (std::size_t k = k0; k < k1; ++k) {
        const char* rec = recs + (k - k0) * stride;
        for (int a = 0; a < 3; ++a) out[k][a] = binary_value(rec + off[a], px[a]->size, px[a]->kind, big);
      }
      return true;
    };
    const auto read = [&](std::size_t k0, std::size_t k1) {
      for_each_record_piece(input, base, k0, k1, stride, convert);
    };
    const std::size_t n = std::size_t(e.count), half = n / 2;
    run_two_parts([&](int part) { part ? read(half, n) : read(0, half); },
                  use_two_threads(n, two_thread_min));
    body.at += std::size_t(e.count) * stride;
    return true;
  }

  // A binary face element whose only property is the integer index list, every
  // face with the count of the first: fixed-size records, read in two halves
  // on two threads into the pre-sized arrays. Returns how many faces it read:
  // all of them, or those before the first face (in file order) whose count
  // differs or that the checks refuse, where the serial reader goes on.
  std::uint64_t uniform_faces(Body& body, const Element& e) {
    if (body.format == Format::Ascii || e.props.size() != 1 || e.props[0].kind == 'f' ||
        !use_two_threads(std::size_t(e.count), two_thread_min))
      return 0;
    const Property& p = e.props[0];
    const bool big = body.format == Format::Big;
    const std::size_t isize = std::size_t(p.size), csize = std::size_t(p.count_size);
    const std::uint64_t nv = mesh.positions.size(), sign = std::uint64_t(1) << (8 * isize - 1);
    const char* d = bytes.data() + body.at;
    const std::size_t left = bytes.size() - body.at;
    if (csize > left) return 0;
    const std::uint64_t n = binary_raw(d, p.count_size, big);
    if (n < 3 || n > kMaxFaceVertices || (p.count_kind == 'i' && (n >> (8 * csize - 1)))) return 0;
    const std::size_t rec = csize + std::size_t(n) * isize, count = std::size_t(e.count);
    if (count > left / rec || mesh.face_indices.size() + count * n > kMaxMeshCorners) return 0;
    // Mixed counts are usually seen at once: the middle and last records' counts.
    for (std::size_t k : {count / 2, count - 1})
      if (binary_raw(d + k * rec, p.count_size, big) != n) return 0;
    const std::size_t base_i = mesh.face_indices.size(), base_f = mesh.face_offsets.size() - 1;
    resize_prefaulted(mesh.face_indices, base_i + count * n);
    resize_prefaulted(mesh.face_offsets, base_f + 1 + count);
    std::size_t refused[2] = {count, count};  // each half's first face refused
    run_two_parts(
        [&](int part) {
          const std::size_t k0 = part ? count / 2 : 0, k1 = part ? count : count / 2;
          for_each_record_piece(input, d, k0, k1, rec, [&](const char* recs, std::size_t p0, std::size_t p1) {
            for (std::size_t k = p0; k < p1; ++k) {
              const char* r = recs + (k - p0) * rec;
              std::uint32_t* out = mesh.face_indices.data() + base_i + k * n;
              bool ok = binary_raw(r, p.count_size, big) == n;
              for (std::size_t j = 0; ok && j < n; ++j) {
                const std::uint64_t idx = binary_raw(r + csize + j * isize, p.size, big);
                ok = !(p.kind == 'i' && (idx & sign)) && idx < nv;
                out[j] = static_cast<std::uint32_t>(idx);
              }
              if (!ok) {
                refused[part] = k;
                return false;
              }
              mesh.face_offsets[base_f + 1 + k] = static_cast<std::uint32_t>(base_i + (k + 1) * n);
            }
            return true;
          });
        },
        true);
    // Half 1 read from the middle assuming fixed records: right only when half 0 had them all.
    const std::size_t done = refused[0] < count / 2 ? refused[0] : refused[1];
    mesh.face_indices.resize(base_i + done * n);
    mesh.face_offsets.resize(base_f + 1 + done);
    body.at += done * rec;
    return done;
  }

  // A binary face element whose only property is the integer index list: one
  // pass with the checks of the general reader. Returns how many faces it read;
  // at the first face it would refuse it stops at that face's first byte and
  // leaves the face (and its error) to the general reader.
  std::uint64_t fast_faces(Body& body, const Element& e, std::uint64_t from) {
    if (body.format == Format::Ascii || e.props.size() != 1 || e.props[0].kind == 'f') return from;
    const Property& p = e.props[0];
    const bool big = body.format == Format::Big;
    const std::size_t isize = std::size_t(p.size), csize = std::size_t(p.count_size);
    const std::uint64_t nv = mesh.positions.size(), sign = std::uint64_t(1) << (8 * isize - 1);
    const std::uint64_t csign = p.count_kind == 'i' ? std::uint64_t(1) << (8 * csize - 1) : 0;
    const char* d = bytes.data();
    const std::size_t end = bytes.size();
    const std::uint64_t faces = e.count - from;
    // No more indices than the faces left may have, nor than the bytes left
    // hold once each face's count is read (the header check keeps faces * csize
    // within them): one allocation for a file of quads or mixed faces too, none
    // of it touched until written, and none at all when no face is left.
    const std::uint64_t left = end - body.at, counts = std::min<std::uint64_t>(left, faces * csize);
    mesh.face_indices.reserve(mesh.face_indices.size() +
                              std::size_t(std::min<std::uint64_t>(
                                  {kMaxMeshCorners, (left - counts) / isize, faces * kMaxFaceVertices})));
    // A face takes at least its count and 3 indices: no more offsets than the bytes left can hold.
    mesh.face_offsets.reserve(mesh.face_offsets.size() + std::size_t(std::min<std::uint64_t>(
                                                             faces, (end - body.at) / (csize + 3 * isize))));
    for (std::uint64_t k = from; k < e.count; ++k) {
      std::size_t at = body.at;  // the face's first byte
      if (input && (k & 0xffff) == 0) input->release_before(d + at);
      if (csize > end - at) return k;
      const std::uint64_t n = binary_raw(d + at, p.count_size, big);
      at += csize;
      if ((n & csign) || n < 3 || n > kMaxFaceVertices || n * isize > end - at ||
          mesh.face_indices.size() + n > kMaxMeshCorners)
        return k;
      const std::size_t first = mesh.face_indices.size();
      for (std::uint64_t j = 0; j < n; ++j, at += isize) {
        const std::uint64_t idx = binary_raw(d + at, p.size, big);
        if ((p.kind == 'i' && (idx & sign)) || idx >= nv) {
          mesh.face_indices.resize(first);
          return k;
        }
        mesh.face_indices.push_back(static_cast<std::uint32_t>(idx));
      }
      mesh.face_offsets.push_back(static_cast<std::uint32_t>(mesh.face_indices.size()));
      body.at = at;
    }
    return e.count;
  }

  void read_element(Body& body, const Element& e, bool is_vertex, bool is_face) {
    int xyz[3] = {-1, -1, -1}, face_list = -1;
    for (int i = 0; i < int(e.props.size()); ++i) {
      const auto& p = e.props[std::size_t(i)];
      if (!p.list && p.name.size() == 1 && p.name[0] >= 'x' && p.name[0] <= 'z') xyz[p.name[0] - 'x'] = i;
      if (p.list && face_list < 0 && (p.name == "vertex_indices" || p.name == "vertex_index")) face_list = i;
    }
    if (is_vertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)) cur.fail("the vertex element lacks x, y or z");
    if (is_face && face_list < 0) cur.fail("the face element has no vertex_indices list");
    if (is_vertex && fast_vertices(body, e, xyz)) return;
    if (is_face) mesh.face_offsets.reserve(e.count + 1);
    const std::uint64_t done =
        is_face ? fast_faces(body, e, uniform_faces(body, e)) : 0;  // the general reader goes on
    if (is_vertex) mesh.positions.reserve(e.count);
    for (std::uint64_t k = done; k < e.count; ++k) {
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
        if (!(n >= 0 && n <= double(body.bytes.size())))  // NaN too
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
            body.fail_here("face vertex index " + index_text(idx) + " is out of range (" +
                           std::to_string(mesh.positions.size()) + " vertices)");
          mesh.face_indices.push_back(static_cast<std::uint32_t>(idx));
        }
      }
      if (is_vertex) mesh.positions.push_back(pos);
      if (is_face) mesh.face_offsets.push_back(static_cast<std::uint32_t>(mesh.face_indices.size()));
    }
  }

  // Triangle strips: each element one list of vertex indices, -1 restarting
  // the strip. The k-th triangle of a strip s is (s[k], s[k+1], s[k+2]), its
  // first two corners swapped for odd k so that every triangle keeps the
  // strip's orientation; triangles with two equal corners (the joins of
  // strips) are dropped. The limits apply to the triangles made.
  void read_strips(Body& body, const Element& e) {
    int list = -1;
    for (int i = 0; i < int(e.props.size()); ++i) {
      const auto& p = e.props[std::size_t(i)];
      if (p.list && list < 0 && (p.name == "vertex_indices" || p.name == "vertex_index")) list = i;
    }
    if (list < 0) cur.fail("the tristrips element has no vertex_indices list");
    const double nv = double(mesh.positions.size());
    for (std::uint64_t k = 0; k < e.count; ++k) {
      if (body.format == Format::Ascii) cur.skip_space_and_comments();
      for (int i = 0; i < int(e.props.size()); ++i) {
        const auto& p = e.props[std::size_t(i)];
        if (!p.list) {
          body.value(p.size, p.kind);
          continue;
        }
        const double n = body.value(p.count_size, p.count_kind);
        if (!(n >= 0 && n <= double(body.bytes.size())))  // NaN too
          body.fail_here("impossible list length " + std::to_string(n));
        std::uint32_t a = 0, b = 0;  // the strip's last two corners
        std::uint64_t in_strip = 0;  // corners of the strip so far
        for (std::uint64_t j = 0; j < std::uint64_t(n); ++j) {
          const double idx = body.value(p.size, p.kind);
          if (i != list) continue;
          if (idx == -1) {
            in_strip = 0;
            continue;
          }
          if (!(idx >= 0 && idx < nv))
            body.fail_here("strip " + std::to_string(k) + ": vertex index " + index_text(idx) +
                           " is out of range (" + std::to_string(mesh.positions.size()) + " vertices)");
          const auto c = static_cast<std::uint32_t>(idx);
          if (in_strip >= 2 && a != b && b != c && a != c) {
            if (mesh.face_count() + 1 > kMaxSceneFaces)
              body.fail_here("more than " + std::to_string(kMaxSceneFaces) + " faces (the limit)");
            if (mesh.face_indices.size() + 3 > kMaxMeshCorners)
              body.fail_here("more than " + std::to_string(kMaxMeshCorners) + " face corners (the limit)");
            const bool odd = (in_strip - 2) % 2 == 1;
            mesh.face_indices.push_back(odd ? b : a);
            mesh.face_indices.push_back(odd ? a : b);
            mesh.face_indices.push_back(c);
            mesh.face_offsets.push_back(static_cast<std::uint32_t>(mesh.face_indices.size()));
          }
          a = b;
          b = c;
          ++in_strip;
        }
      }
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
      const bool is_vertex = e.name == "vertex", is_face = e.name == "face",
                 is_strips = e.name == "tristrips";
      if ((is_face || is_strips) && !have_vertices)
        cur.fail("the " + e.name + " element comes before the vertex element");
      if (is_strips) read_strips(body, e);
      else read_element(body, e, is_vertex, is_face);
      if (!is_vertex && !is_face && !is_strips) unread.push_back({e.name, e.count});
      have_vertices = have_vertices || is_vertex;
    }
    if (mesh.face_count() == 0)
      fail(name, 0,
           h.elements.empty() ? "no faces: the file has no elements"
                              : "no faces: the file's elements are " + element_list(h));
  }

  // The elements read past, not used (their names and counts: the header does
  // not outlive run()): named in one warning.
  struct Unread {
    std::string name;
    std::uint64_t count = 0;
  };
  std::vector<Unread> unread;
  std::string unread_warning() const {
    if (unread.empty()) return {};
    std::string w = quote_input(name) + ": PLY element" + (unread.size() > 1 ? "s " : " ");
    for (std::size_t i = 0; i < unread.size(); ++i)
      w += (i ? ", \"" : "\"") + quote_input(unread[i].name, 40) + "\" (" + std::to_string(unread[i].count) +
           (unread[i].count == 1 ? " item)" : " items)");
    return w + (unread.size() > 1 ? " are not read" : " is not read");
  }
};

}  // namespace

void check_ply_header(std::string_view prefix, const std::string& name) {
  if (prefix.find("end_header") == std::string_view::npos) return;
  TextCursor cur(prefix, name);
  check_header_counts(parse_header(cur), cur);
}

PolygonMesh parse_ply(std::string_view bytes, const std::string& name, std::vector<std::string>* warnings,
                      MappedInput* input, std::size_t two_thread_min) {
  PlyReader r(bytes, name, input, two_thread_min);
  r.run();
  if (warnings && !r.unread.empty()) warnings->push_back(r.unread_warning());
  return std::move(r.mesh);
}

}  // namespace pv::mesh_detail
