// A VkBuffer with its own memory. Device-local buffers are filled and read through a staging
// copy when their memory cannot be mapped (discrete GPUs); on lavapipe every buffer is mappable.
#pragma once

#include <vulkan/vulkan.h>

#include <cstring>
#include <vector>

#include "context.h"

namespace curtain::vk {

enum class MemoryKind { DeviceLocal, HostVisible };

class Buffer {
 public:
  Buffer() = default;
  // Fails only when the device cannot allocate (out of memory): a user-visible condition.
  static Result<Buffer> create(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                               MemoryKind kind, const char* what);
  ~Buffer();
  Buffer(Buffer&& o) noexcept { *this = std::move(o); }
  Buffer& operator=(Buffer&& o) noexcept;

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  bool valid() const { return buffer_ != VK_NULL_HANDLE; }

  void upload(const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
  void download(void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
  void fillZero();

  template <typename T>
  void uploadVector(const std::vector<T>& v) { upload(v.data(), v.size() * sizeof(T)); }
  template <typename T>
  std::vector<T> downloadVector(size_t count) {
    std::vector<T> v(count);
    download(v.data(), count * sizeof(T));
    return v;
  }

 private:
  Context* ctx_ = nullptr;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

}  // namespace curtain::vk
