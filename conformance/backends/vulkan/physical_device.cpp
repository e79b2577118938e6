#include "conformance/backends/vulkan/physical_device.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstring>

#include "model/error.h"

// Vulkan structs are filled with designated initializers, which value-initialise every
// field they do not name; GCC 12 still flags each omitted field under -Wextra.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace brdfgen::backends::vk {
namespace {

bool hasExtension(VkPhysicalDevice device, const char* name) {
  uint32_t n = 0;
  if (vkEnumerateDeviceExtensionProperties(device, nullptr, &n, nullptr) != VK_SUCCESS) return false;
  std::vector<VkExtensionProperties> extensions(n);
  if (vkEnumerateDeviceExtensionProperties(device, nullptr, &n, extensions.data()) != VK_SUCCESS) return false;
  return std::any_of(extensions.begin(), extensions.begin() + n,
                     [&](const VkExtensionProperties& e) { return !std::strcmp(e.extensionName, name); });
}

const char* typeString(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual-gpu";
    default: return "other";
  }
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

Probe probe(const Instance& instance, VkPhysicalDevice device, uint32_t index) {
  Probe p;
  p.handle = device;
  vkGetPhysicalDeviceProperties(device, &p.props);
  p.version = std::min(instance.apiVersion(), p.props.apiVersion);
  p.info.backend = "vulkan";
  p.info.index = index;
  p.info.name = p.props.deviceName;
  p.info.type = typeString(p.props.deviceType);
  p.info.apiVersion = versionString(p.props.apiVersion);
  if (p.version < VK_API_VERSION_1_1) return p;  // openVulkan refuses it; list it anyway

  const bool core12 = p.version >= VK_API_VERSION_1_2;
  p.float16Extension = !core12 && hasExtension(device, VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME);
  p.float16Chainable = core12 || p.float16Extension;

  VkPhysicalDeviceDriverProperties driver{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props2{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  const bool hasDriver = core12 || hasExtension(device, VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME);
  if (hasDriver) props2.pNext = &driver;
  vkGetPhysicalDeviceProperties2(device, &props2);
  if (hasDriver) {
    p.info.driver = driver.driverName;
    p.info.driverInfo = driver.driverInfo;
  }

  VkPhysicalDeviceShaderFloat16Int8Features f16{.sType =
                                                    VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES};
  VkPhysicalDevice16BitStorageFeatures s16{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_16BIT_STORAGE_FEATURES,
                                           .pNext = p.float16Chainable ? &f16 : nullptr};
  VkPhysicalDeviceFeatures2 features{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &s16};
  vkGetPhysicalDeviceFeatures2(device, &features);
  p.info.shaderFloat16 = p.float16Chainable && f16.shaderFloat16;
  p.storage16 = s16.storageBuffer16BitAccess;
  p.int16 = features.features.shaderInt16;
  p.robustBufferAccess = features.features.robustBufferAccess;
  p.lavapipe =
      (hasDriver && driver.driverID == VK_DRIVER_ID_MESA_LLVMPIPE) || p.info.name.find("llvmpipe") != std::string::npos;
  return p;
}

std::vector<Probe> probeAll(const Instance& instance) {
  std::vector<Probe> probes;
  for (VkPhysicalDevice device : instance.physicalDevices())
    probes.push_back(probe(instance, device, static_cast<uint32_t>(probes.size())));
  return probes;
}

const Probe& select(const std::vector<Probe>& devices, const std::string& selector) {
  if (devices.empty())
    throw UserError(
        "no Vulkan device found; install mesa-vulkan-drivers (lavapipe) or your GPU's Vulkan "
        "driver");
  if (selector.empty()) {
    auto it = std::find_if(devices.begin(), devices.end(), [](const Probe& p) { return p.lavapipe; });
    return it != devices.end() ? *it : devices.front();
  }
  if (std::all_of(selector.begin(), selector.end(), [](unsigned char c) { return std::isdigit(c); })) {
    // Compare as text first so a huge number cannot overflow the conversion.
    if (selector.size() < 10 && std::stoul(selector) < devices.size()) return devices[std::stoul(selector)];
    throw UserError(fmt::format("no Vulkan device {} (there are {}); run `brdfgen devices` to list them", selector,
                                devices.size()));
  }
  const std::string needle = lower(selector);
  for (const Probe& p : devices)
    if (lower(p.info.name).find(needle) != std::string::npos || lower(p.info.driver).find(needle) != std::string::npos)
      return p;
  throw UserError(fmt::format("no Vulkan device matches '{}'; run `brdfgen devices` to list them", selector));
}

}  // namespace brdfgen::backends::vk
