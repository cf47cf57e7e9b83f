// A swapchain on the Context's surface whose images are filled by transfers, not rendering: the
// renderer's resolve kernel writes 8-bit sRGB-encoded pixels to a buffer and the window copies
// them in (vkCmdCopyBufferToImage). So the format is 8-bit UNORM (the encoding is already done;
// an _SRGB format would encode twice), and images also allow TRANSFER_SRC where the surface
// supports it, so a screenshot reads back exactly what was presented.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <vector>

#include "context.h"

namespace curtain::vk {

class Swapchain {
 public:
  // `wanted` is the window's framebuffer size; the surface may dictate another (extent()).
  static Result<std::unique_ptr<Swapchain>> create(Context& ctx, VkExtent2D wanted);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Re-creates the images for a new window size (waits for the device to go idle first).
  Status recreate(VkExtent2D wanted);

  VkExtent2D extent() const { return extent_; }
  VkFormat format() const { return format_; }
  // True for B8G8R8A8: the resolve kernel then writes blue in the first byte.
  bool bgra() const { return format_ == VK_FORMAT_B8G8R8A8_UNORM; }
  bool canReadBack() const { return canReadBack_; }
  uint32_t imageCount() const { return uint32_t(images_.size()); }
  VkImage image(uint32_t index) const { return images_[index]; }
  // Signalled when the image `index` has been filled; one per image, because the presentation
  // engine may still hold the previous frame's semaphore when the next frame signals.
  VkSemaphore renderDone(uint32_t index) const { return renderDone_[index]; }
  VkPresentModeKHR presentMode() const { return presentMode_; }

  // VK_SUCCESS, VK_SUBOPTIMAL_KHR or VK_ERROR_OUT_OF_DATE_KHR (then recreate and try again).
  VkResult acquire(VkSemaphore signal, uint32_t* index);
  VkResult present(uint32_t index);

 private:
  explicit Swapchain(Context& ctx) : ctx_(ctx) {}
  void destroyImages();

  Context& ctx_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{};
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkColorSpaceKHR colorSpace_ = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
  bool canReadBack_ = false;
  std::vector<VkImage> images_;
  std::vector<VkSemaphore> renderDone_;
};

}  // namespace curtain::vk
