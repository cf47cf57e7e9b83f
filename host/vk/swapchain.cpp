#include "swapchain.h"

#include <algorithm>

#include "check.h"

namespace curtain::vk {

Result<std::unique_ptr<Swapchain>> Swapchain::create(Context& ctx, VkExtent2D wanted) {
  CURTAIN_CHECK(ctx.surface() != VK_NULL_HANDLE);
  std::unique_ptr<Swapchain> s(new Swapchain(ctx));
  uint32_t n = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice(), ctx.surface(), &n, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(n);
  vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice(), ctx.surface(), &n, formats.data());
  for (VkFormat want : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM}) {
    for (const VkSurfaceFormatKHR& f : formats) {
      if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR && !s->format_) {
        s->format_ = f.format;
        s->colorSpace_ = f.colorSpace;
      }
    }
  }
  if (!s->format_) {
    return Error{"Vulkan: the window surface offers neither B8G8R8A8_UNORM nor R8G8B8A8_UNORM"};
  }
  // Progressive refinement wants every frame's work shown without waiting for vertical blank:
  // mailbox or immediate when offered, else FIFO (always available).
  vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physicalDevice(), ctx.surface(), &n, nullptr);
  std::vector<VkPresentModeKHR> modes(n);
  vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physicalDevice(), ctx.surface(), &n, modes.data());
  for (VkPresentModeKHR want : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR}) {
    if (s->presentMode_ == VK_PRESENT_MODE_FIFO_KHR &&
        std::find(modes.begin(), modes.end(), want) != modes.end()) {
      s->presentMode_ = want;
    }
  }
  CURTAIN_TRY(s->recreate(wanted));
  return s;
}

Status Swapchain::recreate(VkExtent2D wanted) {
  VkDevice dev = ctx_.device();
  vkDeviceWaitIdle(dev);
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physicalDevice(), ctx_.surface(), &caps));
  if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT)) {
    return Error{"Vulkan: the window surface does not allow transfers into its images"};
  }
  canReadBack_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
  // currentExtent 0xFFFFFFFF: the surface takes the swapchain's size (Wayland); else it is fixed.
  if (caps.currentExtent.width != UINT32_MAX) {
    extent_ = caps.currentExtent;
  } else {
    extent_.width = std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent_.height = std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (extent_.width == 0 || extent_.height == 0) return Error{"Vulkan: the window has no area"};
  uint32_t count = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);

  VkSwapchainCreateInfoKHR sci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  sci.surface = ctx_.surface();
  sci.minImageCount = count;
  sci.imageFormat = format_;
  sci.imageColorSpace = colorSpace_;
  sci.imageExtent = extent_;
  sci.imageArrayLayers = 1;
  sci.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | (canReadBack_ ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
  sci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  sci.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR)
                         ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                         : caps.currentTransform;
  sci.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  for (VkCompositeAlphaFlagBitsKHR a : {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
                                        VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR,
                                        VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR}) {
    if (caps.supportedCompositeAlpha & a) {
      sci.compositeAlpha = a;
      break;
    }
  }
  sci.presentMode = presentMode_;
  sci.clipped = VK_TRUE;
  sci.oldSwapchain = swapchain_;
  VkSwapchainKHR created = VK_NULL_HANDLE;
  VkResult r = vkCreateSwapchainKHR(dev, &sci, nullptr, &created);
  destroyImages();
  if (swapchain_) vkDestroySwapchainKHR(dev, swapchain_, nullptr);
  swapchain_ = created;
  if (r != VK_SUCCESS) {
    return Error{std::string("Vulkan: cannot create the window's swapchain (") + resultName(r) + ")"};
  }
  VK_CHECK(vkGetSwapchainImagesKHR(dev, swapchain_, &count, nullptr));
  images_.resize(count);
  VK_CHECK(vkGetSwapchainImagesKHR(dev, swapchain_, &count, images_.data()));
  renderDone_.resize(count);
  VkSemaphoreCreateInfo semi{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  for (VkSemaphore& sem : renderDone_) VK_CHECK(vkCreateSemaphore(dev, &semi, nullptr, &sem));
  return {};
}

void Swapchain::destroyImages() {
  for (VkSemaphore sem : renderDone_) vkDestroySemaphore(ctx_.device(), sem, nullptr);
  renderDone_.clear();
  images_.clear();  // owned by the swapchain
}

Swapchain::~Swapchain() {
  vkDeviceWaitIdle(ctx_.device());
  destroyImages();
  if (swapchain_) vkDestroySwapchainKHR(ctx_.device(), swapchain_, nullptr);
}

VkResult Swapchain::acquire(VkSemaphore signal, uint32_t* index) {
  VkResult r = vkAcquireNextImageKHR(ctx_.device(), swapchain_, UINT64_MAX, signal, VK_NULL_HANDLE, index);
  if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR && r != VK_ERROR_OUT_OF_DATE_KHR) VK_CHECK(r);
  return r;
}

VkResult Swapchain::present(uint32_t index) {
  VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &renderDone_[index];
  pi.swapchainCount = 1;
  pi.pSwapchains = &swapchain_;
  pi.pImageIndices = &index;
  VkResult r = vkQueuePresentKHR(ctx_.queue(), &pi);
  if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR && r != VK_ERROR_OUT_OF_DATE_KHR) VK_CHECK(r);
  return r;
}

}  // namespace curtain::vk
