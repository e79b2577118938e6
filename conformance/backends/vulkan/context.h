// The opened device: what every program of one VkDevice shares (queue, descriptor-set and
// pipeline layout, pipeline cache, memory types), the graphics path's too (vulkan_device.h).
// Internal to conformance/backends.
#pragma once
#include <vulkan/vulkan.h>

#include <atomic>
#include <filesystem>
#include <mutex>
#include <vector>

#include "conformance/backends/kernel_abi.h"
#include "conformance/backends/vulkan/physical_device.h"
#include "conformance/backends/vulkan/vk_core.h"

namespace brdfgen::backends::vk {

using backends::PushConstants;

class DeviceHandle {
 public:
  explicit DeviceHandle(VkDevice device) : device_(device) {}
  DeviceHandle(const DeviceHandle&) = delete;
  DeviceHandle& operator=(const DeviceHandle&) = delete;
  ~DeviceHandle() {
    if (!abandoned()) vkDestroyDevice(device_, nullptr);
  }
  VkDevice get() const { return device_; }

 private:
  VkDevice device_;
};

// Opens the device with one queue of `family`, enabling the 16-bit features and
// robustBufferAccess where the device has them.
VkDevice createDevice(const Probe& p, uint32_t family);

// A compute queue family, preferring one that can write timestamps; throws UserError when
// the device has none. Its timestamp bits and flags go to the out-parameters.
uint32_t pickQueueFamily(const Probe& p, uint32_t* timestampBits, VkQueueFlags* queueFlags);

struct Context {
  Context(Instance instance_, Probe probe_);

  // Never throws: losing the cache only costs compile time on the next start.
  void saveCache(const void* writer) noexcept;

  uint32_t findMemoryType(uint32_t allowed, VkMemoryPropertyFlags need, VkMemoryPropertyFlags prefer) const;

  const VkPhysicalDeviceLimits& limits() const { return probe.props.limits; }

  // Declaration order is destruction order in reverse: children, device, instance.
  Instance instance;
  Probe probe;
  uint32_t timestampBits = 0;
  VkQueueFlags queueFlags = 0;  // of queueFamily: the graphics path needs VK_QUEUE_GRAPHICS_BIT
  uint32_t queueFamily;
  DeviceHandle device;
  VkQueue queue = VK_NULL_HANDLE;
  std::mutex queueMutex;  // vkQueueSubmit needs the queue externally synchronised
  VkPhysicalDeviceMemoryProperties memory{};
  UniqueSetLayout setLayout;
  UniquePipelineLayout layout;
  UniquePipelineCache cache;
  std::vector<std::filesystem::path> cachePaths;
  std::atomic<bool> cacheDirty{false};
};

}  // namespace brdfgen::backends::vk
