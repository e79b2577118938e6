#include "conformance/backends/vulkan/render_pass.h"

#include <vector>

// Vulkan structs are filled with designated initializers, which value-initialise every
// field they do not name; GCC 12 still flags each omitted field under -Wextra.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace brdfgen::backends::vk {

UniqueRenderPass makeReadbackRenderPass(VkDevice device, VkFormat format, uint32_t targets, std::string_view label) {
  const std::vector<VkAttachmentDescription> attachments(
      targets, VkAttachmentDescription{.format = format,
                                       .samples = VK_SAMPLE_COUNT_1_BIT,
                                       .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                       .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                       .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                       .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                       .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
                                       .finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL});
  std::vector<VkAttachmentReference> refs(targets);
  for (uint32_t t = 0; t < targets; ++t) refs[t] = {t, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  const VkSubpassDescription subpass{.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS,
                                     .colorAttachmentCount = targets,
                                     .pColorAttachments = refs.data()};
  const VkSubpassDependency after{.srcSubpass = 0,
                                  .dstSubpass = VK_SUBPASS_EXTERNAL,
                                  .srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                  .dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT,
                                  .srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                                  .dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT};
  return make<UniqueRenderPass>(device, vkCreateRenderPass,
                                VkRenderPassCreateInfo{.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO,
                                                       .attachmentCount = targets,
                                                       .pAttachments = attachments.data(),
                                                       .subpassCount = 1,
                                                       .pSubpasses = &subpass,
                                                       .dependencyCount = 1,
                                                       .pDependencies = &after},
                                "vkCreateRenderPass", label);
}

UniqueFramebuffer makeFramebuffer(VkDevice device, VkRenderPass renderPass, std::span<const VkImageView> views,
                                  uint32_t width, uint32_t height, std::string_view label) {
  return make<UniqueFramebuffer>(device, vkCreateFramebuffer,
                                 VkFramebufferCreateInfo{.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO,
                                                         .renderPass = renderPass,
                                                         .attachmentCount = static_cast<uint32_t>(views.size()),
                                                         .pAttachments = views.data(),
                                                         .width = width,
                                                         .height = height,
                                                         .layers = 1},
                                 "vkCreateFramebuffer", label);
}

}  // namespace brdfgen::backends::vk
