// Typed reads of scene JSON values (numbers, colours, vectors) that fail with
// the key path, the position in the file and what is wrong.
#pragma once
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "io/scene_json_reader.hpp"
#include "io/scene_json_schema.hpp"

namespace pv::scene_json {

// Where errors go: the file, its positions and the paths set by --set (an
// error inside one of those blames the command line instead of the file).
struct ErrorSite {
  std::string file;
  const JsonDocument* doc = nullptr;
  std::vector<std::string> overridden;

  bool is_overridden(const std::string& path) const;
  [[noreturn]] void fail(const std::string& path, const std::string& message) const;
};

// "a string \"abc\"", "an array of 2", "null", "-3": what a value is, for messages.
std::string describe(const json& j);
std::string format_number(double v);  // shortest text that reads back as v

// The member key of object j, or nullptr.
const json* member(const json& j, const char* key);

// Fails unless j is an object whose keys are all in node (suggests the nearest).
void check_object(const ErrorSite& site, const json& j, const std::string& path, const SchemaNode& node);

double read_number(const ErrorSite& site, const json& j, const std::string& path);
double read_min(const ErrorSite& site, const json& j, const std::string& path, double min, bool inclusive);
bool read_bool(const ErrorSite& site, const json& j, const std::string& path);
std::string read_string(const ErrorSite& site, const json& j, const std::string& path);
glm::dvec3 read_vec3(const ErrorSite& site, const json& j, const std::string& path);
// A number (grey) or an RGB triple, every channel >= 0.
glm::dvec3 read_colour(const ErrorSite& site, const json& j, const std::string& path);

// Reads member key of obj with reader when present, else keeps the default in out.
template <class T, class Reader>
void read_opt(const ErrorSite& site, const json& obj, const std::string& path, const char* key, T& out,
              Reader reader) {
  if (const json* v = member(obj, key)) out = reader(site, *v, child_path(path, key));
}

}  // namespace pv::scene_json
