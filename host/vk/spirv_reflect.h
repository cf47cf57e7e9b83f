// What a compute kernel's SPIR-V declares about its interface: the descriptor bindings of set 0
// (binding number, descriptor type, array size) and the size of its push-constant block. The
// host's pipeline layout is made from this, so that a kernel's bindings are declared once, in its
// GLSL (design.md §3), and a host whose push constants differ in size from the shader's block is
// stopped before a dispatch instead of corrupting it. Reads the module as the SPIR-V 1.6
// specification lays it out (sections 2.3 and 3); no Vulkan objects are made here.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/error.h"

namespace curtain::vk {

struct ReflectedBinding {
  uint32_t binding = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  uint32_t count = 1;  // descriptor array length (1 for a single descriptor)
  std::string name;    // the GLSL variable's or block's name, for messages
};

struct KernelInterface {
  std::vector<ReflectedBinding> bindings;  // set 0, ascending binding numbers
  uint32_t pushConstantBytes = 0;          // 0: no push-constant block
};

// The interface of a module's resources in descriptor set 0. An Error names the kernel and what
// could not be read (a truncated module, a binding in another set, a resource kind the Kernel
// class does not create descriptors for).
Result<KernelInterface> reflectKernel(const std::string& kernelName,
                                      std::span<const uint32_t> spirv);

// "storage buffer", "uniform texel buffer", ... for messages.
const char* descriptorTypeName(VkDescriptorType type);

}  // namespace curtain::vk
