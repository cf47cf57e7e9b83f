#include "buffer.h"

#include <utility>

#include "check.h"

namespace curtain::vk {

Result<Buffer> Buffer::create(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                              MemoryKind kind, const char* what) {
  Buffer b;
  b.ctx_ = &ctx;
  b.size_ = size < 16 ? 16 : size;  // zero-sized buffers are invalid; empty arrays get 16 bytes
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = b.size_;
  // lavapipe generates a kernel's machine code anew for every combination of its texel buffers'
  // "power-of-two size" flags (llvmpipe keys the code on each sampler view's static state), so
  // scenes whose buffers differ only in that each paid the full variant's code generation (about
  // 25 s). A texel buffer is never allocated at a power-of-two size; size() stays the one asked.
  // Only below 64 MiB: a whole-buffer view of a larger one could be pushed past
  // maxTexelBufferElements (2^27 on lavapipe) by the padding. Never a storage buffer: kernels
  // read a storage buffer's length() (a placeholder's 0 records must stay 0).
  const bool texelOnly = (usage & VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT) &&
                         !(usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  if (texelOnly && bci.size < (VkDeviceSize(1) << 26)) {
    while ((bci.size & (bci.size - 1)) == 0) bci.size += 16;
  }
  bci.usage = usage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VK_CHECK(vkCreateBuffer(ctx.device(), &bci, nullptr, &b.buffer_));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(ctx.device(), b.buffer_, &req);
  uint32_t type = kind == MemoryKind::DeviceLocal
                      ? ctx.findMemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0)
                      : ctx.findMemoryType(req.memoryTypeBits,
                                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                               VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                                           VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
  if (type == UINT32_MAX) return Error{std::string("Vulkan: no memory type for ") + what};
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = type;
  VkResult r = vkAllocateMemory(ctx.device(), &ai, nullptr, &b.memory_);
  if (r != VK_SUCCESS) {
    return Error{std::string("Vulkan: cannot allocate ") + std::to_string(req.size) +
                 " bytes for " + what + " (" + resultName(r) + ")"};
  }
  VK_CHECK(vkBindBufferMemory(ctx.device(), b.buffer_, b.memory_, 0));
  VkMemoryPropertyFlags flags = 0;
  {
    VkPhysicalDeviceMemoryProperties mp;
    vkGetPhysicalDeviceMemoryProperties(ctx.physicalDevice(), &mp);
    flags = mp.memoryTypes[type].propertyFlags;
  }
  if ((flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) && (flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT)) {
    VK_CHECK(vkMapMemory(ctx.device(), b.memory_, 0, VK_WHOLE_SIZE, 0, &b.mapped_));
  }
  return b;
}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
  std::swap(ctx_, o.ctx_);
  std::swap(buffer_, o.buffer_);
  std::swap(memory_, o.memory_);
  std::swap(size_, o.size_);
  std::swap(mapped_, o.mapped_);
  return *this;
}

Buffer::~Buffer() {
  if (!ctx_) return;
  if (buffer_) vkDestroyBuffer(ctx_->device(), buffer_, nullptr);
  if (memory_) vkFreeMemory(ctx_->device(), memory_, nullptr);
}

void Buffer::upload(const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
  if (bytes == 0) return;
  CURTAIN_CHECK_LE(offset + bytes, size_);
  if (mapped_) {
    std::memcpy(static_cast<char*>(mapped_) + offset, data, bytes);
    return;
  }
  Result<Buffer> staging = create(*ctx_, bytes, 0, MemoryKind::HostVisible, "staging upload");
  CURTAIN_CHECK(staging.ok());
  std::memcpy(staging->mapped_, data, bytes);
  ctx_->submitAndWait([&](VkCommandBuffer cmd) {
    VkBufferCopy region{0, offset, bytes};
    vkCmdCopyBuffer(cmd, staging->buffer_, buffer_, 1, &region);
  });
}

void Buffer::download(void* data, VkDeviceSize bytes, VkDeviceSize offset) {
  if (bytes == 0) return;
  CURTAIN_CHECK_LE(offset + bytes, size_);
  if (mapped_) {
    std::memcpy(data, static_cast<const char*>(mapped_) + offset, bytes);
    return;
  }
  Result<Buffer> staging = create(*ctx_, bytes, 0, MemoryKind::HostVisible, "staging download");
  CURTAIN_CHECK(staging.ok());
  ctx_->submitAndWait([&](VkCommandBuffer cmd) {
    VkBufferCopy region{offset, 0, bytes};
    vkCmdCopyBuffer(cmd, buffer_, staging->buffer_, 1, &region);
  });
  std::memcpy(data, staging->mapped_, bytes);
}

void Buffer::fillZero() {
  if (mapped_) {
    std::memset(mapped_, 0, size_);
    return;
  }
  ctx_->submitAndWait([&](VkCommandBuffer cmd) { vkCmdFillBuffer(cmd, buffer_, 0, VK_WHOLE_SIZE, 0); });
}

}  // namespace curtain::vk
