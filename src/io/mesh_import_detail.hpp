// Internals of mesh import shared by the format readers: a text cursor that
// counts lines, errors naming file and line, and the per-format parsers.
#pragma once
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "base/input_error.hpp"
#include "base/parallel.hpp"
#include "geometry/polygon_mesh.hpp"
#include "scene/scene_limits.hpp"

namespace pv::mesh_detail {

[[noreturn]] inline void fail(const std::string& file, int line, const std::string& msg) {
  throw InputError(file, "", msg, line);
}

// Reads whitespace-separated tokens; '\n' advances the line number.
class TextCursor {
 public:
  // first_line: the line text starts on (a chunk of a file read in parts).
  TextCursor(std::string_view text, const std::string& file, int first_line = 1)
      : p_(text.data()), end_(text.data() + text.size()), file_(file), line_(first_line) {}
  // Goes on in the next piece of the same file, which starts on first_line.
  void restart(std::string_view text, int first_line) {
    p_ = text.data();
    end_ = text.data() + text.size();
    line_ = first_line;
  }

  bool at_end() const { return p_ >= end_; }
  int line() const { return line_; }
  const char* pos() const { return p_; }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }
  [[noreturn]] void fail(const std::string& msg) const { mesh_detail::fail(file_, line_, msg); }
  const std::string& file() const { return file_; }

  // Skips spaces, tabs and carriage returns on the current line.
  void skip_blanks() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r')) ++p_;
  }
  // Skips all whitespace, newlines and '#' comments.
  void skip_space_and_comments() {
    while (p_ < end_) {
      if (*p_ == '\n') ++line_;
      if (*p_ == '#') {
        while (p_ < end_ && *p_ != '\n') ++p_;
        continue;
      }
      if (*p_ != ' ' && *p_ != '\t' && *p_ != '\r' && *p_ != '\n') return;
      ++p_;
    }
  }
  bool at_line_end() {
    skip_blanks();
    return p_ >= end_ || *p_ == '\n' || *p_ == '#';
  }
  // Moves past the next newline.
  void next_line() {
    while (p_ < end_ && *p_ != '\n') ++p_;
    if (p_ < end_) {
      ++p_;
      ++line_;
    }
  }
  // The next token on the current line ("" at the end of the line).
  std::string_view word() {
    skip_blanks();
    const char* b = p_;
    while (p_ < end_ && *p_ != ' ' && *p_ != '\t' && *p_ != '\r' && *p_ != '\n') ++p_;
    return {b, static_cast<std::size_t>(p_ - b)};
  }
  double number(const char* what) {
    skip_blanks();
    if (p_ < end_ && *p_ == '+') ++p_;
    double v = 0.0;
    const auto r = std::from_chars(p_, end_, v);
    if (r.ec == std::errc::result_out_of_range) fail(std::string("number out of range for ") + what);
    if (r.ec != std::errc() || !ends_token(r.ptr)) fail(std::string("expected a number for ") + what);
    p_ = r.ptr;
    return v;
  }
  long long integer(const char* what) {
    skip_blanks();
    if (p_ < end_ && *p_ == '+') ++p_;
    long long v = 0;
    const auto r = std::from_chars(p_, end_, v);
    if (r.ec != std::errc() || !ends_token(r.ptr)) fail(std::string("expected an integer for ") + what);
    p_ = r.ptr;
    return v;
  }
  void set_pos(const char* p) { p_ = p; }

 private:
  bool ends_token(const char* q) const {
    return q >= end_ || *q == ' ' || *q == '\t' || *q == '\r' || *q == '\n' || *q == '/' || *q == '#';
  }
  const char* p_;
  const char* end_;
  const std::string& file_;
  int line_;
};

// Counts a reader is about to store, against the limits (scene_limits.hpp);
// called before the allocation they size. line 0: no line to name.
inline void check_counts(const std::string& file, int line, std::uint64_t vertices, std::uint64_t faces,
                         std::uint64_t corners = 0) {
  if (vertices > kMaxSceneVertices)
    fail(file, line, "more than " + std::to_string(kMaxSceneVertices) + " vertices (the limit)");
  if (faces > kMaxSceneFaces)
    fail(file, line, "more than " + std::to_string(kMaxSceneFaces) + " faces (the limit)");
  if (corners > kMaxMeshCorners)
    fail(file, line, "more than " + std::to_string(kMaxMeshCorners) + " face corners (the limit)");
}
inline void check_face_size(const std::string& file, int line, std::uint64_t n) {
  if (n > kMaxFaceVertices)
    fail(file, line, "a face of more than " + std::to_string(kMaxFaceVertices) + " vertices (the limit)");
}

// How much of a PLY file is read first to check its header's counts.
inline constexpr std::size_t kPlyHeaderProbeBytes = 64 << 10;
// Checks the element counts of a PLY header found in prefix (the first bytes
// of the file); does nothing when the header does not end within prefix.
void check_ply_header(std::string_view prefix, const std::string& name);

// A mapped input file as its readers see it. Two services:
// - read(p, n, buffer): the n bytes at p, copied from the file with pread into
//   a buffer the reader reuses, when the input has a file; p itself when it is
//   bytes in memory. The OBJ reader (in pieces of whole lines) and the
//   fixed-record binary readers (STL, PLY) go through it: a piece copied into
//   a buffer that stays in the cache costs one system call, where reading the
//   mapping costs a page fault every 4 KiB, and the file's pages then never
//   count in the process's memory.
// - release_before(p): for a reader that reads the mapping itself (binary
//   PLY's face lists of mixed sizes), the input bytes it has passed and will
//   not read again are handed back to the system while it reads on (the
//   file's bytes and the mesh built from them are then never both held
//   whole): the whole pages below p, once they add up to kStep. A dropped page
//   would read again from the file.
// Without bytes of its own (default-constructed) it does neither.
class MappedInput {
 public:
  MappedInput() = default;
  // begin: the mapping of file offset 0; fd: the open file, or -1 for bytes
  // in memory; name: the file named in errors.
  MappedInput(char* begin, std::size_t size, int fd = -1, const std::string* name = nullptr)
      : begin_(begin), end_(begin + size), fd_(fd), name_(name) {}
  void release_before(const char* p);
  // The n bytes at p, which must lie within the input: a copy in buffer (grown
  // to n when smaller) when there is a file, else p. A short read (the file
  // cut while it was read) or a read error is an InputError naming the file.
  const char* read(const char* p, std::size_t n, std::vector<char>& buffer) const;

 private:
  static constexpr std::size_t kStep = 8u << 20;
  char* begin_ = nullptr;  // file offset 0
  char* end_ = nullptr;
  std::size_t released_ = 0;  // bytes from begin_ already given back
  int fd_ = -1;
  const std::string* name_ = nullptr;
};

// input ? input->read(p, n, buffer) : p.
inline const char* read_input(const MappedInput* input, const char* p, std::size_t n,
                              std::vector<char>& buffer) {
  return input ? input->read(p, n, buffer) : p;
}

// Bytes per piece a reader copies at a time with MappedInput::read: small
// enough to stay in the cache, large enough that the calls cost little.
inline constexpr std::size_t kReadPieceBytes = 1u << 20;

// Calls each(piece) for consecutive pieces of text (bytes of the input, or of
// memory when input is null) that end just after a newline, the last one at
// text's end: whole lines, about kReadPieceBytes at a time (more for a longer
// line), copied through input->read when there is an input. A text reader
// that keeps no state between lines reads the pieces as it would the text.
template <class Each>
void for_each_line_piece(const MappedInput* input, std::string_view text, Each&& each) {
  std::vector<char> buffer;
  for (std::size_t at = 0; at < text.size();) {
    for (std::size_t want = std::min(kReadPieceBytes, text.size() - at);;
         want = std::min(2 * want, text.size() - at)) {
      const std::string_view piece(read_input(input, text.data() + at, want, buffer), want);
      const std::size_t nl = at + want == text.size() ? want - 1 : piece.rfind('\n');
      if (nl == std::string_view::npos) continue;  // a line longer than the piece: a larger one
      each(piece.substr(0, nl + 1));
      at += nl + 1;
      break;
    }
  }
}

// Calls each(records, k0, k1) for consecutive pieces of the fixed-size
// records [first, last) that start at base, stride bytes each, about
// kReadPieceBytes at a time, copied through input->read when there is an
// input; records points at record k0. each returns false to stop.
template <class Each>
void for_each_record_piece(const MappedInput* input, const char* base, std::size_t first, std::size_t last,
                           std::size_t stride, Each&& each) {
  const std::size_t piece = std::max<std::size_t>(1, kReadPieceBytes / stride);  // records at a time
  std::vector<char> buffer;
  for (std::size_t k0 = first; k0 < last; k0 += piece) {
    const std::size_t k1 = std::min(last, k0 + piece);
    if (!each(read_input(input, base + k0 * stride, (k1 - k0) * stride, buffer), k0, k1)) return;
  }
}

// The readers: bytes in, polygon mesh out (indices validated), or InputError.
// input (optional): the mapped file the bytes are, read through it in pieces
// (OBJ, binary STL and PLY) or told how far the reader has got (binary PLY's
// face lists of mixed sizes). two_thread_min: the elements from which a
// reader splits its work over two threads (base/parallel.hpp); the result is
// the same either way.
PolygonMesh parse_obj(std::string_view bytes, const std::string& name, std::vector<std::string>* warnings,
                      MappedInput* input = nullptr, std::size_t two_thread_min = kTwoThreadMinItems);
PolygonMesh parse_ply(std::string_view bytes, const std::string& name, std::vector<std::string>* warnings,
                      MappedInput* input = nullptr, std::size_t two_thread_min = kTwoThreadMinItems);
PolygonMesh parse_stl(std::string_view bytes, const std::string& name, MappedInput* input = nullptr,
                      std::size_t two_thread_min = kTwoThreadMinItems);
PolygonMesh parse_off(std::string_view bytes, const std::string& name);

}  // namespace pv::mesh_detail
