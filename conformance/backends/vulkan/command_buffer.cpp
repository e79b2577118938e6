#include "conformance/backends/vulkan/command_buffer.h"

#include <mutex>
#include <utility>

#include "conformance/backends/backend.h"

// Vulkan structs are filled with designated initializers, which value-initialise every
// field they do not name; GCC 12 still flags each omitted field under -Wextra.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace brdfgen::backends::vk {

CommandBuffer::CommandBuffer(Context& ctx, std::string label) : ctx_(ctx), label_(std::move(label)) {
  VkDevice dev = ctx_.device.get();
  pool_ = make<UniqueCommandPool>(dev, vkCreateCommandPool,
                                  VkCommandPoolCreateInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                                          .flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
                                                          .queueFamilyIndex = ctx_.queueFamily},
                                  "vkCreateCommandPool", label_);
  const VkCommandBufferAllocateInfo info{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                         .commandPool = pool_.get(),
                                         .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                         .commandBufferCount = 1};
  check(vkAllocateCommandBuffers(dev, &info, &commands_), "vkAllocateCommandBuffers", label_);
  fence_ = make<UniqueFence>(dev, vkCreateFence, VkFenceCreateInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO},
                             "vkCreateFence", label_);
}

VkCommandBuffer CommandBuffer::begin() {
  check(vkResetCommandPool(ctx_.device.get(), pool_.get(), 0), "vkResetCommandPool", label_);
  const VkCommandBufferBeginInfo info{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                      .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
  check(vkBeginCommandBuffer(commands_, &info), "vkBeginCommandBuffer", label_);
  return commands_;
}

void CommandBuffer::submitAndWait() {
  failIfAbandoned(ctx_.probe.info.name, label_);
  check(vkEndCommandBuffer(commands_), "vkEndCommandBuffer", label_);
  VkDevice dev = ctx_.device.get();
  const VkFence fence = fence_.get();
  check(vkResetFences(dev, 1, &fence), "vkResetFences", label_);
  const VkSubmitInfo submit{
      .sType = VK_STRUCTURE_TYPE_SUBMIT_INFO, .commandBufferCount = 1, .pCommandBuffers = &commands_};
  {
    std::lock_guard lock(ctx_.queueMutex);
    check(vkQueueSubmit(ctx_.queue, 1, &submit, fence), "vkQueueSubmit", label_);
  }
  pending_ = true;
  waitWithWatchdog(dev, fence, label_, ctx_.probe.info.name);
  pending_ = false;
}

void CommandBuffer::waitIfPending() noexcept {
  // An abandoned device destroys nothing, so it is not waited for.
  if (!pending_ || abandoned()) return;
  const VkFence fence = fence_.get();
  vkWaitForFences(ctx_.device.get(), 1, &fence, VK_TRUE, static_cast<uint64_t>(deviceTimeout() * 1e9));
}

}  // namespace brdfgen::backends::vk
