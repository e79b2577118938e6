#include "conformance/backends/vulkan/colour_target.h"

// Vulkan structs are filled with designated initializers, which value-initialise every
// field they do not name; GCC 12 still flags each omitted field under -Wextra.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace brdfgen::backends::vk {

ColourTarget makeColourTarget(const Context& ctx, VkFormat format, uint32_t width, uint32_t height,
                              std::string_view label) {
  VkDevice dev = ctx.device.get();
  ColourTarget t;
  t.image = make<UniqueImage>(
      dev, vkCreateImage,
      VkImageCreateInfo{.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
                        .imageType = VK_IMAGE_TYPE_2D,
                        .format = format,
                        .extent = {width, height, 1},
                        .mipLevels = 1,
                        .arrayLayers = 1,
                        .samples = VK_SAMPLE_COUNT_1_BIT,
                        .tiling = VK_IMAGE_TILING_OPTIMAL,
                        .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                        .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
                        .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED},
      "vkCreateImage", label);
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(dev, t.image.get(), &req);
  t.memory = make<UniqueMemory>(dev, vkAllocateMemory,
                                VkMemoryAllocateInfo{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                                                     .allocationSize = req.size,
                                                     .memoryTypeIndex = ctx.findMemoryType(
                                                         req.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)},
                                "vkAllocateMemory", label);
  check(vkBindImageMemory(dev, t.image.get(), t.memory.get(), 0), "vkBindImageMemory", label);
  t.view = make<UniqueImageView>(dev, vkCreateImageView,
                                 VkImageViewCreateInfo{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                                                       .image = t.image.get(),
                                                       .viewType = VK_IMAGE_VIEW_TYPE_2D,
                                                       .format = format,
                                                       .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}},
                                 "vkCreateImageView", label);
  return t;
}

}  // namespace brdfgen::backends::vk
