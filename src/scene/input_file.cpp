// Opening and reading input files: regular files only, bounded in size.
#include "scene/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "scene/input_error.hpp"
#include "scene/quote.hpp"

namespace pv {
namespace {

// The kind of a non-regular file, for the message.
std::string kind_problem(const struct stat& st, const std::string& shown) {
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return shown + " is a directory, not a file";
  if (S_ISFIFO(st.st_mode)) return shown + " is a FIFO (named pipe), not a regular file";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return shown + " is a device, not a regular file";
  if (S_ISSOCK(st.st_mode)) return shown + " is a socket, not a regular file";
  return shown + " is not a regular file";
}

std::string errno_problem(int err, const std::string& shown) {
  if (err == ENOENT || err == ENOTDIR) return "file not found: " + shown;
  if (err == EACCES || err == EPERM) return shown + " cannot be read (permission denied)";
  return shown + " cannot be opened: " + std::strerror(err);
}

}  // namespace

std::string input_file_problem(const std::string& path) {
  if (path.find('\0') != std::string::npos)
    return "the file name '" + quote_input(path) + "' contains a NUL byte";
  const std::string shown = quote_input(path);
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return errno_problem(errno, shown);
  if (std::string p = kind_problem(st, shown); !p.empty()) return p;
  if (::access(path.c_str(), R_OK) != 0) return errno_problem(errno, shown);
  return "";
}

InputFile::InputFile(const std::string& path, std::uintmax_t max_bytes, const char* kind) : path_(path) {
  if (path.find('\0') != std::string::npos) throw InputError(path, "", input_file_problem(path));
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd_ < 0) throw InputError(path, "", errno_problem(errno, quote_input(path)));
  struct stat st {};
  std::string p = ::fstat(fd_, &st) != 0 ? std::string("cannot stat: ") + std::strerror(errno)
                                         : kind_problem(st, quote_input(path));
  if (!p.empty()) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(path, "", p);
  }
  size_ = static_cast<std::uintmax_t>(st.st_size);
  if (size_ > max_bytes) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(path, "",
                     "file of " + std::to_string(size_) + " bytes exceeds the limit of " +
                         std::to_string(max_bytes) + " bytes for " + kind);
  }
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

std::string InputFile::read_prefix(std::size_t n) const {
  if (n > size_) n = static_cast<std::size_t>(size_);
  std::string out(n, '\0');
  std::size_t got = 0;
  while (got < n) {
    const ssize_t r = ::pread(fd_, out.data() + got, n - got, static_cast<off_t>(got));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throw InputError(path_, "", std::string("read error: ") + std::strerror(errno));
    if (r == 0) break;  // shrunk since it was opened: what is there
    got += static_cast<std::size_t>(r);
  }
  out.resize(got);
  return out;
}

std::string read_input_file(const std::string& path, std::uintmax_t max_bytes, const char* kind) {
  return InputFile(path, max_bytes, kind).read_all();
}

}  // namespace pv
