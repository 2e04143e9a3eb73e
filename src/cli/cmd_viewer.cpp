// phongview [FILE] [--size WxH] [--frames N] [--screenshot PATH] [--set PATH=VALUE]...
// The interactive window, drawn on demand; without a display, one offscreen
// render to phongview.png instead.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <array>
#include <memory>
#include <optional>

#include <imgui.h>
#include <imgui_impl_glfw.h>

#include "cli/cli_args.hpp"
#include "cli/commands.hpp"
#include "cli/usage.hpp"
#include "io/scene_input.hpp"
#include "viewer/viewer_core.hpp"
#include "context/glfw_window.hpp"
#include "render/offscreen_render.hpp"
#include "render/png_write.hpp"
#include "base/input_error.hpp"
#include "base/quote.hpp"

namespace pv {
namespace {

using Clock = std::chrono::steady_clock;
constexpr long long kMaxFrames = 1'000'000;   // --frames N
constexpr long long kMaxQuitAfterS = 86'400;  // --quit-after SECONDS (a day)

struct ViewerRun {
  int width = 1280, height = 720;
  long frames = 0;                          // 0: until the window closes
  double quit_after_s = 0;                  // 0: never (for tests of the idle behaviour)
  std::string screenshot;                   // written from the last frame, UI included
  bool report_frames = false;               // one line on stderr at exit: frames drawn and their rate
  std::optional<std::array<int, 2>> probe;  // --probe X,Y: as if that pixel were clicked
};

// Bad output is bad input: an InputError naming the path and the reason (exit 2).
void write_png_or_throw(const std::string& path, int w, int h, const std::vector<std::uint8_t>& rgb) {
  write_png(path, w, h, 3, rgb.data());
}

int render_offscreen_instead(const Scene& scene, const ViewerRun& run, const std::string& why) {
  OffscreenSession session(OffscreenBackend::Auto, run.width, run.height);
  const std::string path = (std::filesystem::current_path() / "phongview.png").string();
  double encode_ms = 0;
  const OffscreenImage img = render_png(session, scene, path, encode_ms);
  std::fprintf(stderr, "phongview: %s; rendered the scene offscreen (%s) to %s\n",
               quote_input(why, 1000).c_str(), img.backend.c_str(), quote_input(path).c_str());
  return kExitOk;
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Waits for input unless a frame is due: an idle window draws nothing.
void wait_or_poll(GlfwWindow& window, const ViewerRun& run, bool frame_due, Clock::time_point start) {
  if (frame_due || run.frames > 0) window.poll_events();
  else if (run.quit_after_s > 0) window.wait_events(std::max(0.001, run.quit_after_s - seconds_since(start)));
  else window.wait_events();
}

int window_loop(GlfwWindow& window, ViewerCore& core, const ViewerRun& run) {
  const auto start = Clock::now();
  long frames = 0;
  int pending = 3;  // ImGui lays windows out over the first frames
  unsigned long seen_events = window.event_count();
  Clock::time_point steady_start = start;  // after the first frames, for the rate
  while (!window.should_close()) {
    wait_or_poll(window, run, pending > 0, start);
    if (run.quit_after_s > 0 && seconds_since(start) >= run.quit_after_s) break;
    if (window.event_count() != seen_events)
      pending = std::max(pending, 2);  // input: this frame and the next
    seen_events = window.event_count();
    const int fb_w = window.framebuffer_width(), fb_h = window.framebuffer_height();
    if ((pending <= 0 && run.frames == 0) || fb_w <= 0 || fb_h <= 0) continue;
    const auto t0 = Clock::now();
    const bool last = run.frames > 0 && frames + 1 >= run.frames;
    if (last && !run.screenshot.empty()) core.request_capture(true, "");
    ImGui_ImplGlfw_NewFrame();
    core.frame(fb_w, fb_h);
    if (last && !run.screenshot.empty()) write_png_or_throw(run.screenshot, fb_w, fb_h, core.last_capture());
    window.swap_buffers();
    core.ui().push_frame_ms(float(seconds_since(t0) * 1000.0));
    if (++frames == 10) steady_start = Clock::now();
    pending = core.wants_redraw() ? 2 : pending - 1;
    window.set_title(core.title());
    if (last) break;
  }
  if (run.report_frames) {
    const double steady_s = seconds_since(steady_start);
    std::fprintf(stderr, "phongview: drew %ld frames in %.2f s; frames 11..%ld at %.1f fps\n", frames,
                 seconds_since(start), frames,
                 frames > 10 && steady_s > 0 ? double(frames - 10) / steady_s : 0.0);
  }
  return kExitOk;
}

ViewerRun parse_run(const CliArgs& cli) {
  ViewerRun run;
  cli.size(run.width, run.height);
  // Whole numbers in documented ranges (docs/contract.md, Command line): a
  // --frames of 1e300 or inf would never return.
  if (auto v = cli.value("--frames")) run.frames = long(parse_int_in(*v, 1, kMaxFrames, "--frames"));
  if (auto v = cli.value("--quit-after"))
    run.quit_after_s = double(parse_int_in(*v, 0, kMaxQuitAfterS, "--quit-after"));
  run.screenshot = cli.value("--screenshot").value_or("");
  if (!run.screenshot.empty()) require_png_path(run.screenshot, "--screenshot");
  run.report_frames = cli.flag("--report-frames");
  if (auto v = cli.value("--probe")) {
    std::array<int, 2> p{};
    parse_int_pair(*v, ',', "--probe", p[0], p[1]);
    run.probe = p;
  }
  if (!run.screenshot.empty() && run.frames == 0) run.frames = 1;  // a screenshot needs a last frame
  return run;
}

}  // namespace

int run_viewer(const Args& args) {
  const CliArgs cli(args, {"--size", "--frames", "--screenshot", "--set", "--quit-after", "--probe"},
                    {"--report-frames"});
  if (cli.help()) return print_command_usage("phongview");
  const std::string file = cli.optional_file("phongview");
  const ViewerRun run = parse_run(cli);
  Scene scene = load_input_scene(file, cli.overrides());  // bad input: exit 2 before any window
  if (!display_available())
    return render_offscreen_instead(scene, run, "no display (DISPLAY and WAYLAND_DISPLAY are unset)");
  std::unique_ptr<GlfwWindow> window;
  try {
    window = std::make_unique<GlfwWindow>(GlfwWindowDesc{run.width, run.height, "phongview", true, true});
  } catch (const GlContextError& e) {
    return render_offscreen_instead(scene, run, std::string("no window (") + e.what() + ")");
  }
  int result = kExitOk;
  {
    ViewerCore core(window->loader(), std::move(scene), "glfw");
    ImGui_ImplGlfw_InitForOpenGL(window->handle(), true);
    window->on_drop([&core](const std::vector<std::string>& paths) {
      if (!paths.empty()) core.ui().open_request = paths.front();
    });
    if (!file.empty()) remember_recent(core.ui(), file);
    window->set_title(core.title());
    if (run.probe) core.probe_at((*run.probe)[0], (*run.probe)[1]);
    result = window_loop(*window, core, run);
    ImGui_ImplGlfw_Shutdown();
  }
  return result;
}

}  // namespace pv
