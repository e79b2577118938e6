// Physical devices: what brdfgen learns about one before opening it (name, driver, 16-bit
// features, robustBufferAccess), and the choice of one by `--device`. Internal to
// conformance/backends.
#pragma once
#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "conformance/backends/backend.h"
#include "conformance/backends/vulkan/vk_core.h"

namespace brdfgen::backends::vk {

// What we learn about a physical device before opening it, and how to enable its
// 16-bit features (core structures on 1.2, an extension on 1.1).
struct Probe {
  VkPhysicalDevice handle = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties props{};
  DeviceInfo info;
  uint32_t version = 0;  // the API version we may use: min(instance, device)
  bool lavapipe = false;
  bool float16Chainable = false;  // VkPhysicalDeviceShaderFloat16Int8Features is usable
  bool float16Extension = false;  // ...once VK_KHR_shader_float16_int8 is enabled
  bool storage16 = false;
  bool int16 = false;
  bool robustBufferAccess = false;  // enabled when the device has it
};

Probe probe(const Instance& instance, VkPhysicalDevice device, uint32_t index);
std::vector<Probe> probeAll(const Instance& instance);

// selector: "" picks lavapipe when present, else device 0; all digits picks that index;
// anything else the first device whose name or driver name contains it, ignoring case.
// Throws UserError naming `brdfgen devices` when nothing matches.
const Probe& select(const std::vector<Probe>& devices, const std::string& selector);

}  // namespace brdfgen::backends::vk
