// Mesh files are mapped, not copied: the bytes read through the mapping, and
// a file cut short while it is mapped ends the process with a clear error
// (exit status 2) instead of a bare SIGBUS.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "scene/input_file.hpp"

namespace pv {
namespace {

std::string write_temp(const std::string& name, const std::string& bytes) {
  const std::string path = (std::filesystem::temp_directory_path() / ("pv_mapped_" + name)).string();
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  return path;
}

TEST(MappedFile, ReadsTheFilesBytes) {
  const std::string text = "v 1 2 3\nf 1 1 1\n";
  const std::string path = write_temp("small.obj", text);
  {
    const InputFile file(path, 1 << 20, "mesh files");
    const MappedFile mapped(file);
    EXPECT_EQ(mapped.bytes(), text);
  }
  const std::string empty = write_temp("empty.obj", "");
  {
    const InputFile file(empty, 1 << 20, "mesh files");
    EXPECT_EQ(MappedFile(file).size(), 0u);
  }
  std::filesystem::remove(path);
  std::filesystem::remove(empty);
}

TEST(MappedFileDeathTest, FileCutShortWhileMappedIsAClearError) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const std::string path = write_temp("cut.obj", std::string(1 << 16, 'x'));
  EXPECT_EXIT(
      {
        const InputFile file(path, 1 << 20, "mesh files");
        const MappedFile mapped(file);
        std::filesystem::resize_file(path, 0);   // another program truncates it
        volatile char c = mapped.data()[40000];  // a page past the new end
        (void)c;
        ::_exit(0);
      },
      testing::ExitedWithCode(2), "the file changed while it was read");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace pv
