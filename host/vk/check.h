// VK_CHECK: stays on in release builds and names the VkResult (like Sascha Willems' VulkanTools).
// A failing Vulkan call that a user can cause (no device, out of memory) is turned into an Error
// by the caller instead; VK_CHECK is for calls that fail only when something is broken.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdio>
#include <cstdlib>

namespace curtain::vk {

const char* resultName(VkResult result);

[[noreturn]] void vkCheckFailed(VkResult result, const char* call, const char* file, int line);

}  // namespace curtain::vk

#define VK_CHECK(call)                                                             \
  do {                                                                             \
    VkResult vkCheckResult_ = (call);                                              \
    if (vkCheckResult_ != VK_SUCCESS)                                              \
      ::curtain::vk::vkCheckFailed(vkCheckResult_, #call, __FILE__, __LINE__);     \
  } while (0)
