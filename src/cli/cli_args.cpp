// The command-line reader.
#include "cli/cli_args.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>

#include "base/input_error.hpp"

namespace pv {

static bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

CliArgs::CliArgs(const std::vector<std::string>& args, std::vector<std::string> value_options,
                 std::vector<std::string> flags) {
  // --help or -h anywhere asks for the usage: no other error is reported then.
  std::optional<InputError> first_error;
  auto refuse = [&first_error](InputError e) {
    if (!first_error) first_error = std::move(e);
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 1 && a[0] == '-' && a != "-") {
      std::string name = a, val;
      bool has_inline = false;
      if (const auto eq = a.find('='); eq != std::string::npos && a.rfind("--", 0) == 0) {
        name = a.substr(0, eq);
        val = a.substr(eq + 1);
        has_inline = true;
      }
      if (contains(value_options, name)) {
        if (!has_inline) {
          if (i + 1 >= args.size()) {
            refuse(InputError("", name, "expects a value"));
            break;
          }
          val = args[++i];
        }
        options_.emplace_back(name, val);
      } else if (contains(flags, name) && !has_inline) {
        flags_.push_back(name);
      } else if (a == "--help" || a == "-h") {
        help_ = true;
      } else {
        refuse(InputError("", a, "unknown option (see phongview --help)"));
      }
    } else {
      positionals_.push_back(a);
    }
  }
  if (first_error && !help_) throw *first_error;
}

bool CliArgs::flag(const std::string& name) const { return contains(flags_, name); }

std::optional<std::string> CliArgs::value(const std::string& name) const {
  std::optional<std::string> out;
  for (const auto& [k, v] : options_)
    if (k == name) out = v;
  return out;
}

std::vector<std::string> CliArgs::values(const std::string& name) const {
  std::vector<std::string> out;
  for (const auto& [k, v] : options_)
    if (k == name) out.push_back(v);
  return out;
}

void require_png_path(const std::string& path, const std::string& option) {
  const std::string ext = std::filesystem::path(path).extension().string();
  std::string lower;
  for (const char c : ext) lower += char(std::tolower(static_cast<unsigned char>(c)));
  if (!ext.empty() && lower != ".png")
    throw InputError("", option,
                     "'" + path +
                         "': phongview writes PNG images only, so the file name must end in .png (got '" +
                         ext + "')");
}

long long parse_int_in(const std::string& text, long long lo, long long hi, const std::string& what) {
  long long v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  const bool whole = r.ec == std::errc() && r.ptr == text.data() + text.size() && !text.empty();
  if (!whole || v < lo || v > hi)
    throw InputError(
        "", what,
        "expects an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + text + "'");
  return v;
}

void parse_int_pair(const std::string& text, char sep, const std::string& what, int& a, int& b) {
  const auto p = text.find(sep);
  auto parse = [&](std::string_view s, int& out) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size() && !s.empty();
  };
  std::string_view sv(text);
  if (p == std::string::npos || !parse(sv.substr(0, p), a) || !parse(sv.substr(p + 1), b))
    throw InputError("", what, std::string("expected two integers as A") + sep + "B, got '" + text + "'");
}

void CliArgs::size(int& width, int& height) const {
  if (auto s = value("--size")) {
    parse_int_pair(*s, 'x', "--size", width, height);
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
      throw InputError("", "--size", "each side must be in [1, 16384], got '" + *s + "'");
  }
}

std::vector<SceneOverride> CliArgs::overrides() const {
  std::vector<SceneOverride> out;
  for (const auto& v : values("--set")) out.push_back(parse_override(v));
  return out;
}

std::string CliArgs::required_file(const char* command) const {
  if (positionals_.empty()) throw InputError("", "", std::string(command) + ": missing FILE");
  if (positionals_.size() > 1)
    throw InputError("", "", std::string(command) + ": unexpected argument '" + positionals_[1] + "'");
  return positionals_[0];
}

std::string CliArgs::optional_file(const char* command) const {
  return positionals_.empty() ? std::string() : required_file(command);
}

}  // namespace pv
