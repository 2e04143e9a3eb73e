// Opening input files (scenes, meshes, meshes named by a scene): only regular
// files, never more than a documented size, so that a FIFO, a device or a
// directory is refused in one line instead of hanging or growing without bound.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace pv {

inline constexpr std::uintmax_t kMaxMeshFileBytes = 512ull << 20;  // a mesh file (.obj .ply .stl .off)

// Why path cannot be opened as an input, "" when it can: a NUL byte in the
// name, not found, a directory, a FIFO, a device or socket, no permission.
std::string input_file_problem(const std::string& path);

// An open regular input file. Opening never blocks (O_NONBLOCK, so a FIFO
// without a writer cannot hang) and checks the kind and the size first.
// Errors are InputError(path, "", reason); kind names the limit ("scene files").
class InputFile {
 public:
  InputFile(const std::string& path, std::uintmax_t max_bytes, const char* kind);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  std::uintmax_t size() const { return size_; }
  // The first n bytes (fewer when the file is shorter).
  std::string read_prefix(std::size_t n) const;
  // The whole file, at most size() bytes: the size known before allocating.
  std::string read_all() const { return read_prefix(static_cast<std::size_t>(size_)); }
  int fd() const { return fd_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  std::uintmax_t size_ = 0;
};

// An open input file's bytes mapped read-only: no buffer is zeroed and no
// byte copied, the pages come from the page cache as they are first read, and
// those a reader has passed can be dropped (madvise) and would read again from
// the file. A file cut short by another program while it is mapped would make
// the next read of a lost page a SIGBUS: while a mapping is held, that signal
// ends the process with "the file changed while it was read" and exit status 2.
class MappedFile {
 public:
  explicit MappedFile(const InputFile& file);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  char* data() const { return data_; }
  std::size_t size() const { return size_; }
  std::string_view bytes() const { return {data_, size_}; }

 private:
  char* data_ = nullptr;
  std::size_t size_ = 0;
  bool guarded_ = false;
};

// InputFile(path, max_bytes, kind).read_all().
std::string read_input_file(const std::string& path, std::uintmax_t max_bytes, const char* kind);

}  // namespace pv
