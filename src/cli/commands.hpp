// The subcommands of the phongview executable (docs/contract.md, Command line).
#pragma once
#include <string>
#include <vector>

namespace pv {

using Args = std::vector<std::string>;  // the arguments after the subcommand name

int run_viewer(const Args& args);   // phongview [FILE] [--size WxH] [--frames N] [--screenshot PATH]
int run_render(const Args& args);   // phongview render FILE -o OUT.png ...
int run_probe(const Args& args);    // phongview probe FILE --pixel X,Y ...
int run_normals(const Args& args);  // phongview normals FILE [--json]
int run_bench(const Args& args);    // phongview bench [--quick] [--out DIR]
int run_sweep(const Args& args);    // phongview sweep [FILE] --vary PATH=FROM:TO[:N][:log]... -o SHEET.png

// Exit statuses.
constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitNoContext = 3;

}  // namespace pv
