// The usage text: one synopsis per subcommand, FILE in brackets where it is optional.
#include "cli/usage.hpp"

#include <cstdio>

#include "cli/commands.hpp"

#ifndef PV_VERSION
#define PV_VERSION "unknown"
#endif

namespace pv {
namespace {

struct CommandHelp {
  const char* name;
  const char* synopsis;
  const char* options;
};

constexpr const char* kBackend =
    "  --backend B         GL context: auto (EGL, then OSMesa; the default), osmesa or egl\n";
constexpr const char* kSet =
    "  --set PATH=VALUE    override one scene value, e.g. objects[0].material.shininess=64\n";
constexpr const char* kFile =
    "FILE is a scene (.json) or a mesh (.obj .ply .stl .off); without FILE the built-in\n"
    "default scene (the chain of polygons ABCD, CDEF, EFHG) is used.\n";

const CommandHelp kCommands[] = {
    {"phongview",
     "  phongview [FILE] [--size WxH] [--frames N] [--screenshot PATH] [--probe X,Y] [--set PATH=VALUE]...\n",
     "  --size WxH          window size (default 1280x720)\n"
     "  --frames N          quit after N frames\n"
     "  --screenshot PATH   write the last frame, UI included, as PNG\n"
     "  --probe X,Y         probe that pixel as a click would\n"},
    {"render",
     "  phongview render [FILE] -o OUT.png [--size WxH] [--backend auto|osmesa|egl]\n"
     "                   [--set PATH=VALUE]... [--stats]\n",
     "  -o, --out OUT.png   the image (PNG; another extension is refused)\n"
     "  --size WxH          image size (default 1280x720)\n"
     "  --stats             print one JSON object: backend, effects, variant, timings\n"},
    {"probe",
     "  phongview probe  [FILE] --pixel X,Y [--size WxH] [--backend auto|osmesa|egl]\n"
     "                   [--set PATH=VALUE]...\n",
     "  --pixel X,Y         the pixel, x from the left and y from the top\n"
     "  --size WxH          image size (default 1280x720)\n"},
    {"normals", "  phongview normals FILE [--json] [--explain [--face K]]\n",
     "  --json              one JSON object instead of the summary\n"
     "  --explain           the lecture's construction of every face's normal\n"
     "  --face K            with --explain: face K only\n"},
    {"bench", "  phongview bench  [--quick | --smoke] [--out DIR] [--backend auto|osmesa|egl]\n",
     "  --quick             a shorter run\n"
     "  --smoke             the shortest run (the CI check)\n"
     "  --out DIR           where accuracy.md, .csv and .svg go (default bench-out)\n"},
    {"sweep",
     "  phongview sweep  [FILE] --vary PATH=FROM:TO[:N][:log] [--vary ...] -o SHEET.png\n"
     "                   [--size WxH] [--backend auto|osmesa|egl] [--set PATH=VALUE]...\n",
     "  --vary PATH=FROM:TO[:N][:log]  one axis of the sheet (two give a grid)\n"
     "  -o, --out SHEET.png  the contact sheet (PNG)\n"
     "  --size WxH          one tile's size (default 256x256)\n"},
};

bool takes_scene(const std::string& name) { return name != "normals" && name != "bench"; }
bool takes_backend(const std::string& name) { return name != "normals" && name != "phongview"; }

}  // namespace

const char* usage_text() {
  static const std::string text = [] {
    std::string t = "usage:\n";
    for (const auto& c : kCommands) t += c.synopsis;
    t += "  phongview --help | --version\n";
    t += "  phongview COMMAND --help\n";
    t += kFile;
    return t;
  }();
  return text.c_str();
}

std::string command_usage(const std::string& command) {
  for (const auto& c : kCommands) {
    if (command != c.name) continue;
    std::string t = std::string("usage:\n") + c.synopsis + "options:\n" + c.options;
    if (takes_backend(command)) t += kBackend;
    if (takes_scene(command)) t += kSet;
    t += "  -h, --help          this text\n";
    if (takes_scene(command)) t += kFile;
    if (command == "normals") t += "FILE is a scene (.json) or a mesh (.obj .ply .stl .off).\n";
    return t;
  }
  return usage_text();
}

int print_command_usage(const std::string& command) {
  std::fputs(command_usage(command).c_str(), stdout);
  return kExitOk;
}

const char* version_text() { return "phongview " PV_VERSION "\n"; }

}  // namespace pv
