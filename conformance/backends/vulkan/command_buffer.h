// One primary command buffer with its pool and fence, re-recorded for each run and
// submitted once: begin, record, submitAndWait (the watchdog's wait). Internal to
// conformance/backends.
#pragma once
#include <vulkan/vulkan.h>

#include <string>

#include "conformance/backends/vulkan/context.h"
#include "conformance/backends/vulkan/vk_core.h"

namespace brdfgen::backends::vk {

class CommandBuffer {
 public:
  // `ctx` must outlive this; `label` names the kernel or program in an error.
  CommandBuffer(Context& ctx, std::string label);

  // Resets the pool and begins recording, for one submit.
  VkCommandBuffer begin();
  VkCommandBuffer get() const { return commands_; }

  // Ends recording, submits on the context's queue (held under its mutex) and waits with
  // the watchdog (vk_core.h); fails at once on an abandoned device.
  void submitAndWait();

  // Waits, at most deviceTimeout() seconds, for a submit whose wait threw without abandoning
  // the device, so that what it uses may be destroyed. Never throws.
  void waitIfPending() noexcept;

 private:
  Context& ctx_;
  std::string label_;
  UniqueCommandPool pool_;  // frees the command buffer
  VkCommandBuffer commands_ = VK_NULL_HANDLE;
  UniqueFence fence_;
  bool pending_ = false;  // submitted, not yet waited for
};

}  // namespace brdfgen::backends::vk
