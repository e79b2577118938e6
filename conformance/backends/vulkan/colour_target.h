// An offscreen colour target of the graphics path: a 2D image in device-local memory and its
// view, drawn into by a render pass (render_pass.h) and copied to a buffer from
// TRANSFER_SRC_OPTIMAL. Internal to conformance/backends.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string_view>

#include "conformance/backends/vulkan/context.h"
#include "conformance/backends/vulkan/vk_core.h"

namespace brdfgen::backends::vk {

// Declaration order is destruction order in reverse: the view, the image, its memory.
struct ColourTarget {
  UniqueMemory memory;
  UniqueImage image;
  UniqueImageView view;
};

// width x height pixels of `format`, optimal tiling, usable as a colour attachment and a
// copy source; `label` names the program in an error.
ColourTarget makeColourTarget(const Context& ctx, VkFormat format, uint32_t width, uint32_t height,
                              std::string_view label);

}  // namespace brdfgen::backends::vk
