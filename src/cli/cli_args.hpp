// A small command-line reader: options with values, flags and positionals.
// Misuse is bad input (InputError, exit status 2) naming the option.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "io/scene_json.hpp"

namespace pv {

class CliArgs {
 public:
  // value_options take a value (--size 10x10 or --size=10x10); flags don't.
  // Unknown options are an error, unless --help or -h is among the words.
  CliArgs(const std::vector<std::string>& args, std::vector<std::string> value_options,
          std::vector<std::string> flags);

  bool flag(const std::string& name) const;
  // --help or -h was given (as an option word, not as an option's value).
  bool help() const { return help_; }
  std::optional<std::string> value(const std::string& name) const;  // the last one given
  std::vector<std::string> values(const std::string& name) const;   // every one, in order
  const std::vector<std::string>& positionals() const { return positionals_; }

  // --size WxH (default given); both in [1, 16384].
  void size(int& width, int& height) const;
  // Every --set, parsed.
  std::vector<SceneOverride> overrides() const;
  // Exactly one positional FILE, or an error naming what is missing.
  std::string required_file(const char* command) const;
  // At most one positional FILE; "" when there is none.
  std::string optional_file(const char* command) const;

 private:
  std::vector<std::pair<std::string, std::string>> options_;
  std::vector<std::string> flags_;
  std::vector<std::string> positionals_;
  bool help_ = false;
};

// An output image's path must end in .png (any case) or have no extension at all
// (/dev/null, /dev/stdout); any other extension is refused before any work,
// naming option: phongview writes PNG only.
void require_png_path(const std::string& path, const std::string& option);

// A decimal integer in [lo, hi], nothing else ("1e3", "inf", "2.5", "+1", " 1"
// and out-of-range values are refused); throws InputError naming what.
long long parse_int_in(const std::string& text, long long lo, long long hi, const std::string& what);

// Parses "X,Y" or "WxH" style pairs of integers; throws InputError naming what.
void parse_int_pair(const std::string& text, char sep, const std::string& what, int& a, int& b);

}  // namespace pv
