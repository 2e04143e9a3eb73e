// Mesh file import: maps the file, picks the reader by extension, checks the
// result has faces.
#include "io/mesh_import.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include <sys/mman.h>
#include <unistd.h>

#include "base/input_error.hpp"
#include "io/input_file.hpp"
#include "io/mesh_import_detail.hpp"
#include "base/quote.hpp"

namespace pv {
namespace {

std::string lower_ext(const std::string& path_or_ext) {
  const auto dot = path_or_ext.rfind('.');
  std::string e = dot == std::string::npos ? path_or_ext : path_or_ext.substr(dot + 1);
  for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace

bool is_mesh_path(const std::string& path) {
  if (path.find('.') == std::string::npos) return false;
  const std::string e = lower_ext(path);
  return e == "obj" || e == "ply" || e == "stl" || e == "off";
}

namespace {

PolygonMesh parse_mesh(std::string_view bytes, const std::string& ext, const std::string& name,
                       std::vector<std::string>* warnings, mesh_detail::MappedInput* input,
                       std::size_t two_thread_min) {
  const std::string e = lower_ext(ext);
  PolygonMesh m;
  if (e == "obj") m = mesh_detail::parse_obj(bytes, name, warnings, input, two_thread_min);
  else if (e == "ply") m = mesh_detail::parse_ply(bytes, name, warnings, input, two_thread_min);
  else if (e == "stl") m = mesh_detail::parse_stl(bytes, name, input, two_thread_min);
  else if (e == "off") m = mesh_detail::parse_off(bytes, name);
  else throw InputError(name, "", "unknown mesh format '" + ext + "' (expected .obj .ply .stl .off)");
  if (m.face_count() == 0)
    throw InputError(
        name, "",
        m.positions.empty() ? "no faces (the file has no vertices)" : "no faces (only points or lines)");
  return m;
}

}  // namespace

PolygonMesh load_mesh_memory(std::string_view bytes, const std::string& ext, const std::string& name,
                             std::vector<std::string>* warnings, std::size_t two_thread_min) {
  return parse_mesh(bytes, ext, name, warnings, nullptr, two_thread_min);
}

PolygonMesh load_mesh_file(const std::string& path, std::size_t two_thread_min) {
  if (!is_mesh_path(path)) throw InputError(path, "", "not a mesh file (expected .obj .ply .stl .off)");
  // The file is mapped, not copied. A PLY header states its counts: they are
  // checked on the first bytes, before the rest is read (a 21M-face file is
  // refused without reading it).
  const InputFile file(path, kMaxMeshFileBytes, "mesh files");
  const MappedFile bytes(file);
  if (lower_ext(path) == "ply" && bytes.size() > mesh_detail::kPlyHeaderProbeBytes)
    mesh_detail::check_ply_header(bytes.bytes().substr(0, mesh_detail::kPlyHeaderProbeBytes), path);
  std::vector<std::string> warnings;
  // The OBJ and binary readers copy pieces from the file (MappedInput::read), not through the mapping.
  mesh_detail::MappedInput input(bytes.data(), bytes.size(), file.fd(), &path);
  PolygonMesh m = parse_mesh(bytes.bytes(), path, path, &warnings, &input, two_thread_min);
  for (const auto& w : warnings)
    std::fprintf(stderr, "phongview: warning: %s\n", quote_input(w, 1000).c_str());
  return m;
}

namespace mesh_detail {

const char* MappedInput::read(const char* p, std::size_t n, std::vector<char>& buffer) const {
  if (fd_ < 0 || !begin_ || p < begin_ || n > static_cast<std::size_t>(end_ - p)) return p;
  if (buffer.size() < n) buffer.resize(n);
  const auto offset = static_cast<off_t>(p - begin_);
  for (std::size_t got = 0; got < n;) {
    const ssize_t r = ::pread(fd_, buffer.data() + got, n - got, offset + static_cast<off_t>(got));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0)
      throw InputError(name_ ? *name_ : std::string(), "",
                       r < 0 ? std::string("cannot read: ") + std::strerror(errno)
                             : std::string("the file changed while it was read (it was cut short)"));
    got += static_cast<std::size_t>(r);
  }
  return buffer.data();
}

void MappedInput::release_before(const char* p) {
  if (!begin_ || p < begin_ || p > end_) return;
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const auto lo = (reinterpret_cast<std::uintptr_t>(begin_ + released_) + page - 1) / page * page;
  const auto hi = reinterpret_cast<std::uintptr_t>(p) / page * page;  // whole pages strictly below p
  if (hi < lo + kStep) return;
  ::madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_DONTNEED);  // read again from the file if need be
  released_ = static_cast<std::size_t>(reinterpret_cast<const char*>(hi) - begin_);
}

}  // namespace mesh_detail
}  // namespace pv
