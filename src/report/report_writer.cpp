// The report's CSV and Markdown: one row per configuration, tables by part.
#include "report/report_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

namespace pv {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string time_cell(const BenchRow& r, double unit, const char* f) {
  return fmt(f, r.time_ns / unit) + " [" + fmt(f, r.time_lo_ns / unit) + "–" + fmt(f, r.time_hi_ns / unit) +
         "]";
}

void normals_summary(std::ostringstream& o, const BenchReport& r, const std::string& input) {
  o << "\n| method (" << input
    << ") | ns/face median [min–max] | median rad | p99 rad | max rad | "
       "wrong orientation | NaN | faces | |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& x : r.normals) {
    if (x.input != input) continue;
    o << "| " << x.config << " | " << time_cell(x, 1.0, "%.1f") << " | " << fmt("%.2e", x.err_median) << " | "
      << fmt("%.2e", x.err_p99) << " | " << fmt("%.2e", x.err_max) << " | " << x.wrong_orientation << " | "
      << x.nan_count << " | " << x.samples << " | " << (x.dominated ? "dominated" : "**Pareto**") << " |\n";
  }
}

// Classes down, methods across: p99 angle, with wrong orientations in brackets.
void normals_by_class(std::ostringstream& o, const BenchReport& r) {
  std::vector<std::string> methods, classes;
  std::map<std::pair<std::string, std::string>, const BenchRow*> cell;
  for (const auto& x : r.normals) {
    if (x.input == "planar" || x.input == "all") continue;
    if (std::find(methods.begin(), methods.end(), x.config) == methods.end()) methods.push_back(x.config);
    if (std::find(classes.begin(), classes.end(), x.input) == classes.end()) classes.push_back(x.input);
    cell[{x.input, x.config}] = &x;
  }
  o << "\np99 angular error in radians per input class (wrong orientations, if any, in brackets; "
       "* = dominated in that class):\n\n| class |";
  for (const auto& m : methods) o << ' ' << m << " |";
  o << "\n|---|";
  for (std::size_t i = 0; i < methods.size(); ++i) o << "---|";
  o << '\n';
  for (const auto& c : classes) {
    o << "| " << c << " |";
    for (const auto& m : methods) {
      const BenchRow* x = cell[{c, m}];
      if (!x) {
        o << " |";
        continue;
      }
      o << ' ' << fmt("%.1e", x->err_p99);
      if (x->wrong_orientation) o << " (" << x->wrong_orientation << ")";
      o << (x->dominated ? "*" : "") << " |";
    }
    o << '\n';
  }
}

void shading_table(std::ostringstream& o, const BenchReport& r) {
  o << "\n| scene | configuration | frame ms median [min–max] | max levels | RMSE levels | RMSE float | "
       "p99 levels | > 1 level | |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& x : r.shading) {
    o << "| " << x.input << " | " << x.config << " | " << time_cell(x, 1e6, "%.2f") << " | "
      << fmt("%.0f", x.err_max) << " | " << fmt("%.3f", x.err_rms) << " | " << fmt("%.4f", x.err_rms_float)
      << " | " << fmt("%.0f", x.err_p99) << " | " << fmt("%.2f%%", 100.0 * x.share_above_1) << " | "
      << (x.note.empty() ? (x.dominated ? "dominated" : "**Pareto**") : x.note) << " |\n";
  }
}

void visibility_table(std::ostringstream& o, const BenchReport& r) {
  o << "\n| scene | depth | frame ms median [min–max] | wrong-face pixels | max levels | "
       "|\n|---|---|---|---|---|---|\n";
  for (const auto& x : r.visibility) {
    o << "| " << x.input << " | " << x.config << " | " << time_cell(x, 1e6, "%.2f") << " | "
      << fmt("%.2f%%", 100.0 * x.share_above_1) << " | " << fmt("%.0f", x.err_max) << " | "
      << (x.note.empty() ? (x.dominated ? "dominated" : "**Pareto**") : x.note) << " |\n";
  }
}

void shadows_table(std::ostringstream& o, const BenchReport& r) {
  o << "\n| scene | method | frame ms median [min–max] | misclassified pixels | RMSE levels | max levels | "
       "|\n|---|---|---|---|---|---|---|\n";
  for (const auto& x : r.shadows) {
    o << "| " << x.input << " | " << x.config << " | " << time_cell(x, 1e6, "%.2f") << " | "
      << fmt("%.2f%%", 100.0 * x.share_above_1) << " | " << fmt("%.3f", x.err_rms) << " | "
      << fmt("%.0f", x.err_max) << " | "
      << (x.note.empty() ? (x.dominated ? "dominated" : "**Pareto**") : x.note) << " |\n";
  }
}

}  // namespace

const std::vector<std::string>& bench_csv_columns() {
  static const std::vector<std::string> cols{
      "part",       "config",        "input",      "samples",       "time_ns",
      "time_lo_ns", "time_hi_ns",    "err_median", "err_p99",       "err_max",
      "err_rms",    "err_rms_float", "err_unit",   "share_above_1", "wrong_orientation",
      "nan_count",  "dominated",     "note"};
  return cols;
}

std::string bench_csv(const BenchReport& r) {
  std::ostringstream o;
  for (std::size_t i = 0; i < bench_csv_columns().size(); ++i) o << (i ? "," : "") << bench_csv_columns()[i];
  o << '\n';
  for (const auto* rows : {&r.normals, &r.shading, &r.visibility, &r.shadows})
    for (const auto& x : *rows) {
      const bool normals = x.part == "normals";
      o << x.part << ',' << x.config << ',' << x.input << ',' << x.samples << ',' << fmt("%.6g", x.time_ns)
        << ',' << fmt("%.6g", x.time_lo_ns) << ',' << fmt("%.6g", x.time_hi_ns) << ','
        << fmt("%.6g", x.err_median) << ',' << fmt("%.6g", x.err_p99) << ',' << fmt("%.6g", x.err_max) << ','
        << fmt("%.6g", x.err_rms) << ',' << fmt("%.6g", x.err_rms_float) << ','
        << (normals ? "rad" : "levels") << ',' << fmt("%.6g", x.share_above_1) << ',' << x.wrong_orientation
        << ',' << x.nan_count << ',' << (x.dominated ? 1 : 0) << ',' << x.note << '\n';
    }
  return o.str();
}

std::string bench_markdown(const BenchReport& r) {
  std::ostringstream o;
  o << "# What accuracy costs\n\nGenerated by `phongview bench" << (r.mode == BenchMode::Full ? "" : " --")
    << (r.mode == BenchMode::Full ? "" : bench_mode_name(r.mode)) << "` in " << fmt("%.0f", r.seconds)
    << " s on " << r.machine << "; GL: " << r.gl
    << ". Chart: `accuracy.svg`; every number: `accuracy.csv`.\n";
  o << "\n## Face normals\n\nAngular error against a long-double Newell reference; a missing normal on a "
       "face that has one counts as pi. *planar* pools every planar class, *all* adds the non-planar one. "
       "Dominated: another method is no slower and no less accurate (p99; errors within 2% count as equal) "
       "on the same inputs.\n";
  normals_summary(o, r, "planar");
  normals_summary(o, r, "all");
  normals_by_class(o, r);
  o << "\n## Shading\n\nFrame time: median of N frames, each ended by glFinish. Error in 8-bit levels on "
       "face "
       "interiors (3x3 single face id, background excluded) against the double-precision reference "
       "renderer (one ray per pixel centre). Dominated within the same scene and exponent, by 8-bit RMSE "
       "(within 2% counts as equal). "
       "Against a point-sampled reference, MSAA shows up as error where it blends neighbouring faces; the "
       "sphere is compared on object interiors, because its faces are only a pixel or two wide.\n";
  if (r.shading.empty()) o << "\nNot measured: " << r.gl << "\n";
  else shading_table(o, r);
  o << "\n## Visibility\n\nTwo squares tilted 35 degrees, the smaller one in front by 1e-4 of the distance d "
       "(near 1e-3, far 4d), the thin-gap case (0.005 apart at 50, near 0.01, far 1e4), and two coincident "
       "squares (the one listed first must win). "
       "Wrong-face pixels: "
       "face-interior pixels more than 1 level off the reference renderer (the two faces differ by far "
       "more). "
       "Below the resolution of a buffer, which face wins is decided by rounding, so the share of wrong "
       "pixels "
       "varies from scene to scene (0 to all of the front square). Frame time as above; the coincident pass "
       "(depth-only pass, depth copy, priority pass) runs only "
       "where coplanar faces overlap.\n";
  if (r.visibility.empty()) o << "\nNot measured: " << r.gl << "\n";
  else visibility_table(o, r);
  o << "\n## Shadows\n\nA sphere over a floor under a point light, at " << r.shadow_size
    << ": the exact method (stencil shadow volumes) against shadow maps (a 2D map fitted to the scene, "
       "size a side, PCF width). Misclassified: geometry pixels whose lit / shadowed / facing-away class in "
       "the shadow view differs from the reference's shadow rays (boundaries included); RMSE and max: the "
       "lit "
       "image against the reference renderer, face interiors. Frame time: median, the exact method and each "
       "map taking turns frame by frame (the exact row: over all its turns). Dominated within a scene by "
       "misclassified share.\n";
  if (r.shadows.empty()) o << "\nNot measured: " << r.gl << "\n";
  else shadows_table(o, r);
  std::set<std::string> seen;
  for (const auto& n : r.notes)
    if (seen.insert(n).second) o << "\nNote: " << n << "\n";
  o << "\n## Columns of accuracy.csv\n\n";
  for (const auto& c : bench_csv_columns()) o << '`' << c << "` ";
  o << "\n\npart = normals | shading | visibility (share_above_1: wrong-face pixels) | shadows "
       "(share_above_1: "
       "misclassified pixels); time in ns (per face, "
       "or per frame) with the fastest and slowest run; "
       "errors in radians (normals) or 8-bit levels (shading: median/p99/max over interior pixels of the "
       "worst channel, RMSE over channels; err_rms_float: the same RMSE from a float read-back, which shows "
       "errors below one level; 0 for normals); dominated = 1 when another configuration of the same input "
       "is no slower and no less accurate.\n";
  return o.str();
}

std::string describe_machine() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return model + " x " + std::to_string(std::thread::hardware_concurrency()) + " threads";
}

}  // namespace pv
