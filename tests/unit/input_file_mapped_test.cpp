// Mesh files are mapped, not copied: the bytes read through the mapping (or in
// pieces copied with pread, MappedInput), and
// a file cut short while it is mapped ends the process with a clear error
// (exit status 2) instead of a bare SIGBUS.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../support/files.hpp"
#include "base/input_error.hpp"
#include "io/input_file.hpp"
#include "io/mesh_import_detail.hpp"

namespace pv {
namespace input_file_mapped_test {
namespace {

TEST(MappedFile, ReadsTheFilesBytes) {
  const std::string text = "v 1 2 3\nf 1 1 1\n";
  const std::string path = test::write_temp_file("pv_mapped_small.obj", text);
  {
    const InputFile file(path, 1 << 20, "mesh files");
    const MappedFile mapped(file);
    EXPECT_EQ(mapped.bytes(), text);
  }
  const std::string empty = test::write_temp_file("pv_mapped_empty.obj", "");
  {
    const InputFile file(empty, 1 << 20, "mesh files");
    EXPECT_EQ(MappedFile(file).size(), 0u);
  }
  std::filesystem::remove(path);
  std::filesystem::remove(empty);
}

TEST(MappedFileDeathTest, FileCutShortWhileMappedIsAClearError) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const std::string path = test::write_temp_file("pv_mapped_cut.obj", std::string(1 << 16, 'x'));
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

// The readers' pieces: copies of the file's bytes read with pread, the
// mapping's pages untouched; a file cut short while it is read is an error
// that names it, not a signal.
TEST(MappedInput, ReadsPiecesFromTheFile) {
  std::string text(3 << 20, '\0');
  for (std::size_t i = 0; i < text.size(); ++i)
    text[i] = static_cast<char>((i * 2654435761u) >> 13);  // no period
  const std::string path = test::write_temp_file("pv_mapped_pieces.bin", text);
  const InputFile file(path, 8 << 20, "mesh files");
  const MappedFile mapped(file);
  const mesh_detail::MappedInput input(mapped.data(), mapped.size(), file.fd(), &path);
  std::vector<char> buffer;
  for (const std::size_t at : {std::size_t(0), std::size_t(4095), std::size_t(2 << 20)}) {
    const char* p = input.read(mapped.data() + at, 1 << 20, buffer);
    EXPECT_EQ(p, buffer.data());
    EXPECT_EQ(std::string(p, 1 << 20), text.substr(at, 1 << 20)) << at;
  }
  EXPECT_EQ(std::string(input.read(mapped.data() + 2500000, 1000, buffer), 1000), text.substr(2500000, 1000));
  // Bytes in memory are their own pieces.
  const mesh_detail::MappedInput memory(text.data(), text.size());
  EXPECT_EQ(memory.read(text.data() + 10, 100, buffer), text.data() + 10);
  // Cut short by another program: the read past the new end is refused, naming the file.
  std::filesystem::resize_file(path, 1 << 20);
  try {
    input.read(mapped.data() + (2 << 20), 4096, buffer);
    ADD_FAILURE() << "read past the end";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, path);
    EXPECT_NE(std::string(e.what()).find("the file changed while it was read"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace input_file_mapped_test
}  // namespace pv
