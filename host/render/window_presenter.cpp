#include "window_presenter.h"

#include <utility>

#include "vk/check.h"

namespace curtain {

namespace {
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                  VkAccessFlags srcAccess, VkAccessFlags dstAccess, VkPipelineStageFlags srcStage,
                  VkPipelineStageFlags dstStage) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = srcAccess;
  b.dstAccessMask = dstAccess;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 0, nullptr, 0, nullptr, 1, &b);
}
}  // namespace

Result<std::unique_ptr<WindowPresenter>> WindowPresenter::create(vk::Context& ctx, VkExtent2D windowSize) {
  std::unique_ptr<WindowPresenter> p(new WindowPresenter(ctx));
  Result<std::unique_ptr<vk::Swapchain>> s = vk::Swapchain::create(ctx, windowSize);
  if (!s.ok()) return s.error();
  p->swapchain_ = std::move(s.value());
  VkDevice dev = ctx.device();
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = ctx.queueFamily();
  VK_CHECK(vkCreateCommandPool(dev, &pci, nullptr, &p->pool_));
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = p->pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VK_CHECK(vkAllocateCommandBuffers(dev, &ai, &p->cmd_));
  VkSemaphoreCreateInfo semi{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VK_CHECK(vkCreateSemaphore(dev, &semi, nullptr, &p->acquired_));
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK_CHECK(vkCreateFence(dev, &fci, nullptr, &p->done_));
  return p;
}

WindowPresenter::~WindowPresenter() {
  VkDevice dev = ctx_.device();
  vkDeviceWaitIdle(dev);
  swapchain_.reset();
  vkDestroyFence(dev, done_, nullptr);
  vkDestroySemaphore(dev, acquired_, nullptr);
  vkDestroyCommandPool(dev, pool_, nullptr);
}

Status WindowPresenter::resize(VkExtent2D windowSize) {
  needsResize_ = false;
  return swapchain_->recreate(windowSize);
}

void WindowPresenter::record(VkCommandBuffer cmd, Renderer& renderer, uint32_t index, bool capture) {
  const VkExtent2D e = swapchain_->extent();
  const VkImage image = swapchain_->image(index);
  renderer.recordResolve(cmd, swapchain_->bgra());
  // The previous contents are not needed: every pixel is overwritten.
  imageBarrier(cmd, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
               VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {e.width, e.height, 1};
  vkCmdCopyBufferToImage(cmd, renderer.displayBuffer().handle(), image,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  VkImageLayout layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  if (capture && swapchain_->canReadBack()) {
    imageBarrier(cmd, image, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT,
                 VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    vkCmdCopyImageToBuffer(cmd, image, layout, readback_.handle(), 1, &region);
  } else if (capture) {
    // The surface forbids reading its images: keep the exact bytes that were copied in instead.
    VkBufferCopy all{0, 0, VkDeviceSize(e.width) * e.height * 4};
    vkCmdCopyBuffer(cmd, renderer.displayBuffer().handle(), readback_.handle(), 1, &all);
  }
  if (capture) {
    VkMemoryBarrier mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    mb.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    mb.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &mb, 0,
                         nullptr, 0, nullptr);
  }
  // Presentation waits on the semaphore, so no destination access or stage is needed here.
  imageBarrier(cmd, image, layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
               layout == VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL ? VK_ACCESS_TRANSFER_WRITE_BIT : 0, 0,
               VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
}

WindowPresenter::Outcome WindowPresenter::present(Renderer& renderer, bool capture) {
  const VkExtent2D e = swapchain_->extent();
  CURTAIN_CHECK_EQ(renderer.options().width, e.width);
  CURTAIN_CHECK_EQ(renderer.options().height, e.height);
  const VkDeviceSize bytes = VkDeviceSize(e.width) * e.height * 4;
  if (capture && readback_.size() != bytes) {
    Result<vk::Buffer> b = vk::Buffer::create(ctx_, bytes, 0, vk::MemoryKind::HostVisible, "screenshot");
    CURTAIN_CHECK(b.ok());
    readback_ = std::move(b.value());
  }
  uint32_t index = 0;
  if (swapchain_->acquire(acquired_, &index) == VK_ERROR_OUT_OF_DATE_KHR) {
    needsResize_ = true;
    return Outcome::OutOfDate;
  }
  VK_CHECK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd_, &bi));
  record(cmd_, renderer, index, capture);
  VK_CHECK(vkEndCommandBuffer(cmd_));

  // The resolve kernel may run before the image is available; only the copy waits.
  VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  VkSemaphore signal = swapchain_->renderDone(index);
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.waitSemaphoreCount = 1;
  si.pWaitSemaphores = &acquired_;
  si.pWaitDstStageMask = &waitStage;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd_;
  si.signalSemaphoreCount = 1;
  si.pSignalSemaphores = &signal;
  VK_CHECK(vkQueueSubmit(ctx_.queue(), 1, &si, done_));
  VkResult r = swapchain_->present(index);
  if (r != VK_SUCCESS) needsResize_ = true;
  // One frame in flight: the renderer waits for its own work anyway, and waiting here makes the
  // acquire semaphore, the command buffer and the readback free for the next frame.
  VK_CHECK(vkWaitForFences(ctx_.device(), 1, &done_, VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(ctx_.device(), 1, &done_));
  if (capture) {
    lastImage_.resize(bytes);
    readback_.download(lastImage_.data(), bytes);
    // Either source holds blue first on a BGRA swapchain; PNG wants red first.
    if (swapchain_->bgra()) {
      for (size_t i = 0; i < lastImage_.size(); i += 4) std::swap(lastImage_[i], lastImage_[i + 2]);
    }
    lastExtent_ = e;
  }
  return Outcome::Presented;
}

}  // namespace curtain
