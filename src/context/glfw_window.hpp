// A GL 3.3 core context in a GLFW window: resizable, high-DPI aware, vsync on.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "context/gl_context.hpp"

struct GLFWwindow;

namespace pv {

struct GlfwWindowDesc {
  int width = 1280, height = 720;  // window size in screen coordinates
  std::string title = "phongview";
  bool vsync = true;
  bool visible = true;
};

class GlfwWindow final : public GlContext {
 public:
  // Initialises GLFW and opens the window; throws GlContextError saying why not.
  explicit GlfwWindow(const GlfwWindowDesc& desc);
  ~GlfwWindow() override;
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  const char* backend_name() const override { return "glfw"; }
  GlLoader loader() const override;
  void make_current() override;
  int framebuffer_width() const override;  // pixels (larger than the window on high-DPI screens)
  int framebuffer_height() const override;
  int window_width() const;  // screen coordinates (mouse positions use these)
  int window_height() const;

  GLFWwindow* handle() const { return window_; }
  void set_title(const std::string& title);
  bool should_close() const;
  void request_close();
  void swap_buffers();
  // Blocks until an event arrives (render on demand) or processes pending ones.
  void wait_events();
  void wait_events(double timeout_s);
  void poll_events();
  // Incremented by every input, resize or focus event (ImGui chains to these).
  unsigned long event_count() const { return events_; }
  void note_event() { ++events_; }

  // Called with the paths dropped onto the window.
  void on_drop(std::function<void(const std::vector<std::string>&)> fn) { drop_ = std::move(fn); }
  void deliver_drop(const std::vector<std::string>& paths);

 private:
  GLFWwindow* window_ = nullptr;
  unsigned long events_ = 0;
  std::function<void(const std::vector<std::string>&)> drop_;
};

// Whether a display is there to open a window on: DISPLAY or WAYLAND_DISPLAY is set.
bool display_available();

}  // namespace pv
