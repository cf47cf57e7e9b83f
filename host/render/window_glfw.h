// The preview's GLFW window: opening it (or saying clearly why there is no display), its Vulkan
// surface, and its input callbacks translated into WindowInput calls. Only this file and the
// frame loop know about GLFW.
#pragma once

#include <vulkan/vulkan.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "window_input.h"

struct GLFWwindow;

namespace curtain {

class GlfwWindow {
 public:
  // Fails with a message pointing to `curtain render` when there is no display.
  static Result<std::unique_ptr<GlfwWindow>> open(uint32_t width, uint32_t height, const std::string& title,
                                                  WindowInput& input);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  static std::vector<const char*> requiredInstanceExtensions();
  VkSurfaceKHR createSurface(VkInstance instance);

  VkExtent2D framebufferSize() const;
  // Set when the framebuffer size changed since the last call (cleared by it).
  bool takeResized();
  // Asks the window system for a new size and waits (up to 2 s) until the window has it, so a
  // script's next frame sees the new size exactly as a user's drag would deliver it.
  void requestSize(uint32_t width, uint32_t height);
  void setTitle(const std::string& title);
  bool shouldClose() const;
  void poll();
  void waitEvents(double seconds);

 private:
  GlfwWindow(WindowInput& input) : input_(input) {}
  static void onKey(GLFWwindow*, int key, int scancode, int action, int mods);
  static void onButton(GLFWwindow*, int button, int action, int mods);
  static void onCursor(GLFWwindow*, double x, double y);
  static void onScroll(GLFWwindow*, double dx, double dy);
  static void onFramebufferSize(GLFWwindow*, int width, int height);

  WindowInput& input_;
  GLFWwindow* window_ = nullptr;
  bool resized_ = false;
};

}  // namespace curtain
