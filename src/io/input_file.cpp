// Opening and reading input files: regular files only, bounded in size.
#include "io/input_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <algorithm>
#include <cstring>
#include <mutex>

#include "base/input_error.hpp"
#include "base/quote.hpp"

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

namespace {

// The SIGBUS guard of mapped files: the message names the last file mapped
// (mappings are held one at a time, while a mesh is parsed); the handler only
// writes it and exits, which is safe in a signal handler.
std::mutex g_guard_mutex;
int g_guards = 0;
struct sigaction g_previous {};
char g_message[1200];
std::size_t g_message_size = 0;

extern "C" void on_sigbus(int) {
  [[maybe_unused]] const auto n = ::write(2, g_message, g_message_size);
  ::_exit(2);
}

void guard_sigbus(const std::string& path) {
  const std::lock_guard<std::mutex> lock(g_guard_mutex);
  const std::string m = "phongview: error: " + quote_input(path, 1000) +
                        ": the file changed while it was read (it was cut short)\n";
  g_message_size = std::min(m.size(), sizeof g_message);
  std::memcpy(g_message, m.data(), g_message_size);
  if (g_guards++ > 0) return;
  struct sigaction sa {};
  sa.sa_handler = on_sigbus;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGBUS, &sa, &g_previous);
}

void unguard_sigbus() {
  const std::lock_guard<std::mutex> lock(g_guard_mutex);
  if (--g_guards == 0) ::sigaction(SIGBUS, &g_previous, nullptr);
}

}  // namespace

MappedFile::MappedFile(const InputFile& file) : size_(static_cast<std::size_t>(file.size())) {
  if (size_ == 0) return;  // nothing to map: an empty view
  void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, file.fd(), 0);
  if (p == MAP_FAILED)
    throw InputError(file.path(), "", std::string("cannot map the file: ") + std::strerror(errno));
  data_ = static_cast<char*>(p);
  ::madvise(data_, size_, MADV_SEQUENTIAL);  // read ahead; pages behind the reader can go
  guard_sigbus(file.path());
  guarded_ = true;
}

MappedFile::~MappedFile() {
  if (data_) ::munmap(data_, size_);
  if (guarded_) unguard_sigbus();
}

std::string read_input_file(const std::string& path, std::uintmax_t max_bytes, const char* kind) {
  return InputFile(path, max_bytes, kind).read_all();
}

}  // namespace pv
