// The report's chart, hand-written SVG: error (log) against time (log), one
// point per configuration, Pareto fronts drawn, dominated points hollow.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "report/report_writer.hpp"

namespace pv {
namespace {

struct Point {
  double x, y;  // time, error (already floored for the log axis)
  std::string label;
  bool dominated;
  int group;
};

struct Panel {
  double left, top, width, height;
  std::string title, xlabel, ylabel;
  double x0 = 1, x1 = 10, y0 = 1, y1 = 10;  // decades spanned (log10)
  double px(double x) const { return left + (std::log10(x) - x0) / (x1 - x0) * width; }
  double py(double y) const { return top + height - (std::log10(y) - y0) / (y1 - y0) * height; }
};

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                          "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

void fit_axes(Panel& p, const std::vector<Point>& pts) {
  double xl = 1e300, xh = -1e300, yl = 1e300, yh = -1e300;
  for (const auto& q : pts) {
    xl = std::min(xl, q.x), xh = std::max(xh, q.x), yl = std::min(yl, q.y), yh = std::max(yh, q.y);
  }
  if (pts.empty()) xl = yl = 1, xh = yh = 10;
  p.x0 = std::floor(std::log10(xl) - 0.05), p.x1 = std::ceil(std::log10(xh) + 0.05);
  p.y0 = std::floor(std::log10(yl) - 0.05), p.y1 = std::ceil(std::log10(yh) + 0.05);
  if (p.x1 <= p.x0) p.x1 = p.x0 + 1;
  if (p.y1 <= p.y0) p.y1 = p.y0 + 1;
}

void draw_axes(std::ostringstream& o, const Panel& p) {
  o << "<rect x='" << p.left << "' y='" << p.top << "' width='" << p.width << "' height='" << p.height
    << "' fill='none' stroke='#444'/>\n";
  o << "<text x='" << p.left + p.width / 2 << "' y='" << p.top - 12
    << "' text-anchor='middle' font-size='15'>" << p.title << "</text>\n";
  const int ystep = p.y1 - p.y0 > 10 ? 2 : 1;
  for (int d = static_cast<int>(p.x0); d <= p.x1; ++d) {
    const double x = p.px(std::pow(10.0, d));
    o << "<line x1='" << num(x) << "' y1='" << p.top << "' x2='" << num(x) << "' y2='" << p.top + p.height
      << "' stroke='#ddd'/><text x='" << num(x) << "' y='" << p.top + p.height + 16
      << "' text-anchor='middle' font-size='11'>1e" << d << "</text>\n";
  }
  for (int d = static_cast<int>(p.y0); d <= p.y1; d += ystep) {
    const double y = p.py(std::pow(10.0, d));
    o << "<line x1='" << p.left << "' y1='" << num(y) << "' x2='" << p.left + p.width << "' y2='" << num(y)
      << "' stroke='#ddd'/><text x='" << p.left - 6 << "' y='" << num(y + 4)
      << "' text-anchor='end' font-size='11'>1e" << d << "</text>\n";
  }
  o << "<text x='" << p.left + p.width / 2 << "' y='" << p.top + p.height + 36
    << "' text-anchor='middle' font-size='12'>" << p.xlabel << "</text>\n";
  o << "<text transform='translate(" << p.left - 48 << "," << p.top + p.height / 2
    << ") rotate(-90)' text-anchor='middle' font-size='12'>" << p.ylabel << "</text>\n";
}

// Per group: the staircase through its non-dominated points, then the points.
void draw_points(std::ostringstream& o, const Panel& p, const std::vector<Point>& pts, bool label_front) {
  std::map<int, std::vector<Point>> front;
  for (const auto& q : pts)
    if (!q.dominated) front[q.group].push_back(q);
  for (auto& [g, f] : front) {
    std::sort(f.begin(), f.end(), [](const Point& a, const Point& b) { return a.x < b.x; });
    o << "<polyline fill='none' stroke-width='1.5' stroke='" << kColours[g % 8] << "' points='";
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (i) o << num(p.px(f[i].x)) << ',' << num(p.py(f[i - 1].y)) << ' ';
      o << num(p.px(f[i].x)) << ',' << num(p.py(f[i].y)) << ' ';
    }
    o << "'/>\n";
  }
  for (const auto& q : pts) {
    const char* c = kColours[q.group % 8];
    o << "<circle cx='" << num(p.px(q.x)) << "' cy='" << num(p.py(q.y)) << "' r='4.5' stroke='" << c
      << "' stroke-width='1.5' fill='" << (q.dominated ? "white" : c) << "'><title>" << q.label
      << (q.dominated ? " (dominated)" : " (Pareto)") << "</title></circle>\n";
    if (label_front && !q.dominated)
      o << "<text x='" << num(p.px(q.x) + 7) << "' y='" << num(p.py(q.y) - 6) << "' font-size='10' fill='"
        << c << "'>" << q.label << "</text>\n";
  }
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '\'') out += "&apos;";
    else out += c;
  }
  return out;
}

}  // namespace

std::string bench_svg(const BenchReport& r) {
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='1100' height='600' font-family='sans-serif'>\n"
       "<rect width='100%' height='100%' fill='white'/>\n";
  std::vector<Point> np, sp;
  for (const auto& x : r.normals)
    if (x.input == "planar") np.push_back({x.time_ns, std::max(x.err_p99, 1e-20), x.config, x.dominated, 0});
  std::map<std::string, int> groups;
  for (const auto& x : r.shading) {
    const int g = groups.emplace(x.input, static_cast<int>(groups.size())).first->second;
    sp.push_back({x.time_ns / 1e6, std::max(x.err_rms_float, 1e-4), x.config, x.dominated, g});
  }
  Panel a{70, 50, 420, 400, "Face normals (planar inputs)", "ns per face (median)", "p99 angular error, rad"};
  Panel b{610,
          50,
          420,
          400,
          "Shading vs reference",
          "GPU frame time, ms (median)",
          "RMSE in levels (float read-back; 0 at 1e-4)"};
  fit_axes(a, np);
  fit_axes(b, sp);
  draw_axes(o, a);
  draw_axes(o, b);
  draw_points(o, a, np, true);
  draw_points(o, b, sp, false);
  // The legend: three entries a row, below the shading panel's axis title.
  int k = 0;
  for (const auto& [name, g] : groups) {
    const double lx = 610 + (k % 3) * 150, ly = 508 + (k / 3) * 16;
    ++k;
    o << "<circle cx='" << lx << "' cy='" << ly << "' r='4' fill='" << kColours[g % 8] << "'/><text x='"
      << lx + 8 << "' y='" << ly + 4 << "' font-size='11'>" << name << "</text>\n";
  }
  o << "<text x='70' y='562' font-size='11'>Filled: Pareto-optimal (no other configuration of the same input "
       "is "
       "both faster and more accurate); hollow: dominated. Lines: Pareto fronts. Hover a point for its "
       "name.</text>\n"
    << "<text x='70' y='580' font-size='11'>" << xml_escape(r.machine) << " — GL: " << xml_escape(r.gl)
    << "</text>\n</svg>\n";
  return o.str();
}

}  // namespace pv
