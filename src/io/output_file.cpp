// Atomic output files: temporary file, fsync, rename.
#include "io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

#include "base/input_error.hpp"

namespace pv {
namespace {

constexpr std::size_t kBufferBytes = 1 << 16;

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw InputError(path, "", "cannot write: " + why);
}

std::string folder_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

// A symbolic link is written through: the file it names is replaced.
std::string resolve_link(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
  char real[PATH_MAX];
  return ::realpath(path.c_str(), real) ? std::string(real) : path;
}

}  // namespace

OutputFile::OutputFile(const std::string& requested) : path_(requested) {
  if (requested.empty()) fail(requested, "empty file name");
  if (requested.find('\0') != std::string::npos) fail(requested, "the file name contains a NUL byte");
  const std::string target = resolve_link(requested);
  struct stat st {};
  const bool exists = ::stat(target.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) fail(requested, "it is a directory");
  regular_ = !exists || S_ISREG(st.st_mode);
  // The rename would replace a file its owner made read-only (the folder
  // allows it): refused as a plain open() for writing would be, the old file kept.
  if (exists && regular_ && ::faccessat(AT_FDCWD, target.c_str(), W_OK, AT_EACCESS) != 0)
    fail(requested, std::strerror(errno));
  if (!regular_) {
    // O_NONBLOCK: a FIFO without a reader fails (ENXIO) instead of blocking.
    fd_ = ::open(target.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd_ < 0) fail(requested, std::strerror(errno));
    ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
    return;
  }
  std::string name = target.substr(target.rfind('/') == std::string::npos ? 0 : target.rfind('/') + 1);
  temp_ = folder_of(target) + "/." + name + ".tmp-XXXXXX";
  fd_ = ::mkstemp(temp_.data());
  if (fd_ < 0) {
    const int err = errno;
    temp_.clear();
    fail(requested, std::strerror(err));
  }
  ::fcntl(fd_, F_SETFD, FD_CLOEXEC);
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd_, exists ? (st.st_mode & 07777) : (0666 & ~mask));  // as a plain open() would have made it
  target_ = target;
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

void OutputFile::record_errno(const char* what) {
  if (error_.empty()) error_ = std::string(what) + std::strerror(errno);
}

bool OutputFile::flush() {
  std::size_t done = 0;
  while (done < buffer_.size() && error_.empty()) {
    const ssize_t r = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) {
      if (r == 0) errno = EIO;
      record_errno("");
      break;
    }
    done += static_cast<std::size_t>(r);
  }
  buffer_.clear();
  return error_.empty();
}

bool OutputFile::write(const void* data, std::size_t n) {
  if (!error_.empty()) return false;
  if (buffer_.size() + n > kBufferBytes && !flush()) return false;
  buffer_.append(static_cast<const char*>(data), n);
  return buffer_.size() < kBufferBytes || flush();
}

void OutputFile::commit() {
  flush();
  if (error_.empty() && regular_ && ::fsync(fd_) != 0) record_errno("");
  if (::close(fd_) != 0) record_errno("");
  fd_ = -1;
  if (!error_.empty()) fail(path_, error_);
  if (temp_.empty()) return;
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    record_errno("");
    fail(path_, error_);
  }
  temp_.clear();
  // The rename itself reaches the disk with the folder's entry.
  if (const int dir = ::open(folder_of(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
  OutputFile out(path);
  out.write(bytes.data(), bytes.size());
  out.commit();
}

}  // namespace pv
