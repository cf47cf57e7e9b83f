// A compute kernel: a pipeline made from embedded SPIR-V, its descriptor set layout (set 0) and
// push-constant range as the SPIR-V declares them (vk/spirv_reflect.h: the GLSL is the one place a
// kernel's bindings are written), one descriptor set, and specialisation constants (constant_id i
// takes specialization[i]), which let the driver remove unused code paths. Binding a buffer to a
// slot the kernel does not declare, or as the wrong descriptor type, dispatching with a slot left
// unbound, or with push constants of another size than the shader's block, is a bug in the caller
// and stops the program with the kernel's and the slot's names.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "buffer.h"
#include "spirv_reflect.h"

namespace curtain::vk {

// Where the specialisation constants are applied: by the host, which then removes the code they
// make dead before the driver sees the module (vk/spirv_specialise.h), or only by the driver
// (bench_kernel_creation compares the two).
enum class Specialisation { OnHost, InDriver };

class Kernel {
 public:
  Kernel(Context& ctx, std::string name, std::span<const uint32_t> spirv,
         std::vector<uint32_t> specialization = {},
         Specialisation where = Specialisation::OnHost);
  ~Kernel();
  Kernel(const Kernel&) = delete;
  Kernel& operator=(const Kernel&) = delete;

  // A storage or uniform buffer, whole.
  void bind(uint32_t binding, const Buffer& buffer);
  // A uniform texel buffer: a view of the whole buffer in `format` (the buffer needs
  // VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT); the kernel owns the view.
  void bindTexels(uint32_t binding, const Buffer& buffer, VkFormat format);
  // A kernel without push constants.
  void dispatch(VkCommandBuffer cmd, uint32_t x, uint32_t y = 1, uint32_t z = 1);
  // With push constants: T is the host copy of the shader's push-constant block (a struct of
  // shaders/shared), its size checked against the block's.
  template <typename T>
  void dispatch(VkCommandBuffer cmd, uint32_t x, uint32_t y, uint32_t z, const T& pushConstants) {
    record(cmd, x, y, z, &pushConstants, uint32_t(sizeof(T)));
  }
  const std::string& name() const { return name_; }
  const KernelInterface& interface() const { return interface_; }

 private:
  // The index of `binding` in interface_.bindings (a binding the shader lacks stops the program).
  size_t slot(uint32_t binding) const;
  // Points the descriptor at a buffer or a texel view, after checking its declared type.
  void write(uint32_t binding, VkDescriptorType type, const VkDescriptorBufferInfo* info,
             const VkBufferView* view);
  void record(VkCommandBuffer cmd, uint32_t x, uint32_t y, uint32_t z, const void* push,
              uint32_t pushBytes);

  Context& ctx_;
  std::string name_;
  KernelInterface interface_;
  std::vector<bool> bound_;  // parallel to interface_.bindings
  // Owned by the context's cache of compiled kernels (Context::compiledKernels).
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
