// libFuzzer target: the command line's argument reader. The input is argv,
// NUL-separated; it is read with the render command's options and every
// number and pair is parsed. Any exception other than InputError, any crash,
// leak or hang is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cli/cli_args.hpp"
#include "base/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> argv;
  std::string cur;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) argv.push_back(std::move(cur)), cur.clear();
    else cur += static_cast<char>(data[i]);
  }
  argv.push_back(cur);
  try {
    const pv::CliArgs cli(argv, {"-o", "--size", "--set", "--frames", "--pixel"}, {"--stats"});
    int w = 1280, h = 720;
    cli.size(w, h);
    if (w < 1 || h < 1 || w > 16384 || h > 16384) __builtin_trap();  // the documented range
    cli.overrides();
    cli.optional_file("render");
    if (auto f = cli.value("--frames")) {
      const long long n = pv::parse_int_in(*f, 1, 1000000, "--frames");
      if (n < 1 || n > 1000000) __builtin_trap();
    }
    if (auto p = cli.value("--pixel")) {
      int x = 0, y = 0;
      pv::parse_int_pair(*p, ',', "--pixel", x, y);
    }
    // The message of a refusal is one line (quoted), whatever the argument held.
  } catch (const pv::InputError& e) {
    for (const char* c = e.what(); *c; ++c)
      if (static_cast<unsigned char>(*c) < 0x20) __builtin_trap();
  }
  return 0;
}
