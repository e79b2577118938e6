// The graphics path's render pass and the framebuffers it draws into. Internal to
// conformance/backends.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <string_view>

#include "conformance/backends/vulkan/vk_core.h"

namespace brdfgen::backends::vk {

// One subpass writing `targets` colour attachments of `format`, cleared on load and stored;
// they end in TRANSFER_SRC_OPTIMAL, the pass's writes made visible to a transfer read, for
// a copy to a readback buffer after the pass. `label` names the program in an error.
UniqueRenderPass makeReadbackRenderPass(VkDevice device, VkFormat format, uint32_t targets, std::string_view label);

// `views` (one per attachment of `renderPass`) as a width x height framebuffer of one layer.
UniqueFramebuffer makeFramebuffer(VkDevice device, VkRenderPass renderPass, std::span<const VkImageView> views,
                                  uint32_t width, uint32_t height, std::string_view label);

}  // namespace brdfgen::backends::vk
