#include "conformance/backends/vulkan/buffer.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "model/error.h"

// Vulkan structs are filled with designated initializers, which value-initialise every
// field they do not name; GCC 12 still flags each omitted field under -Wextra.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace brdfgen::backends::vk {

bool Buffer::reserve(const Context& ctx, VkDeviceSize bytes, std::string_view label) {
  bytes = std::max<VkDeviceSize>(bytes, 256);  // Vulkan has no empty buffers
  if (bytes <= size_) return false;
  // A storage buffer is bound whole (VK_WHOLE_SIZE), so it is no larger than a binding may be;
  // an image's readback is never bound.
  const bool storage = use_ != BufferUse::ImageReadback;
  const VkDeviceSize limit = storage ? ctx.limits().maxStorageBufferRange : std::numeric_limits<VkDeviceSize>::max();
  if (bytes > limit)
    throw UserError(
        fmt::format("kernel '{}' needs a {}-byte buffer but device '{}' binds at most {}; run fewer "
                    "invocations per call",
                    label, bytes, ctx.probe.info.name, limit));
  // Geometric growth: a sweep over rising sizes reallocates only a few times.
  const VkDeviceSize size = std::max(bytes, std::min(size_ * 2, limit));
  buffer_.reset();  // free first: the old buffer is idle and may be large
  memory_.reset();
  mapped_ = nullptr;
  size_ = 0;

  VkDevice dev = ctx.device.get();
  const VkBufferUsageFlags usage = storage ? VK_BUFFER_USAGE_STORAGE_BUFFER_BIT : VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  buffer_ = make<UniqueBuffer>(dev, vkCreateBuffer,
                               VkBufferCreateInfo{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                                                  .size = size,
                                                  .usage = usage,
                                                  .sharingMode = VK_SHARING_MODE_EXCLUSIVE},
                               "vkCreateBuffer", label);
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(dev, buffer_.get(), &req);
  VkMemoryPropertyFlags need = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  VkMemoryPropertyFlags prefer = 0;
  if (use_ == BufferUse::Readback || use_ == BufferUse::ImageReadback) prefer = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
  if (use_ == BufferUse::Scratch) {
    need = 0;
    prefer = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  }
  const uint32_t type = ctx.findMemoryType(req.memoryTypeBits, need, prefer);
  memory_ = make<UniqueMemory>(
      dev, vkAllocateMemory,
      VkMemoryAllocateInfo{
          .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, .allocationSize = req.size, .memoryTypeIndex = type},
      "vkAllocateMemory", label);
  check(vkBindBufferMemory(dev, buffer_.get(), memory_.get(), 0), "vkBindBufferMemory", label);
  if (use_ != BufferUse::Scratch)
    check(vkMapMemory(dev, memory_.get(), 0, VK_WHOLE_SIZE, 0, &mapped_), "vkMapMemory", label);
  size_ = size;
  return true;
}

}  // namespace brdfgen::backends::vk
