// Typed reads of scene JSON values with messages that name the key and the fault.
#include "io/scene_json_values.hpp"

#include <charconv>
#include <cmath>

#include "base/input_error.hpp"

namespace pv::scene_json {

bool ErrorSite::is_overridden(const std::string& path) const {
  for (const auto& o : overridden)
    if (path == o || (path.rfind(o, 0) == 0 && (path[o.size()] == '.' || path[o.size()] == '['))) return true;
  return false;
}

void ErrorSite::fail(const std::string& path, const std::string& message) const {
  if (is_overridden(path)) throw InputError("", "--set " + path, message);
  const TextPos p = doc ? doc->locate(path) : TextPos{};
  throw InputError(file, path, message, p.line, p.column);
}

std::string format_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string describe(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return j.get<bool>() ? "true" : "false";
    case json::value_t::string:
      return "a string \"" + printable(j.get_ref<const std::string&>(), 40) + "\"";
    case json::value_t::array:
      return "a list of " + std::to_string(j.size());
    case json::value_t::object:
      return "an object";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return format_number(j.get<double>());
    default:
      return "a binary value";
  }
}

const json* member(const json& j, const char* key) {
  if (!j.is_object()) return nullptr;
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

void check_object(const ErrorSite& site, const json& j, const std::string& path, const SchemaNode& node) {
  if (!j.is_object()) site.fail(path, "expected an object, got " + describe(j));
  for (const auto& [key, value] : j.items()) {
    if (node.member(key)) continue;
    const auto names = node.member_names();
    const std::string near = closest_name(key, names);
    const std::string hint = near.empty() ? "expected " + quoted_list(names) : "did you mean '" + near + "'?";
    site.fail(child_path(path, key), "unknown key (" + hint + ")");
  }
}

double read_number(const ErrorSite& site, const json& j, const std::string& path) {
  if (!j.is_number()) site.fail(path, "expected a number, got " + describe(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) site.fail(path, "must be finite, got " + format_number(v));
  return v;
}

double read_min(const ErrorSite& site, const json& j, const std::string& path, double min, bool inclusive) {
  const double v = read_number(site, j, path);
  if (inclusive ? v < min : v <= min)
    site.fail(path, std::string("must be ") + (inclusive ? ">= " : "> ") + format_number(min) + ", got " +
                        format_number(v));
  return v;
}

bool read_bool(const ErrorSite& site, const json& j, const std::string& path) {
  if (!j.is_boolean()) site.fail(path, "expected true or false, got " + describe(j));
  return j.get<bool>();
}

std::string read_string(const ErrorSite& site, const json& j, const std::string& path) {
  if (!j.is_string()) site.fail(path, "expected a string, got " + describe(j));
  return j.get<std::string>();
}

glm::dvec3 read_vec3(const ErrorSite& site, const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 3) site.fail(path, "expected [x, y, z] (3 numbers), got " + describe(j));
  return {read_number(site, j[0], index_path(path, 0)), read_number(site, j[1], index_path(path, 1)),
          read_number(site, j[2], index_path(path, 2))};
}

glm::dvec3 read_colour(const ErrorSite& site, const json& j, const std::string& path) {
  if (j.is_number()) return glm::dvec3(read_min(site, j, path, 0.0, true));
  if (!j.is_array() || j.size() != 3)
    site.fail(path, "expected a colour: a number (grey) or [r, g, b], got " + describe(j));
  glm::dvec3 c;
  for (int i = 0; i < 3; ++i) c[i] = read_min(site, j[i], index_path(path, i), 0.0, true);
  return c;
}

}  // namespace pv::scene_json
