// phongview bench [--quick | --smoke] [--out DIR] [--backend auto|osmesa|egl]:
// the accuracy-vs-time report (accuracy.md, accuracy.csv, accuracy.svg).
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "report/normals_report.hpp"
#include "report/report_writer.hpp"
#include "report/shading_report.hpp"
#include "report/shadow_report.hpp"
#include "report/visibility_report.hpp"
#include "cli/cli_args.hpp"
#include "cli/commands.hpp"
#include "cli/usage.hpp"
#include "context/gl_context.hpp"
#include "base/input_error.hpp"
#include "io/output_file.hpp"

namespace pv {
namespace {

void write_file(const std::filesystem::path& path, const std::string& text) {
  write_file_atomically(path.string(), text);
}

}  // namespace

int run_bench(const Args& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const CliArgs cli(args, {"--out", "--backend"}, {"--quick", "--smoke"});
  if (cli.help()) return print_command_usage("bench");
  if (!cli.positionals().empty()) throw InputError("", cli.positionals()[0], "bench takes no FILE");
  const BenchMode mode = cli.flag("--smoke")   ? BenchMode::Smoke
                         : cli.flag("--quick") ? BenchMode::Quick
                                               : BenchMode::Full;
  BenchConfig cfg = bench_config(mode);
  cfg.backend = cli.value("--backend").value_or("auto");
  parse_backend(cfg.backend);  // bad input before any work
  const std::filesystem::path dir = cli.value("--out").value_or("bench-out");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "--out", "cannot create the directory: " + ec.message());

  BenchReport report;
  report.mode = mode;
  report.machine = describe_machine();
  std::fprintf(stderr, "phongview bench (%s): normals...\n", bench_mode_name(mode));
  report.normals = run_normals_bench(cfg);
  int status = kExitOk;
  try {
    std::fprintf(stderr, "phongview bench: shading...\n");
    ShadingBenchResult s = run_shading_bench(cfg);
    report.shading = std::move(s.rows);
    report.gl = s.gl_description + " (" + s.backend + ")";
    report.notes = std::move(s.notes);
    std::fprintf(stderr, "phongview bench: visibility...\n");
    report.visibility = run_visibility_bench(cfg);
    std::fprintf(stderr, "phongview bench: shadows...\n");
    report.shadows = run_shadow_bench(cfg);
    report.shadow_size = std::to_string(cfg.shadow_width) + "x" + std::to_string(cfg.shadow_height);
  } catch (const GlContextError& e) {
    report.gl = std::string("no GL context: ") + e.what();
    std::fprintf(stderr, "phongview: error: shading part skipped, %s\n", e.what());
    status = kExitNoContext;
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string md = bench_markdown(report);
  write_file(dir / "accuracy.md", md);
  write_file(dir / "accuracy.csv", bench_csv(report));
  write_file(dir / "accuracy.svg", bench_svg(report));
  std::fputs(md.c_str(), stdout);
  std::fprintf(stderr, "phongview bench: wrote %s/accuracy.{md,csv,svg} in %.1f s\n", dir.string().c_str(),
               report.seconds);
  return status;
}

}  // namespace pv
