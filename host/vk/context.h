// The Vulkan instance, the chosen physical device, a logical device with one compute queue (that
// can also present, when a surface is given), a command pool, and the validation-layer hook.
#pragma once

#include <vulkan/vulkan.h>

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"

namespace curtain::vk {

struct ContextOptions {
  // "" picks the first suitable device (discrete > integrated > others > CPU); a number picks
  // that index of vkEnumeratePhysicalDevices; any other text picks the first device whose name
  // contains it (case-insensitive), e.g. "llvmpipe".
  std::string device;
  // Enable VK_LAYER_KHRONOS_validation and count its messages. Also on when the environment sets
  // CURTAIN_VALIDATION=1 (every test run does).
  bool validation = false;
  std::vector<const char*> instanceExtensions;  // e.g. from glfwGetRequiredInstanceExtensions
  std::vector<const char*> deviceExtensions;    // e.g. VK_KHR_swapchain
  // Called with the new instance to create a surface the queue must be able to present to.
  std::function<VkSurfaceKHR(VkInstance)> createSurface;
};

struct DeviceReport {
  std::string name;
  std::string type;
  bool accepted = false;
  std::string reason;  // why it was rejected
};

class Context {
 public:
  static Result<std::unique_ptr<Context>> create(const ContextOptions& options);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physicalDevice() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queueFamily() const { return queueFamily_; }
  VkSurfaceKHR surface() const { return surface_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  std::string deviceName() const { return properties_.deviceName; }
  bool isCpuDevice() const { return properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU; }
  // Nanoseconds per timestamp tick, or 0 when the compute queue has no timestamps.
  double timestampPeriodNs() const { return timestampPeriodNs_; }
  const std::vector<DeviceReport>& deviceReports() const { return reports_; }

  // Number of validation messages (warnings and errors) seen so far.
  uint64_t validationMessageCount() const { return validationMessages_.load(); }
  bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }

  // Records commands with `record`, submits them to the queue and waits.
  void submitAndWait(const std::function<void(VkCommandBuffer)>& record);

  VkPipelineCache pipelineCache() const { return pipelineCache_; }

  // Kernels compiled on this device (vk/kernel.cpp), by a hash of their name, SPIR-V and
  // specialisation: a kernel variant is compiled once per context, however many renderers make
  // it (lavapipe's VkPipelineCache keeps nothing). Destroyed with the context.
  struct CompiledKernel {
    VkShaderModule module = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
  };
  std::map<uint64_t, CompiledKernel>& compiledKernels() { return compiledKernels_; }

  uint32_t findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags required,
                          VkMemoryPropertyFlags preferred) const;

 private:
  Context() = default;
  // The steps of create(), in order (the window surface, when asked for, comes between the first
  // two): the instance with the validation layer and its messenger, the physical device (every
  // device's DeviceReport kept, the preferred suitable one chosen), the logical device and queue,
  // and the command pool, fence and pipeline cache.
  Status createInstance(const ContextOptions& options, bool validation);
  Status choosePhysicalDevice(const ContextOptions& options);
  Status createDevice(const ContextOptions& options);
  void createCommandObjects();
  static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT*,
                                                   void*);

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queueFamily_ = 0;
  VkCommandPool commandPool_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkPipelineCache pipelineCache_ = VK_NULL_HANDLE;
  std::map<uint64_t, CompiledKernel> compiledKernels_;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  double timestampPeriodNs_ = 0.0;
  std::vector<DeviceReport> reports_;
  std::atomic<uint64_t> validationMessages_{0};
};

// Formats the device list ("accepted"/"rejected: reason") for error messages and `curtain info`.
std::string describeDevices(const std::vector<DeviceReport>& reports);

}  // namespace curtain::vk
