#include "kernel.h"

#include "check.h"

namespace curtain::vk {

Kernel::Kernel(Context& ctx, std::string name, std::span<const uint32_t> spirv,
               std::vector<KernelBinding> bindings, std::vector<uint32_t> specialization,
               uint32_t pushConstantBytes)
    : ctx_(ctx), name_(std::move(name)), bindings_(std::move(bindings)),
      pushConstantBytes_(pushConstantBytes) {
  CURTAIN_CHECK(!spirv.empty());
  VkDevice dev = ctx.device();
  VkShaderModuleCreateInfo smci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  smci.codeSize = spirv.size() * sizeof(uint32_t);
  smci.pCode = spirv.data();
  VK_CHECK(vkCreateShaderModule(dev, &smci, nullptr, &module_));

  std::vector<VkDescriptorSetLayoutBinding> lb;
  uint32_t storageCount = 0, uniformCount = 0, texelCount = 0;
  for (const KernelBinding& b : bindings_) {
    lb.push_back({b.binding, b.type, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    (b.type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER         ? uniformCount
     : b.type == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER ? texelCount
                                                         : storageCount)++;
  }
  VkDescriptorSetLayoutCreateInfo dslci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  dslci.bindingCount = uint32_t(lb.size());
  dslci.pBindings = lb.data();
  VK_CHECK(vkCreateDescriptorSetLayout(dev, &dslci, nullptr, &setLayout_));

  VkPushConstantRange pcr{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes_};
  VkPipelineLayoutCreateInfo plci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  plci.setLayoutCount = 1;
  plci.pSetLayouts = &setLayout_;
  plci.pushConstantRangeCount = pushConstantBytes_ ? 1 : 0;
  plci.pPushConstantRanges = &pcr;
  VK_CHECK(vkCreatePipelineLayout(dev, &plci, nullptr, &layout_));

  std::vector<VkSpecializationMapEntry> entries;
  for (uint32_t i = 0; i < specialization.size(); ++i) {
    entries.push_back({i, i * uint32_t(sizeof(uint32_t)), sizeof(uint32_t)});
  }
  VkSpecializationInfo si{uint32_t(entries.size()), entries.data(),
                          specialization.size() * sizeof(uint32_t), specialization.data()};
  VkComputePipelineCreateInfo cpci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  cpci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  cpci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  cpci.stage.module = module_;
  cpci.stage.pName = "main";
  cpci.stage.pSpecializationInfo = entries.empty() ? nullptr : &si;
  cpci.layout = layout_;
  VK_CHECK(vkCreateComputePipelines(dev, ctx.pipelineCache(), 1, &cpci, nullptr, &pipeline_));

  std::vector<VkDescriptorPoolSize> sizes;
  if (storageCount) sizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, storageCount});
  if (uniformCount) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniformCount});
  if (texelCount) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, texelCount});
  VkDescriptorPoolCreateInfo dpci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpci.maxSets = 1;
  dpci.poolSizeCount = uint32_t(sizes.size());
  dpci.pPoolSizes = sizes.data();
  VK_CHECK(vkCreateDescriptorPool(dev, &dpci, nullptr, &pool_));
  VkDescriptorSetAllocateInfo dsai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  dsai.descriptorPool = pool_;
  dsai.descriptorSetCount = 1;
  dsai.pSetLayouts = &setLayout_;
  VK_CHECK(vkAllocateDescriptorSets(dev, &dsai, &set_));
}

Kernel::~Kernel() {
  VkDevice dev = ctx_.device();
  for (auto& [binding, view] : views_) vkDestroyBufferView(dev, view, nullptr);
  vkDestroyDescriptorPool(dev, pool_, nullptr);
  vkDestroyPipeline(dev, pipeline_, nullptr);
  vkDestroyPipelineLayout(dev, layout_, nullptr);
  vkDestroyDescriptorSetLayout(dev, setLayout_, nullptr);
  vkDestroyShaderModule(dev, module_, nullptr);
}

void Kernel::bind(uint32_t binding, const Buffer& buffer) {
  const KernelBinding* kb = nullptr;
  for (const KernelBinding& b : bindings_) {
    if (b.binding == binding) kb = &b;
  }
  CURTAIN_CHECK(kb != nullptr);
  VkDescriptorBufferInfo info{buffer.handle(), 0, VK_WHOLE_SIZE};
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set_;
  w.dstBinding = binding;
  w.descriptorCount = 1;
  w.descriptorType = kb->type;
  w.pBufferInfo = &info;
  VkBufferView view = VK_NULL_HANDLE;
  if (kb->type == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER) {
    CURTAIN_CHECK(kb->texelFormat != VK_FORMAT_UNDEFINED);
    VkBufferViewCreateInfo vci{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
    vci.buffer = buffer.handle();
    vci.format = kb->texelFormat;
    vci.offset = 0;
    vci.range = VK_WHOLE_SIZE;
    VK_CHECK(vkCreateBufferView(ctx_.device(), &vci, nullptr, &view));
    w.pBufferInfo = nullptr;
    w.pTexelBufferView = &view;
  }
  vkUpdateDescriptorSets(ctx_.device(), 1, &w, 0, nullptr);
  if (view != VK_NULL_HANDLE) {
    // The descriptor no longer refers to the binding's previous view: replace it.
    bool replaced = false;
    for (auto& [b, v] : views_) {
      if (b == binding) {
        vkDestroyBufferView(ctx_.device(), v, nullptr);
        v = view;
        replaced = true;
      }
    }
    if (!replaced) views_.emplace_back(binding, view);
  }
}

void Kernel::dispatch(VkCommandBuffer cmd, uint32_t x, uint32_t y, uint32_t z,
                      const void* pushConstants) {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_, 0, nullptr);
  if (pushConstantBytes_) {
    CURTAIN_CHECK(pushConstants != nullptr);
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes_, pushConstants);
  }
  vkCmdDispatch(cmd, x, y, z);
}

void computeBarrier(VkCommandBuffer cmd) {
  VkMemoryBarrier mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  mb.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  mb.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                     VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
                           VK_PIPELINE_STAGE_HOST_BIT,
                       0, 1, &mb, 0, nullptr, 0, nullptr);
}

}  // namespace curtain::vk
