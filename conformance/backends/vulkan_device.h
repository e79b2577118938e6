// Internal to conformance/backends: the vk::Context (vulkan/context.h) of a device openVulkan
// opened, for the graphics path (vulkan_graphics.cpp), which shares the compute backend's
// instance, device, queue, pipeline cache and memory-type choice instead of opening its own.
#pragma once
#include <memory>

#include "conformance/backends/backend.h"
#include "conformance/backends/vulkan/context.h"

namespace brdfgen::backends {

// The context of a backend openVulkan returned (it keeps the device alive); nullptr for any
// other backend.
std::shared_ptr<vk::Context> vulkanContextOf(Backend& backend);

}  // namespace brdfgen::backends
