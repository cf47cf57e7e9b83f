#include "kernel.h"

#include <algorithm>

#include "check.h"
#include "core/fnv1a.h"
#include "spirv_specialise.h"

namespace curtain::vk {

namespace {

// The cache key of a compiled kernel: everything that decides its code.
uint64_t kernelKey(const std::string& name, std::span<const uint32_t> spirv,
                   const std::vector<uint32_t>& specialization, Specialisation where) {
  Fnv1a64 h;
  h.bytes(name.data(), name.size());
  h.pod(uint64_t(spirv.size()));
  h.bytes(spirv.data(), spirv.size_bytes());
  h.pod(uint64_t(specialization.size()));
  for (uint32_t v : specialization) h.pod(v);
  h.pod(uint32_t(where));
  return h.value();
}

// The module (specialised on the host unless `where` says otherwise), the set and pipeline
// layouts as the reflected interface declares them, and the pipeline.
Context::CompiledKernel compile(Context& ctx, const std::string& name,
                                const KernelInterface& interface,
                                const std::vector<VkDescriptorSetLayoutBinding>& lb,
                                std::span<const uint32_t> spirv,
                                const std::vector<uint32_t>& specialization,
                                Specialisation where) {
  VkDevice dev = ctx.device();
  Context::CompiledKernel k;
  // The interface stays the one the GLSL declares: a binding that the specialised code no longer
  // reads is still in the set layout and must still be bound.
  std::vector<uint32_t> specialised;
  if (where == Specialisation::OnHost && !specialization.empty()) {
    Result<std::vector<uint32_t>> s = specialiseSpirv(name, spirv, specialization);
    if (!s.ok()) checkFailed(__FILE__, __LINE__, s.error().message);
    specialised = std::move(s.value());
    spirv = specialised;
  }
  VkShaderModuleCreateInfo smci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  smci.codeSize = spirv.size() * sizeof(uint32_t);
  smci.pCode = spirv.data();
  VK_CHECK(vkCreateShaderModule(dev, &smci, nullptr, &k.module));

  VkDescriptorSetLayoutCreateInfo dslci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  dslci.bindingCount = uint32_t(lb.size());
  dslci.pBindings = lb.data();
  VK_CHECK(vkCreateDescriptorSetLayout(dev, &dslci, nullptr, &k.setLayout));

  const uint32_t pushBytes = interface.pushConstantBytes;
  CURTAIN_CHECK_LE(pushBytes, ctx.properties().limits.maxPushConstantsSize);
  VkPushConstantRange pcr{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushBytes};
  VkPipelineLayoutCreateInfo plci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  plci.setLayoutCount = 1;
  plci.pSetLayouts = &k.setLayout;
  plci.pushConstantRangeCount = pushBytes ? 1 : 0;
  plci.pPushConstantRanges = &pcr;
  VK_CHECK(vkCreatePipelineLayout(dev, &plci, nullptr, &k.layout));

  std::vector<VkSpecializationMapEntry> entries;
  for (uint32_t i = 0; i < specialization.size(); ++i) {
    entries.push_back({i, i * uint32_t(sizeof(uint32_t)), sizeof(uint32_t)});
  }
  VkSpecializationInfo si{uint32_t(entries.size()), entries.data(),
                          specialization.size() * sizeof(uint32_t), specialization.data()};
  VkComputePipelineCreateInfo cpci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  cpci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  cpci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  cpci.stage.module = k.module;
  cpci.stage.pName = "main";
  cpci.stage.pSpecializationInfo = entries.empty() ? nullptr : &si;
  cpci.layout = k.layout;
  VK_CHECK(vkCreateComputePipelines(dev, ctx.pipelineCache(), 1, &cpci, nullptr, &k.pipeline));
  return k;
}

}  // namespace

Kernel::Kernel(Context& ctx, std::string name, std::span<const uint32_t> spirv,
               std::vector<uint32_t> specialization, Specialisation where)
    : ctx_(ctx), name_(std::move(name)) {
  CURTAIN_CHECK(!spirv.empty());
  // The embedded kernels are validated at build time; a module this cannot read is a bug.
  Result<KernelInterface> reflected = reflectKernel(name_, spirv);
  if (!reflected.ok()) checkFailed(__FILE__, __LINE__, reflected.error().message);
  interface_ = std::move(reflected.value());
  bound_.assign(interface_.bindings.size(), false);
  VkDevice dev = ctx.device();
  std::vector<VkDescriptorSetLayoutBinding> lb;
  std::vector<VkDescriptorPoolSize> sizes;
  for (const ReflectedBinding& b : interface_.bindings) {
    lb.push_back({b.binding, b.type, b.count, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    auto it = std::find_if(sizes.begin(), sizes.end(),
                           [&](const VkDescriptorPoolSize& p) { return p.type == b.type; });
    if (it == sizes.end()) {
      sizes.push_back({b.type, b.count});
    } else {
      it->descriptorCount += b.count;
    }
  }
  const uint64_t key = kernelKey(name_, spirv, specialization, where);
  auto cached = ctx.compiledKernels().find(key);
  if (cached == ctx.compiledKernels().end()) {
    cached = ctx.compiledKernels()
                 .emplace(key, compile(ctx, name_, interface_, lb, spirv, specialization, where))
                 .first;
  }
  module_ = cached->second.module;
  setLayout_ = cached->second.setLayout;
  layout_ = cached->second.layout;
  pipeline_ = cached->second.pipeline;

  if (!sizes.empty()) {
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
}

Kernel::~Kernel() {
  VkDevice dev = ctx_.device();
  for (auto& [binding, view] : views_) vkDestroyBufferView(dev, view, nullptr);
  if (pool_) vkDestroyDescriptorPool(dev, pool_, nullptr);
  // The module, layouts and pipeline belong to the context's cache.
}

size_t Kernel::slot(uint32_t binding) const {
  for (size_t i = 0; i < interface_.bindings.size(); ++i) {
    if (interface_.bindings[i].binding == binding) return i;
  }
  checkFailed(__FILE__, __LINE__,
              "kernel " + name_ + " declares no binding " + std::to_string(binding));
}

void Kernel::write(uint32_t binding, VkDescriptorType type, const VkDescriptorBufferInfo* info,
                   const VkBufferView* view) {
  const size_t i = slot(binding);
  const ReflectedBinding& b = interface_.bindings[i];
  if (b.type != type || b.count != 1) {
    checkFailed(__FILE__, __LINE__,
                "kernel " + name_ + ": binding " + std::to_string(binding) + " ('" + b.name +
                    "') is a " + descriptorTypeName(b.type) + ", bound as a " +
                    descriptorTypeName(type));
  }
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set_;
  w.dstBinding = binding;
  w.descriptorCount = 1;
  w.descriptorType = type;
  w.pBufferInfo = info;
  w.pTexelBufferView = view;
  vkUpdateDescriptorSets(ctx_.device(), 1, &w, 0, nullptr);
  bound_[i] = true;
}

void Kernel::bind(uint32_t binding, const Buffer& buffer) {
  const bool uniform = interface_.bindings[slot(binding)].type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  const VkDescriptorBufferInfo info{buffer.handle(), 0, VK_WHOLE_SIZE};
  write(binding, uniform ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
        &info, nullptr);
}

void Kernel::bindTexels(uint32_t binding, const Buffer& buffer, VkFormat format) {
  CURTAIN_CHECK(format != VK_FORMAT_UNDEFINED);
  VkBufferViewCreateInfo vci{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  vci.buffer = buffer.handle();
  vci.format = format;
  vci.offset = 0;
  vci.range = VK_WHOLE_SIZE;
  VkBufferView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBufferView(ctx_.device(), &vci, nullptr, &view));
  write(binding, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, nullptr, &view);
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

void Kernel::dispatch(VkCommandBuffer cmd, uint32_t x, uint32_t y, uint32_t z) {
  record(cmd, x, y, z, nullptr, 0);
}

void Kernel::record(VkCommandBuffer cmd, uint32_t x, uint32_t y, uint32_t z, const void* push,
                    uint32_t pushBytes) {
  if (pushBytes != interface_.pushConstantBytes) {
    checkFailed(__FILE__, __LINE__,
                "kernel " + name_ + ": dispatched with " + std::to_string(pushBytes) +
                    " bytes of push constants, its shader's block has " +
                    std::to_string(interface_.pushConstantBytes));
  }
  for (size_t i = 0; i < interface_.bindings.size(); ++i) {
    if (!bound_[i]) {
      const ReflectedBinding& b = interface_.bindings[i];
      checkFailed(__FILE__, __LINE__,
                  "kernel " + name_ + ": binding " + std::to_string(b.binding) + " ('" + b.name +
                      "') dispatched unbound");
    }
  }
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  if (set_) {
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_, 0, nullptr);
  }
  if (pushBytes) {
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, pushBytes, push);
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
