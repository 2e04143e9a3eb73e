// Files phongview writes (PNG images, scenes, reports): never half written.
// A regular file (or a new one) is written to a temporary file in the same
// folder, flushed to disk and renamed over the target only when every byte
// made it; on failure the old file is untouched. An existing target that is
// not a regular file (/dev/null, /dev/stdout, a FIFO with a reader) is written
// in place, every write checked (renaming over a device would replace it).
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace pv {

class OutputFile {
 public:
  // Throws InputError(path, "", "cannot write: <reason>") when it cannot start.
  explicit OutputFile(const std::string& path);
  ~OutputFile();  // without commit(): the temporary file is removed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Buffered; false once any write has failed (error() says why).
  bool write(const void* data, std::size_t n);
  const std::string& error() const { return error_; }
  // Flushes, syncs, closes and renames over the target; throws InputError
  // naming the path and the first failure's reason.
  void commit();
  const std::string& path() const { return path_; }

 private:
  bool flush();
  void record_errno(const char* what);
  std::string path_, target_, temp_;  // temp_ empty: writing the target in place
  int fd_ = -1;
  bool regular_ = true;
  std::string buffer_, error_;
};

// The whole of bytes to path, atomically as above.
void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace pv
