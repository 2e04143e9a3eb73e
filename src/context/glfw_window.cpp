// GLFW window context: GL 3.3 core, resizable, vsync, drag-and-drop, event counting.
#include "context/glfw_window.hpp"

#include <cstdlib>
#include <string>

#include <GLFW/glfw3.h>

#include "context/driver_pinning.hpp"

namespace pv {
namespace {

std::string g_last_error;  // GLFW reports errors through a callback

void record_error(int code, const char* what) {
  g_last_error = std::to_string(code) + " " + (what ? what : "");
}

GlfwWindow* owner(GLFWwindow* w) { return static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w)); }

void install_callbacks(GLFWwindow* w) {
  // ImGui's GLFW backend is initialised after these and chains to them.
  glfwSetCursorPosCallback(w, [](GLFWwindow* win, double, double) { owner(win)->note_event(); });
  glfwSetMouseButtonCallback(w, [](GLFWwindow* win, int, int, int) { owner(win)->note_event(); });
  glfwSetScrollCallback(w, [](GLFWwindow* win, double, double) { owner(win)->note_event(); });
  glfwSetKeyCallback(w, [](GLFWwindow* win, int, int, int, int) { owner(win)->note_event(); });
  glfwSetCharCallback(w, [](GLFWwindow* win, unsigned) { owner(win)->note_event(); });
  glfwSetWindowFocusCallback(w, [](GLFWwindow* win, int) { owner(win)->note_event(); });
  glfwSetCursorEnterCallback(w, [](GLFWwindow* win, int) { owner(win)->note_event(); });
  glfwSetFramebufferSizeCallback(w, [](GLFWwindow* win, int, int) { owner(win)->note_event(); });
  glfwSetWindowRefreshCallback(w, [](GLFWwindow* win) { owner(win)->note_event(); });
  glfwSetDropCallback(w, [](GLFWwindow* win, int n, const char** paths) {
    owner(win)->deliver_drop(std::vector<std::string>(paths, paths + n));
  });
}

}  // namespace

bool display_available() {
  const char* x = std::getenv("DISPLAY");
  const char* wl = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (wl && *wl);
}

GlfwWindow::GlfwWindow(const GlfwWindowDesc& desc) {
  glfwSetErrorCallback(record_error);
  if (!glfwInit()) throw GlContextError("glfw: glfwInit failed (" + g_last_error + ")");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // high-DPI: window in screen coordinates
  glfwWindowHint(GLFW_VISIBLE, desc.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  window_ = glfwCreateWindow(desc.width, desc.height, desc.title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string why = g_last_error;
    glfwTerminate();
    throw GlContextError("glfw: could not create a GL 3.3 core window (" + why + ")");
  }
  glfwSetWindowUserPointer(window_, this);
  glfwMakeContextCurrent(window_);
  pin_driver_libraries();  // sanitizer builds only
  glfwSwapInterval(desc.vsync ? 1 : 0);
  install_callbacks(window_);
}

GlfwWindow::~GlfwWindow() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

GlLoader GlfwWindow::loader() const { return reinterpret_cast<GlLoader>(&glfwGetProcAddress); }
void GlfwWindow::make_current() { glfwMakeContextCurrent(window_); }

int GlfwWindow::framebuffer_width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}
int GlfwWindow::framebuffer_height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return h;
}
int GlfwWindow::window_width() const {
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  return w;
}
int GlfwWindow::window_height() const {
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  return h;
}

void GlfwWindow::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
bool GlfwWindow::should_close() const { return glfwWindowShouldClose(window_) != 0; }
void GlfwWindow::request_close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void GlfwWindow::swap_buffers() { glfwSwapBuffers(window_); }
void GlfwWindow::wait_events() { glfwWaitEvents(); }
void GlfwWindow::wait_events(double timeout_s) { glfwWaitEventsTimeout(timeout_s); }
void GlfwWindow::poll_events() { glfwPollEvents(); }

void GlfwWindow::deliver_drop(const std::vector<std::string>& paths) {
  note_event();
  if (drop_) drop_(paths);
}

}  // namespace pv
