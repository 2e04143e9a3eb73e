// phongview probe FILE --pixel X,Y [--size WxH] [--backend ...] [--set PATH=VALUE]...
#include <cstdio>

#include "cli/api.hpp"
#include "cli/cli_args.hpp"
#include "cli/commands.hpp"
#include "cli/usage.hpp"
#include "io/scene_input.hpp"
#include "render/offscreen_render.hpp"
#include "base/input_error.hpp"

namespace pv {

int run_probe(const Args& args) {
  const CliArgs cli(args, {"--pixel", "--size", "--backend", "--set"}, {});
  if (cli.help()) return print_command_usage("probe");
  const std::string file = cli.optional_file("probe");  // none: the built-in default scene
  const auto pixel = cli.value("--pixel");
  if (!pixel) throw InputError("", "--pixel", "probe needs a pixel: --pixel X,Y");
  int x = 0, y = 0, width = 1280, height = 720;
  parse_int_pair(*pixel, ',', "--pixel", x, y);
  cli.size(width, height);
  check_probe_pixel(*pixel, x, y, width, height);
  const OffscreenBackend backend = parse_backend(cli.value("--backend").value_or("auto"));
  const Scene scene = load_input_scene(file, cli.overrides());

  OffscreenSession session(backend, width, height);
  std::printf("%s\n", probe_pixel_json(session, scene, x, y).dump(2).c_str());
  return kExitOk;
}

}  // namespace pv
