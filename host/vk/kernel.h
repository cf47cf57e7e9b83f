// A compute kernel: a pipeline made from embedded SPIR-V, its descriptor set layout (storage and
// uniform buffers in set 0), one descriptor set, and specialisation constants (constant_id i takes
// specialization[i]), which let the driver remove unused code paths (issue 5).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "buffer.h"

namespace curtain::vk {

struct KernelBinding {
  uint32_t binding;
  // VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, _UNIFORM_BUFFER or _UNIFORM_TEXEL_BUFFER
  VkDescriptorType type;
  VkFormat texelFormat = VK_FORMAT_UNDEFINED;  // the view's format (texel buffers only)
};

class Kernel {
 public:
  Kernel(Context& ctx, std::string name, std::span<const uint32_t> spirv,
         std::vector<KernelBinding> bindings, std::vector<uint32_t> specialization = {},
         uint32_t pushConstantBytes = 0);
  ~Kernel();
  Kernel(const Kernel&) = delete;
  Kernel& operator=(const Kernel&) = delete;

  // Texel-buffer bindings get a view of the whole buffer in their KernelBinding's format (the
  // buffer needs VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT); the kernel owns the view.
  void bind(uint32_t binding, const Buffer& buffer);
  void dispatch(VkCommandBuffer cmd, uint32_t x, uint32_t y = 1, uint32_t z = 1,
                const void* pushConstants = nullptr);
  const std::string& name() const { return name_; }

 private:
  Context& ctx_;
  std::string name_;
  std::vector<KernelBinding> bindings_;
  uint32_t pushConstantBytes_;
  VkShaderModule module_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  std::vector<std::pair<uint32_t, VkBufferView>> views_;  // (binding, its current view)
};

// A barrier that makes compute-shader writes visible to the next dispatch and to transfers.
void computeBarrier(VkCommandBuffer cmd);

}  // namespace curtain::vk
