// Bad input: an exception naming the file, optional line/column and key path.
#pragma once
#include <stdexcept>
#include <string>

namespace pv {

// what() is the one-line form FILE[:LINE[:COL]]: [key: ]message (main adds "phongview: error: ").
struct InputError : std::runtime_error {
  std::string file;      // the file at fault ("" for the command line)
  int line = 0;          // 1-based, 0 when unknown
  int column = 0;        // 1-based, 0 when unknown
  std::string key_path;  // e.g. objects[1].material.shininess, "" when none
  std::string what_is_wrong;

  InputError(std::string file_, std::string key_path_, std::string message, int line_ = 0, int column_ = 0);
};

}  // namespace pv
