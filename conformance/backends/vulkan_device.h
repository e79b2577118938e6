// Internal to conformance/backends: the handles of a device opened by openVulkan, for the
// graphics path (vulkan_graphics.cpp), which shares the compute backend's instance, device,
// queue, pipeline cache and memory-type choice instead of opening its own.
#pragma once
#include <vulkan/vulkan.h>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

#include "conformance/backends/backend.h"

namespace brdfgen::backends {

struct VulkanDeviceView {
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;
  VkQueueFlags queueFlags = 0;       // of the one queue family the device was opened with
  std::mutex* queueMutex = nullptr;  // held around vkQueueSubmit
  VkPipelineCache cache = VK_NULL_HANDLE;
  std::atomic<bool>* cacheDirty = nullptr;  // set after creating a pipeline: saved on close
  const VkPhysicalDeviceProperties* props = nullptr;
  const DeviceInfo* info = nullptr;
  // A memory type among `allowed` with every `need` flag, preferring `prefer` too.
  std::function<uint32_t(uint32_t allowed, VkMemoryPropertyFlags need, VkMemoryPropertyFlags prefer)> findMemoryType;
  std::shared_ptr<const void> keepAlive;  // keeps the device alive while a program uses it
};

// The view of a backend openVulkan returned; nullopt for any other backend.
std::optional<VulkanDeviceView> vulkanDeviceOf(Backend& backend);

}  // namespace brdfgen::backends
