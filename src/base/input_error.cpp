// Formatting of bad-input errors.
#include "base/input_error.hpp"

#include "base/quote.hpp"

namespace pv {

static std::string compose(const std::string& file, const std::string& key, const std::string& msg, int line,
                           int col) {
  // Everything from input goes through quote_input, so the message stays one
  // line that cannot drive the terminal (docs/contract.md, Errors and limits).
  std::string s = file.empty() ? std::string("<command line>") : quote_input(file, 200);
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (col > 0) s += ":" + std::to_string(col);
  }
  s += ": ";
  if (!key.empty()) s += quote_input(key, 200) + ": ";
  s += quote_input(msg, 1000);
  return s;
}

InputError::InputError(std::string file_, std::string key_path_, std::string message, int line_, int column_)
    : std::runtime_error(compose(file_, key_path_, message, line_, column_)),
      file(std::move(file_)),
      line(line_),
      column(column_),
      key_path(std::move(key_path_)),
      what_is_wrong(std::move(message)) {}

}  // namespace pv
