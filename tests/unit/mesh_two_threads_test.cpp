// The two-thread readers (OBJ in two chunks of lines, binary PLY in two
// halves of fixed-size records) give exactly the serial reader's mesh and
// its first error.
#include <algorithm>
#include <initializer_list>
#include <string_view>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "geometry/prefault.hpp"
#include "base/input_error.hpp"
#include "io/mesh_import.hpp"
#include "io/mesh_import_detail.hpp"

namespace pv {
namespace mesh_two_threads_test {
namespace {

struct Loaded {
  PolygonMesh mesh;
  std::vector<std::string> warnings;
  std::string error;  // the InputError's message, "" when it loaded
};

// Runs load(warnings, two_thread_min) with the readers' two-thread minimum
// at two_thread_min (1: every reader that can split does): its mesh, or its InputError.
template <class Load>
Loaded loaded_under(std::size_t two_thread_min, Load load) {
  Loaded r;
  try {
    r.mesh = load(r.warnings, two_thread_min);
  } catch (const InputError& e) {
    r.error = e.what();
  }
  return r;
}

// Bytes loaded from memory, named name in errors.
Loaded load_with(const std::string& bytes, const char* ext, std::size_t two_thread_min,
                 const std::string& name = "m") {
  return loaded_under(two_thread_min, [&](std::vector<std::string>& warnings, std::size_t min) {
    return load_mesh_memory(bytes, ext, name, &warnings, min);
  });
}

// The same for a file written at path with bytes, loaded as phongview loads one.
Loaded load_file_with(const std::string& path, const std::string& bytes, std::size_t two_thread_min) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  return loaded_under(two_thread_min,
                      [&](std::vector<std::string>&, std::size_t min) { return load_mesh_file(path, min); });
}

constexpr std::size_t kSerial = std::numeric_limits<std::size_t>::max();

// The two-thread read (with the minimum at two_thread_min) equals the serial
// one, mesh, warnings and error alike.
Loaded expect_same_as_serial(const std::string& bytes, const char* ext, std::size_t two_thread_min = 1) {
  const Loaded serial = load_with(bytes, ext, kSerial), two = load_with(bytes, ext, two_thread_min);
  EXPECT_EQ(two.error, serial.error);
  EXPECT_EQ(two.warnings, serial.warnings);
  // Bit for bit (NaN coordinates included).
  EXPECT_TRUE(
      two.mesh.positions.size() == serial.mesh.positions.size() &&
      (two.mesh.positions.empty() || std::memcmp(two.mesh.positions.data(), serial.mesh.positions.data(),
                                                 two.mesh.positions.size() * sizeof(glm::dvec3)) == 0));
  EXPECT_EQ(two.mesh.face_offsets, serial.mesh.face_offsets);
  EXPECT_EQ(two.mesh.face_indices, serial.mesh.face_indices);
  return two;
}

// The line (1-based) on which text's byte `at` lies.
int line_of(const std::string& text, std::size_t at) {
  return 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n'));
}

// Where the OBJ reader splits: the first line break at or past the middle.
std::size_t split_of(const std::string& text) { return text.find('\n', text.size() / 2) + 1; }

// A strip of n quads along x: vertices 2 per column, every face given with
// negative indices counting back from the vertices so far, in all four
// corner forms, with comments, blank lines, leading blanks, n-gons and
// ignored statements between.
std::string obj_strip(int n) {
  std::string s = "# a strip\nmtllib x.mtl\n";
  for (int i = 0; i <= n; ++i) {
    s += "v " + std::to_string(i) + " 0 0\n  v " + std::to_string(i) + " 1 0.5\n";
    if (i == 0) continue;
    const char* forms[] = {"f -4 -3 -1 -2\n", "f -4/1 -3/2 -1/3 -2/4\n", "\tf -4//7 -3//7 -1//7\n",
                           "fo -4/1/1 -3/2/2 -1/3/3 -2/1/1 # a quad\n"};
    s += forms[i % 4];
    if (i % 7 == 0) s += "\nl 1 2\nvt 0 0\n";
  }
  return s;
}

// The lines before byte `at` whose first word is one of `words`.
int statements_before(const std::string& text, std::size_t at,
                      std::initializer_list<std::string_view> words) {
  int n = 0;
  for (std::size_t b = 0; b < at; b = text.find('\n', b) + 1) {
    const std::size_t w = text.find_first_not_of(" \t", b), e = text.find_first_of(" \t\n", w);
    for (const auto word : words) n += text.compare(w, e - w, word) == 0;
    if (text.find('\n', b) == std::string::npos) break;
  }
  return n;
}

// The first byte of the first face line (after blanks) at or after `at`.
std::size_t face_line_at(const std::string& text, std::size_t at) {
  std::size_t b = text.rfind('\n', at) + 1;
  while (text.compare(text.find_first_not_of(" \t", b), 2, "f ") != 0) b = text.find('\n', b) + 1;
  return b;
}

TEST(MeshTwoThreads, ObjChunksGiveTheSerialMesh) {
  const std::string obj = obj_strip(300);
  const Loaded two = expect_same_as_serial(obj, "obj");
  ASSERT_TRUE(two.error.empty()) << two.error;
  ASSERT_EQ(two.mesh.positions.size(), 602u);  // 2 per column, 301 columns
  EXPECT_EQ(two.mesh.face_count(), 300u);
  EXPECT_EQ(two.warnings.size(), 1u);
  // The first face after the split counts back past the first 2 vertices of its column, into the first chunk.
  const std::size_t f = face_line_at(obj, split_of(obj));
  ASSERT_LT(statements_before(obj, f, {"v"}) - statements_before(obj, split_of(obj), {"v"}), 4);
  const int face = statements_before(obj, f, {"f", "fo"}), vertices = statements_before(obj, f, {"v"});
  EXPECT_EQ(two.mesh.face(std::size_t(face))[0], std::uint32_t(vertices - 4));  // "f -4 ...", 0-based
  // A file of more bytes than twice the threshold but no more elements: split, counted, then read as one.
  const std::size_t elements = 602 + 300;
  ASSERT_GT(obj.size() / 2, elements);
  const Loaded one = expect_same_as_serial(obj, "obj", elements);
  EXPECT_EQ(one.mesh.positions.size(), 602u);
}

// text with the line at byte `at` replaced by `bad`.
std::string with_line_replaced(std::string text, std::size_t at, const std::string& bad) {
  return text.replace(at, text.find('\n', at) - at, bad);
}

TEST(MeshTwoThreads, ObjErrorInTheSecondChunkNamesItsLine) {
  const std::string strip = obj_strip(300);
  const std::size_t at = face_line_at(strip, strip.size() * 3 / 4);  // well inside the second chunk
  const std::string obj = with_line_replaced(strip, at, "f 1 2");
  ASSERT_GT(at, split_of(obj));
  const Loaded two = expect_same_as_serial(obj, "obj");
  EXPECT_NE(
      two.error.find("m:" + std::to_string(line_of(obj, at)) + ": a face needs at least 3 vertices, got 2"),
      std::string::npos)
      << two.error;
  // A negative index reaching before the first vertex names the vertices so far, counted over both chunks.
  const std::string back = with_line_replaced(strip, at, "f -1 -2 -100000");
  const Loaded b = expect_same_as_serial(back, "obj");
  EXPECT_NE(b.error.find("m:" + std::to_string(line_of(back, at)) +
                         ": face vertex index -100000 is out of range (" +
                         std::to_string(statements_before(back, at, {"v"})) + " vertices so far)"),
            std::string::npos)
      << b.error;
}

TEST(MeshTwoThreads, ObjErrorsInBothChunksNameTheFirst) {
  const std::string strip = obj_strip(300);
  const std::size_t early = face_line_at(strip, strip.size() / 4),
                    late = face_line_at(strip, strip.size() * 3 / 4);
  ASSERT_LT(early, split_of(strip));
  ASSERT_GT(late, split_of(strip));
  // Replaced from the end, so that `early` still points at its line.
  const std::string obj =
      with_line_replaced(with_line_replaced(strip, late, "v 1 2 x"), early, "f 1 2 99999999 0");
  const Loaded two = expect_same_as_serial(obj, "obj");
  EXPECT_NE(
      two.error.find("m:" + std::to_string(line_of(obj, early)) + ": face vertex index 0 is out of range"),
      std::string::npos)
      << two.error;
  // Forward references out of range in both chunks: checked once all is read, the first named.
  const std::string fwd =
      with_line_replaced(with_line_replaced(strip, late, "f 1 2 700"), early, "f 1 2 650");
  const Loaded f = expect_same_as_serial(fwd, "obj");
  EXPECT_NE(f.error.find("m:" + std::to_string(line_of(fwd, early)) +
                         ": face vertex index 650 is out of range (602 "),
            std::string::npos)
      << f.error;
}

// A binary little-endian PLY of a w x w grid: faces are quads split into two
// triangles, except the cells listed in `quads` (kept as one quad).
std::string ply_grid(int w, const std::vector<int>& quads = {}) {
  std::vector<std::vector<std::int32_t>> faces;
  for (int y = 0; y + 1 < w; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      const std::int32_t a = y * w + x, b = a + 1, c = a + w + 1, d = a + w;
      if (std::find(quads.begin(), quads.end(), y * (w - 1) + x) != quads.end()) {
        faces.push_back({a, b, c, d});
      } else {
        faces.push_back({a, b, c});
        faces.push_back({a, c, d});
      }
    }
  std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(w * w) +
                  "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                  std::to_string(faces.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < w * w; ++i) {
    const float p[3] = {float(i % w), float(i / w), 0.25f * float(i % 3)};
    s.append(reinterpret_cast<const char*>(p), sizeof p);
  }
  for (const auto& f : faces) {
    s += char(f.size());
    s.append(reinterpret_cast<const char*>(f.data()), 4 * f.size());
  }
  return s;
}

TEST(MeshTwoThreads, BinaryPlyHalvesGiveTheSerialMesh) {
  const Loaded two = expect_same_as_serial(ply_grid(40), "ply");
  ASSERT_TRUE(two.error.empty()) << two.error;
  EXPECT_EQ(two.mesh.positions.size(), 1600u);
  EXPECT_EQ(two.mesh.face_count(), 2u * 39 * 39);
  EXPECT_EQ(two.mesh.positions[41],
            glm::dvec3(1, 1, 0.5));  // i = 41: x 41 % 40, y 41 / 40, z 0.25 * (41 % 3)
  // The last face: the second triangle of the last cell, (a, c, d) with a = 38 * 40 + 38.
  const auto last = two.mesh.face(two.mesh.face_count() - 1);
  EXPECT_EQ(std::vector<std::uint32_t>(last.begin(), last.end()),
            (std::vector<std::uint32_t>{1558, 1599, 1598}));
}

TEST(MeshTwoThreads, BinaryPlyMixedFaceSizesFallBackToSerial) {
  // A quad in the first half, one in the second, one as the very last face.
  const int cells = 39 * 39;
  for (const std::vector<int>& quads :
       {std::vector<int>{10}, std::vector<int>{cells * 3 / 4}, std::vector<int>{cells - 1},
        std::vector<int>{5, cells / 2, cells - 1}}) {
    const Loaded two = expect_same_as_serial(ply_grid(40, quads), "ply");
    ASSERT_TRUE(two.error.empty()) << two.error;
    EXPECT_EQ(two.mesh.face_count(), 2u * cells - quads.size());
  }
}

TEST(MeshTwoThreads, BinaryPlyErrorInEitherHalfIsTheSerialReaders) {
  std::string ply = ply_grid(40);
  const std::size_t face_bytes = 13, faces = 2 * 39 * 39, body = ply.size() - faces * face_bytes;
  for (std::size_t face : {std::size_t(100), faces * 3 / 4}) {
    std::string bad = ply;
    const std::int32_t out = 1600;  // one past the last vertex
    std::memcpy(&bad[body + face * face_bytes + 1 + 4], &out, 4);
    const Loaded two = expect_same_as_serial(bad, "ply");
    EXPECT_NE(two.error.find("face vertex index 1600 is out of range (1600 vertices)"), std::string::npos)
        << two.error;
  }
}

}  // namespace
}  // namespace mesh_two_threads_test
}  // namespace pv

namespace pv {
namespace mesh_two_threads_test {
namespace {

// Damaged files (bytes overwritten, cut short) read alike on both paths:
// the same mesh or the same first error, wherever the split falls.
TEST(MeshTwoThreads, DamagedFilesReadAlikeOnBothPaths) {
  const std::pair<std::string, const char*> files[] = {
      {obj_strip(60), "obj"}, {ply_grid(12), "ply"}, {ply_grid(12, {3, 50, 120}), "ply"}};
  std::uint64_t rng = 0x9e3779b97f4a7c15ull;
  const auto next = [&] { return (rng = rng * 6364136223846793005ull + 1442695040888963407ull) >> 33; };
  const char bytes[] = {'\n', ' ', '-', '/', '0', '3', 'v', 'f', '\0', '\x7f', '\x04', '\xff'};
  for (const auto& [file, ext] : files)
    for (int round = 0; round < 150; ++round) {
      std::string bad = file;
      for (int k = 0; k < 1 + round % 4; ++k) bad[next() % bad.size()] = bytes[next() % sizeof bytes];
      if (round % 5 == 0) bad.resize(next() % bad.size());
      SCOPED_TRACE(std::string(ext) + " round " + std::to_string(round));
      expect_same_as_serial(bad, ext);
    }
}

}  // namespace
}  // namespace mesh_two_threads_test
}  // namespace pv

namespace pv {
namespace mesh_two_threads_test {
namespace {

// A binary STL of a w x w grid of quads as triangle pairs, every corner stored
// apart (as STL does), with -0 for +0 in the upper half's copies of one row
// and a NaN corner in each half: the halves' welds, merged, number every
// position where it first appears, as the serial weld does.
std::string stl_grid(int w) {
  std::string s(80, ' ');
  const auto n = static_cast<std::uint32_t>(2 * (w - 1) * (w - 1));
  s.append(reinterpret_cast<const char*>(&n), 4);
  std::uint32_t t = 0;
  const auto corner = [&](int x, int y) {
    float p[3] = {float(x), float(y), 0.0f};
    if (t >= n / 2 && y == w / 2) p[2] = -0.0f;  // the row the two halves share
    if (t == 7 || t == n - 5) p[0] = std::numeric_limits<float>::quiet_NaN();
    s.append(reinterpret_cast<const char*>(p), sizeof p);
  };
  for (int y = 0; y + 1 < w; ++y)
    for (int x = 0; x + 1 < w; ++x)
      for (int k = 0; k < 2; ++k, ++t) {
        s.append(12, '\0');  // the stored normal, ignored
        corner(x, y);
        k == 0 ? corner(x + 1, y) : corner(x + 1, y + 1);
        k == 0 ? corner(x + 1, y + 1) : corner(x, y + 1);
        s.append(2, '\0');
      }
  return s;
}

TEST(MeshTwoThreads, BinaryStlHalvesWeldToTheSerialMesh) {
  const std::string stl = stl_grid(30);
  const Loaded two = expect_same_as_serial(stl, "stl");
  ASSERT_TRUE(two.error.empty()) << two.error;
  EXPECT_EQ(two.mesh.face_count(), 2u * 29 * 29);
  // 900 grid points, plus the NaN-x corners of triangles 7 (y = 0, 1, 1) and
  // n - 5 (y = 28, 29, 29): 2 distinct bit patterns each, 904 in all.
  EXPECT_EQ(two.mesh.positions.size(), 904u);
  // The shared row: the upper half's -0 copies are the lower half's +0 positions.
  const glm::dvec3 mid(7, 15, 0);
  EXPECT_EQ(std::count(two.mesh.positions.begin(), two.mesh.positions.end(), mid), 1);
  // Positions are numbered in order of first appearance: the first triangle's corners are 0, 1, 2.
  const auto first = two.mesh.face(0);
  EXPECT_EQ(std::vector<std::uint32_t>(first.begin(), first.end()), (std::vector<std::uint32_t>{0, 1, 2}));
}

// Files are read in pieces copied from the file (binary STL and PLY, several
// pieces of kReadPieceBytes here, on two threads): the mesh, or the first
// error, of the same bytes read from memory by the serial reader.
TEST(MeshTwoThreads, FilesReadInPiecesGiveTheMemoryMesh) {
  std::string bad_ply = ply_grid(300);
  const std::size_t faces = 2 * 299 * 299, body = bad_ply.size() - faces * 13;
  const std::int32_t out =
      90000;  // one past the last vertex, in face 150,000 (the second half's third piece)
  std::memcpy(&bad_ply[body + 150000 * 13 + 1 + 8], &out, 4);
  const std::pair<std::string, const char*> files[] = {
      {stl_grid(200), "stl"}, {ply_grid(300), "ply"}, {bad_ply, "ply"}};
  for (const auto& [bytes, ext] : files) {
    ASSERT_GT(bytes.size(), 2 * mesh_detail::kReadPieceBytes);
    const std::string path =
        (std::filesystem::temp_directory_path() / (std::string("pv_pieces.") + ext)).string();
    const Loaded memory = load_with(bytes, ext, kSerial, path), file = load_file_with(path, bytes, 1);
    std::filesystem::remove(path);
    const bool damaged = &bytes == &files[2].first;
    SCOPED_TRACE(path + (damaged ? " (damaged)" : ""));
    EXPECT_EQ(file.error, memory.error);
    if (damaged) EXPECT_NE(file.error.find("face vertex index 90000 is out of range"), std::string::npos);
    else EXPECT_EQ(file.mesh.face_count(), ext == std::string("stl") ? 2u * 199 * 199 : faces);
    EXPECT_TRUE(file.mesh.positions.size() == memory.mesh.positions.size() &&
                (file.mesh.positions.empty() ||
                 std::memcmp(file.mesh.positions.data(), memory.mesh.positions.data(),
                             file.mesh.positions.size() * sizeof(glm::dvec3)) == 0));  // bit for bit, NaN too
    EXPECT_EQ(file.mesh.face_offsets, memory.mesh.face_offsets);
    EXPECT_EQ(file.mesh.face_indices, memory.mesh.face_indices);
  }
}

// An OBJ file of several pieces with a line longer than a piece, read from the
// file serially and on two threads: every vertex and face where the strip
// puts them, and an error past the long line named at its own line.
TEST(MeshTwoThreads, ObjFileReadInPiecesOfWholeLines) {
  const int n = 60000;
  std::string obj = obj_strip(n);
  const std::size_t long_at = obj.find('\n', mesh_detail::kReadPieceBytes + 1000) + 1;
  obj.insert(long_at, "# " + std::string(3 * mesh_detail::kReadPieceBytes / 2, 'x') + "\n");
  ASSERT_GT(obj.size(), 4 * mesh_detail::kReadPieceBytes);
  const std::string path = (std::filesystem::temp_directory_path() / "pv_pieces.obj").string();
  for (const std::size_t min_elements : {kSerial, std::size_t(1)}) {
    SCOPED_TRACE(min_elements == 1 ? "two threads" : "serial");
    const Loaded r = load_file_with(path, obj, min_elements);
    ASSERT_TRUE(r.error.empty()) << r.error;
    ASSERT_EQ(r.mesh.positions.size(), 2u * (n + 1));
    ASSERT_EQ(r.mesh.face_count(), std::size_t(n));
    int wrong = 0;
    for (int i = 0; i < 2 * (n + 1); ++i)
      wrong += r.mesh.positions[std::size_t(i)] != glm::dvec3(i / 2, i % 2, 0.5 * (i % 2));
    for (int i = 1; i <= n; ++i) {  // column i's face: "-4 -3 -1 [-2]" back from its 2 (i + 1) vertices
      const auto f = r.mesh.face(std::size_t(i - 1));
      const std::vector<std::uint32_t> want =
          i % 4 == 2 ? std::vector<std::uint32_t>{2u * i - 2, 2u * i - 1, 2u * i + 1}
                     : std::vector<std::uint32_t>{2u * i - 2, 2u * i - 1, 2u * i + 1, 2u * i};
      wrong += std::vector<std::uint32_t>(f.begin(), f.end()) != want;
    }
    EXPECT_EQ(wrong, 0);
    // A bad face in the last piece, after the long line.
    const std::size_t late = face_line_at(obj, obj.size() - 2000);
    const Loaded bad = load_file_with(path, with_line_replaced(obj, late, "f 1 2 999999999"), min_elements);
    EXPECT_NE(bad.error.find(":" + std::to_string(line_of(obj, late)) + ": face vertex index 999999999"),
              std::string::npos)
        << bad.error;
  }
  std::filesystem::remove(path);
}

// resize_prefaulted is resize: the old elements kept, the new ones zero, above
// and below the size from which it faults the new storage in first.
TEST(MeshTwoThreads, ResizePrefaultedIsResize) {
  for (const std::size_t n : {std::size_t(1000), std::size_t(5'000'000)}) {
    std::vector<std::uint32_t> v = {7, 8, 9};
    resize_prefaulted(v, n);
    ASSERT_EQ(v.size(), n);
    EXPECT_EQ(v[0], 7u);
    EXPECT_EQ(v[2], 9u);
    EXPECT_EQ(std::count(v.begin() + 3, v.end(), 0u), std::ptrdiff_t(n - 3));
    resize_prefaulted(v, 2);  // shrinking, as resize
    EXPECT_EQ(v, (std::vector<std::uint32_t>{7, 8}));
  }
}

}  // namespace
}  // namespace mesh_two_threads_test
}  // namespace pv
