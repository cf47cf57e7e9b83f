#include "window_glfw.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdlib>
#include <thread>

namespace curtain {

namespace {
std::string lastGlfwError;

void onGlfwError(int, const char* description) { lastGlfwError = description ? description : ""; }

bool envSet(const char* name) {
  const char* v = std::getenv(name);
  return v && *v;
}

Key keyFromGlfw(int key) {
  switch (key) {
    case GLFW_KEY_W: return Key::W;
    case GLFW_KEY_A: return Key::A;
    case GLFW_KEY_S: return Key::S;
    case GLFW_KEY_D: return Key::D;
    case GLFW_KEY_Q: return Key::Q;
    case GLFW_KEY_E: return Key::E;
    case GLFW_KEY_HOME: return Key::Home;
    case GLFW_KEY_P: return Key::P;
    case GLFW_KEY_SPACE: return Key::Space;
    // '+' is shift+'=' on US layouts; the keypad has its own.
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: return Key::Plus;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: return Key::Minus;
    case GLFW_KEY_F1: return Key::F1;
    case GLFW_KEY_ESCAPE: return Key::Escape;
    default: return Key::Unknown;
  }
}

GlfwWindow* self(GLFWwindow* w) { return static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w)); }
}  // namespace

Result<std::unique_ptr<GlfwWindow>> GlfwWindow::open(uint32_t width, uint32_t height,
                                                     const std::string& title, WindowInput& input) {
  const std::string hint =
      "; `curtain render` renders without a window (to PNG/EXR), or run under a virtual display "
      "(tools/with-xvfb.sh curtain view ...)";
  if (!envSet("DISPLAY") && !envSet("WAYLAND_DISPLAY")) {
    return Error{"curtain view needs a display, but neither DISPLAY nor WAYLAND_DISPLAY is set" + hint};
  }
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) return Error{"cannot open a window (" + lastGlfwError + ")" + hint};
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    return Error{"the window system has no Vulkan support (no loader or no surface extension)" + hint};
  }
  std::unique_ptr<GlfwWindow> w(new GlfwWindow(input));
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  w->window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
  if (!w->window_) {
    glfwTerminate();
    return Error{"cannot create a " + std::to_string(width) + "x" + std::to_string(height) + " window (" +
                 lastGlfwError + ")" + hint};
  }
  glfwSetWindowUserPointer(w->window_, w.get());
  glfwSetKeyCallback(w->window_, onKey);
  glfwSetMouseButtonCallback(w->window_, onButton);
  glfwSetCursorPosCallback(w->window_, onCursor);
  glfwSetScrollCallback(w->window_, onScroll);
  glfwSetFramebufferSizeCallback(w->window_, onFramebufferSize);
  VkExtent2D fb = w->framebufferSize();
  input.setViewport(fb.width, fb.height);
  return w;
}

GlfwWindow::~GlfwWindow() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<const char*> GlfwWindow::requiredInstanceExtensions() {
  uint32_t n = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&n);
  return std::vector<const char*>(names, names + n);
}

VkSurfaceKHR GlfwWindow::createSurface(VkInstance instance) {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  if (glfwCreateWindowSurface(instance, window_, nullptr, &surface) != VK_SUCCESS) return VK_NULL_HANDLE;
  return surface;
}

VkExtent2D GlfwWindow::framebufferSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {uint32_t(w > 0 ? w : 0), uint32_t(h > 0 ? h : 0)};
}

bool GlfwWindow::takeResized() {
  bool r = resized_;
  resized_ = false;
  return r;
}

void GlfwWindow::requestSize(uint32_t width, uint32_t height) {
  glfwSetWindowSize(window_, int(width), int(height));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (std::chrono::steady_clock::now() < deadline) {
    glfwPollEvents();
    VkExtent2D fb = framebufferSize();
    if (fb.width == width && fb.height == height) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void GlfwWindow::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
bool GlfwWindow::shouldClose() const { return glfwWindowShouldClose(window_); }
void GlfwWindow::poll() { glfwPollEvents(); }
void GlfwWindow::waitEvents(double seconds) { glfwWaitEventsTimeout(seconds); }

void GlfwWindow::onKey(GLFWwindow* w, int key, int, int action, int) {
  if (action == GLFW_REPEAT) return;  // held keys are tracked by press and release
  self(w)->input_.key(keyFromGlfw(key), action == GLFW_PRESS);
}

void GlfwWindow::onButton(GLFWwindow* w, int button, int action, int mods) {
  MouseButton b = button == GLFW_MOUSE_BUTTON_MIDDLE  ? MouseButton::Middle
                  : button == GLFW_MOUSE_BUTTON_RIGHT ? MouseButton::Right
                                                      : MouseButton::Left;
  self(w)->input_.mouseButton(b, action == GLFW_PRESS, (mods & GLFW_MOD_SHIFT) != 0);
}

void GlfwWindow::onCursor(GLFWwindow* w, double x, double y) { self(w)->input_.cursor(x, y); }
void GlfwWindow::onScroll(GLFWwindow* w, double, double dy) { self(w)->input_.scroll(dy); }

void GlfwWindow::onFramebufferSize(GLFWwindow* w, int width, int height) {
  GlfwWindow* s = self(w);
  s->resized_ = true;
  s->input_.setViewport(uint32_t(width > 0 ? width : 0), uint32_t(height > 0 ? height : 0));
}

}  // namespace curtain
