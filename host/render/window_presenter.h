// Shows the renderer's image in a swapchain: per frame, acquire an image, resolve the
// accumulation into the renderer's display buffer, copy that buffer into the image, and present.
// With capture on, the presented image is also copied back (image -> host buffer, after the
// copy in and before present), so a screenshot is what the swapchain showed, not a re-render.
#pragma once

#include <memory>
#include <vector>

#include "renderer.h"
#include "vk/swapchain.h"

namespace curtain {

class WindowPresenter {
 public:
  static Result<std::unique_ptr<WindowPresenter>> create(vk::Context& ctx, VkExtent2D windowSize);
  ~WindowPresenter();
  WindowPresenter(const WindowPresenter&) = delete;
  WindowPresenter& operator=(const WindowPresenter&) = delete;

  // After a window resize: a new swapchain; the caller then resizes the renderer to extent().
  Status resize(VkExtent2D windowSize);
  VkExtent2D extent() const { return swapchain_->extent(); }
  const vk::Swapchain& swapchain() const { return *swapchain_; }

  enum class Outcome { Presented, OutOfDate };
  // Presents the renderer's current accumulation; the renderer's size must equal extent().
  // OutOfDate: nothing was shown; resize and call again. `capture` keeps a copy (lastImage()).
  Outcome present(Renderer& renderer, bool capture);
  // True when the last present reported the swapchain suboptimal or out of date.
  bool needsResize() const { return needsResize_; }

  // 8-bit sRGB RGBA (R first) of the last captured present, and its size.
  const std::vector<uint8_t>& lastImage() const { return lastImage_; }
  VkExtent2D lastImageExtent() const { return lastExtent_; }

 private:
  explicit WindowPresenter(vk::Context& ctx) : ctx_(ctx) {}
  void record(VkCommandBuffer cmd, Renderer& renderer, uint32_t index, bool capture);

  vk::Context& ctx_;
  std::unique_ptr<vk::Swapchain> swapchain_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkSemaphore acquired_ = VK_NULL_HANDLE;
  VkFence done_ = VK_NULL_HANDLE;
  vk::Buffer readback_;
  bool needsResize_ = false;
  std::vector<uint8_t> lastImage_;
  VkExtent2D lastExtent_{};
};

}  // namespace curtain
