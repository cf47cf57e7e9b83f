#include "check.h"

namespace curtain::vk {

const char* resultName(VkResult r) {
  switch (r) {
#define CURTAIN_VK_RESULT(name) \
  case name:                    \
    return #name;
    CURTAIN_VK_RESULT(VK_SUCCESS)
    CURTAIN_VK_RESULT(VK_NOT_READY)
    CURTAIN_VK_RESULT(VK_TIMEOUT)
    CURTAIN_VK_RESULT(VK_INCOMPLETE)
    CURTAIN_VK_RESULT(VK_SUBOPTIMAL_KHR)
    CURTAIN_VK_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
    CURTAIN_VK_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    CURTAIN_VK_RESULT(VK_ERROR_INITIALIZATION_FAILED)
    CURTAIN_VK_RESULT(VK_ERROR_DEVICE_LOST)
    CURTAIN_VK_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
    CURTAIN_VK_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
    CURTAIN_VK_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
    CURTAIN_VK_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
    CURTAIN_VK_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
    CURTAIN_VK_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
    CURTAIN_VK_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
    CURTAIN_VK_RESULT(VK_ERROR_SURFACE_LOST_KHR)
    CURTAIN_VK_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
    CURTAIN_VK_RESULT(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    CURTAIN_VK_RESULT(VK_ERROR_UNKNOWN)
#undef CURTAIN_VK_RESULT
    default:
      return "VkResult(unnamed)";
  }
}

void vkCheckFailed(VkResult result, const char* call, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: Vulkan call failed with %s (%d): %s\n", file, line,
               resultName(result), int(result), call);
  std::fflush(stderr);
  std::abort();
}

}  // namespace curtain::vk
