// The usage text of phongview and of each subcommand (docs/contract.md, Command line).
#pragma once
#include <string>

namespace pv {

// The whole usage: every subcommand's synopsis.
const char* usage_text();
// One subcommand's synopsis and options ("render", "probe", ..., "phongview" for the viewer);
// the whole usage for a name it does not know.
std::string command_usage(const std::string& command);
// Prints command_usage(command) on stdout; returns exit status 0.
int print_command_usage(const std::string& command);
// "phongview <version>".
const char* version_text();

}  // namespace pv
