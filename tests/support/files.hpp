// Files the tests write for the code under test to read.
#pragma once
#include <filesystem>
#include <fstream>
#include <string>

namespace pv::test {

// Writes bytes to path (its folders made as needed) and returns the path.
inline std::string write_file(const std::filesystem::path& path, const std::string& bytes) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  return path.string();
}

// Writes bytes to name in the system's temporary folder and returns the path.
inline std::string write_temp_file(const std::string& name, const std::string& bytes) {
  return write_file(std::filesystem::temp_directory_path() / name, bytes);
}

}  // namespace pv::test
