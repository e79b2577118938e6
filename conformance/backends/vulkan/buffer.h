// A buffer that grows and is reused between runs, mapped for its whole life unless only the
// device uses it: the compute kernels' storage buffers and the graphics path's input and
// readback. Internal to conformance/backends.
#pragma once
#include <vulkan/vulkan.h>

#include <string_view>

#include "conformance/backends/vulkan/context.h"
#include "conformance/backends/vulkan/vk_core.h"

namespace brdfgen::backends::vk {

enum class BufferUse {
  Upload,         // host writes, a shader reads (storage buffer)
  Readback,       // a kernel writes, host reads: cached memory makes the memcpy out fast
  Scratch,        // kernel only (timing output): device-local, never mapped
  ImageReadback,  // images are copied in, host reads (cached); not bound to a shader
};

// Mapped for its whole life, so a run is a memcpy rather than map/unmap, and grown (never
// shrunk) so repeated runs reuse it.
class Buffer {
 public:
  explicit Buffer(BufferUse use) : use_(use) {}

  // Makes room for `bytes`. Returns true when the VkBuffer changed, i.e. descriptors
  // pointing at the old one must be rewritten. Only call while the device is idle.
  bool reserve(const Context& ctx, VkDeviceSize bytes, std::string_view label);

  VkBuffer get() const { return buffer_.get(); }
  void* data() const { return mapped_; }

 private:
  BufferUse use_;
  UniqueMemory memory_;  // freeing it unmaps it; declared first so it outlives the buffer
  UniqueBuffer buffer_;
  void* mapped_ = nullptr;
  VkDeviceSize size_ = 0;
};

}  // namespace brdfgen::backends::vk
