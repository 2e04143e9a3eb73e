// OutputFile: the target changes only on commit, keeps its permissions, and a
// failed write throws naming the path with the reason.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/input_error.hpp"
#include "io/output_file.hpp"

namespace pv {
namespace output_file_test {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const char* name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(OutputFile, ReplacesOnlyOnCommit) {
  const fs::path d = fresh_dir("pv_output_file_test");
  const fs::path target = d / "out.txt";
  write_file_atomically(target.string(), "old");
  ::chmod(target.c_str(), 0640);
  {
    OutputFile f(target.string());
    ASSERT_TRUE(f.write("new", 3));
    EXPECT_EQ(slurp(target), "old");  // not yet
  }                                   // dropped without commit
  EXPECT_EQ(slurp(target), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1) << "temporary file left";
  {
    OutputFile f(target.string());
    std::string big(200000, 'x');  // more than the buffer
    ASSERT_TRUE(f.write(big.data(), big.size()));
    f.commit();
  }
  EXPECT_EQ(slurp(target).size(), 200000u);
  struct stat st {};
  ASSERT_EQ(::stat(target.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  fs::remove_all(d);
}

TEST(OutputFile, FailuresNameThePathAndTheReason) {
  try {
    write_file_atomically("/dev/full", std::string(100, 'x'));
    FAIL() << "writing /dev/full succeeded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/full: cannot write: " + std::string(std::strerror(ENOSPC)));
  }
  EXPECT_THROW(write_file_atomically("/nonexistent-dir/x.png", "x"), InputError);
  EXPECT_THROW(write_file_atomically(fs::temp_directory_path().string(), "x"), InputError);
}

}  // namespace
}  // namespace output_file_test
}  // namespace pv
