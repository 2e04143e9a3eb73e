// Sweep axes: parsing, values, and parameter overrides that keep the geometry.
#include "io/sweep_axis.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "base/input_error.hpp"

namespace pv {
namespace {

[[noreturn]] void fail(const std::string& arg, const std::string& what) {
  throw InputError("", "--vary " + arg, what);
}

double parse_number(const std::string& arg, const std::string& text, const char* what) {
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
    fail(arg, std::string(what) + " must be a finite number, got '" + text + "'");
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (const char c : s) {
    if (c == sep) out.emplace_back();
    else out.back() += c;
  }
  return out;
}

}  // namespace

SweepAxis parse_sweep_axis(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) fail(arg, "expects PATH=FROM:TO[:N][:log]");
  SweepAxis axis;
  axis.path = arg.substr(0, eq);
  std::vector<std::string> parts = split(arg.substr(eq + 1), ':');
  if (parts.size() >= 3 && parts.back() == "log") {
    axis.log = true;
    parts.pop_back();
  }
  if (parts.size() < 2 || parts.size() > 3) fail(arg, "expects PATH=FROM:TO[:N][:log]");
  const double from = parse_number(arg, parts[0], "FROM"), to = parse_number(arg, parts[1], "TO");
  int n = kSweepDefaultCount;
  if (parts.size() == 3) {
    const auto r = std::from_chars(parts[2].data(), parts[2].data() + parts[2].size(), n);
    if (parts[2].empty() || r.ec != std::errc() || r.ptr != parts[2].data() + parts[2].size() || n < 1 ||
        n > kSweepMaxCount)
      fail(arg,
           "N must be a whole number in [1, " + std::to_string(kSweepMaxCount) + "], got '" + parts[2] + "'");
  }
  if (axis.log && !(from > 0.0 && to > 0.0)) fail(arg, "a log sweep needs FROM > 0 and TO > 0");
  for (int i = 0; i < n; ++i) {
    const double t = n == 1 ? 0.0 : double(i) / double(n - 1);
    double v = axis.log ? from * std::pow(to / from, t) : from + (to - from) * t;
    if (i == n - 1 && n > 1) v = to;  // the end value exactly, not after rounding
    axis.values.push_back(v);
  }
  return axis;
}

std::string sweep_value_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v + 0.0);
  return buf;
}

SceneOverride sweep_override(const SweepAxis& axis, std::size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", axis.values[i]);
  return {axis.path, buf};
}

bool sweep_path_changes_geometry(const std::string& path) {
  // The path itself or a key below it: "lights" and "lights[0].diffuse", not "lightsX".
  const auto under = [&](const std::string& p, std::size_t at = 0) {
    return path.compare(at, p.size(), p) == 0 &&
           (path.size() == at + p.size() || path[at + p.size()] == '.' || path[at + p.size()] == '[');
  };
  if (under("lights") || under("camera") || under("background") || under("ambient") || under("render"))
    return false;
  if (path.rfind("objects[", 0) == 0) {
    const auto close = path.find(']');
    return close == std::string::npos || !under("].material", close);
  }
  return true;
}

Scene apply_parameter_overrides(const Scene& scene, const std::vector<SceneOverride>& overrides) {
  Scene light = scene;  // parameters only: one triangle per object, no mesh file to read
  for (auto& o : light.objects) {
    o.mesh = PolygonMesh{};
    const glm::dvec3 tri[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    o.mesh.add_polygon(tri);
    o.mesh_path.clear();
    o.mesh_file.clear();
    o.transform = Transform{};
  }
  Scene out = apply_overrides(light, overrides);
  for (std::size_t k = 0; k < out.objects.size() && k < scene.objects.size(); ++k) {
    out.objects[k].mesh = scene.objects[k].mesh;
    out.objects[k].mesh_path = scene.objects[k].mesh_path;
    out.objects[k].mesh_file = scene.objects[k].mesh_file;
    out.objects[k].transform = scene.objects[k].transform;
  }
  out.file = scene.file;
  return out;
}

}  // namespace pv
