// phongview probe FILE --pixel X,Y [--size WxH] [--backend ...] [--set PATH=VALUE]...
#include <cstdio>

#include "cli/cli_args.hpp"
#include "cli/commands.hpp"
#include "cli/usage.hpp"
#include "reference/probe.hpp"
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
  if (x < 0 || y < 0 || x >= width || y >= height)
    throw InputError(
        "", "--pixel",
        "(" + *pixel + ") is outside the " + std::to_string(width) + "x" + std::to_string(height) + " image");
  const OffscreenBackend backend = parse_backend(cli.value("--backend").value_or("auto"));
  const Scene scene = load_input_scene(file, cli.overrides());

  const SceneRaycaster raycaster(scene);
  PixelProbe p = probe_pixel(scene, raycaster, width, height, x, y);
  OffscreenSession session(backend, width, height);
  const OffscreenImage img = session.render(scene);
  const std::size_t i = (std::size_t(y) * width + x) * 3;
  p.rendered_rgb8 = std::array<std::uint8_t, 3>{img.rgb8[i], img.rgb8[i + 1], img.rgb8[i + 2]};
  nlohmann::json j = probe_json(scene, p);
  j["backend"] = img.backend;
  std::printf("%s\n", j.dump(2).c_str());
  return kExitOk;
}

}  // namespace pv
