#include "conformance/backends/vulkan/context.h"

#include <fmt/format.h>

#include <optional>
#include <stdexcept>

#include "conformance/backends/vulkan/pipeline_cache_file.h"
#include "model/error.h"

// Vulkan structs are filled with designated initializers, which value-initialise every
// field they do not name; GCC 12 still flags each omitted field under -Wextra.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace brdfgen::backends::vk {

VkDevice createDevice(const Probe& p, uint32_t family) {
  const float priority = 1.0f;
  const VkDeviceQueueCreateInfo queue{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                      .queueFamilyIndex = family,
                                      .queueCount = 1,
                                      .pQueuePriorities = &priority};
  // Kernels may compute in fp16 and use 16-bit types; enable what the device has.
  VkPhysicalDeviceShaderFloat16Int8Features f16{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES,
                                                .shaderFloat16 = p.info.shaderFloat16};
  VkPhysicalDevice16BitStorageFeatures s16{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_16BIT_STORAGE_FEATURES,
                                           .pNext = p.float16Chainable ? &f16 : nullptr,
                                           .storageBuffer16BitAccess = p.storage16};
  VkPhysicalDeviceFeatures2 features{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &s16};
  features.features.shaderInt16 = p.int16;
  // Out-of-bounds buffer accesses of a kernel (e.g. an include that indexes past an array
  // bound into a buffer) stay inside the buffer or read zero instead of being undefined
  // (docs/backends.md says what this does not cover).
  features.features.robustBufferAccess = p.robustBufferAccess;
  std::vector<const char*> extensions;
  if (p.float16Extension) extensions.push_back(VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME);
  const VkDeviceCreateInfo info{.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
                                .pNext = &features,
                                .queueCreateInfoCount = 1,
                                .pQueueCreateInfos = &queue,
                                .enabledExtensionCount = static_cast<uint32_t>(extensions.size()),
                                .ppEnabledExtensionNames = extensions.data()};
  VkDevice device = VK_NULL_HANDLE;
  check(vkCreateDevice(p.handle, &info, nullptr, &device), "vkCreateDevice");
  return device;
}

uint32_t pickQueueFamily(const Probe& p, uint32_t* timestampBits, VkQueueFlags* queueFlags) {
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(p.handle, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(p.handle, &n, families.data());
  std::optional<uint32_t> best;
  for (uint32_t i = 0; i < n; ++i) {
    if (!(families[i].queueFlags & VK_QUEUE_COMPUTE_BIT)) continue;
    if (!best || (families[*best].timestampValidBits == 0 && families[i].timestampValidBits > 0)) best = i;
  }
  if (!best)
    throw UserError(
        fmt::format("device '{}' has no compute queue; pick another one (`brdfgen devices` lists them)", p.info.name));
  *timestampBits = families[*best].timestampValidBits;
  *queueFlags = families[*best].queueFlags;
  return *best;
}

Context::Context(Instance instance_, Probe probe_)
    : instance(std::move(instance_)),
      probe(std::move(probe_)),
      queueFamily(pickQueueFamily(probe, &timestampBits, &queueFlags)),
      device(createDevice(probe, queueFamily)) {
  VkDevice dev = device.get();
  vkGetDeviceQueue(dev, queueFamily, 0, &queue);
  vkGetPhysicalDeviceMemoryProperties(probe.handle, &memory);

  VkDescriptorSetLayoutBinding bindings[2];
  for (uint32_t b = 0; b < 2; ++b)
    bindings[b] = {.binding = b,
                   .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                   .descriptorCount = 1,
                   .stageFlags = VK_SHADER_STAGE_COMPUTE_BIT};
  setLayout = make<UniqueSetLayout>(
      dev, vkCreateDescriptorSetLayout,
      VkDescriptorSetLayoutCreateInfo{
          .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO, .bindingCount = 2, .pBindings = bindings},
      "vkCreateDescriptorSetLayout");
  const VkPushConstantRange push{.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT, .size = sizeof(PushConstants)};
  const VkDescriptorSetLayout set = setLayout.get();
  layout = make<UniquePipelineLayout>(dev, vkCreatePipelineLayout,
                                      VkPipelineLayoutCreateInfo{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                                                 .setLayoutCount = 1,
                                                                 .pSetLayouts = &set,
                                                                 .pushConstantRangeCount = 1,
                                                                 .pPushConstantRanges = &push},
                                      "vkCreatePipelineLayout");

  cachePaths = cacheFiles(probe.props);
  const std::optional<std::string> dir = cacheDir();
  const bool explicitDir = dir && !dir->empty();  // say why a file there is ignored
  const std::vector<char> data = readCache(cachePaths, probe.props, explicitDir);
  VkPipelineCacheCreateInfo info{.sType = VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO,
                                 .initialDataSize = data.size(),
                                 .pInitialData = data.data()};
  // The cache is an optimisation: start empty, or go without, rather than fail.
  VkPipelineCache handle = VK_NULL_HANDLE;
  if (vkCreatePipelineCache(dev, &info, nullptr, &handle) != VK_SUCCESS) {
    info.initialDataSize = 0;
    info.pInitialData = nullptr;
    if (vkCreatePipelineCache(dev, &info, nullptr, &handle) != VK_SUCCESS) handle = VK_NULL_HANDLE;
  }
  cache = UniquePipelineCache(dev, handle);
}

void Context::saveCache(const void* writer) noexcept {
  if (!cacheDirty || cachePaths.empty() || cache.get() == VK_NULL_HANDLE || abandoned()) return;
  try {
    size_t size = 0;
    if (vkGetPipelineCacheData(device.get(), cache.get(), &size, nullptr) != VK_SUCCESS) return;
    std::vector<char> data(size);
    if (vkGetPipelineCacheData(device.get(), cache.get(), &size, data.data()) != VK_SUCCESS) return;
    data.resize(size);
    for (const std::filesystem::path& file : cachePaths)
      if (writeAtomically(file, data, writer)) return;
  } catch (...) {}
}

uint32_t Context::findMemoryType(uint32_t allowed, VkMemoryPropertyFlags need, VkMemoryPropertyFlags prefer) const {
  for (VkMemoryPropertyFlags want : {need | prefer, need})
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
      if ((allowed & (1u << i)) && (memory.memoryTypes[i].propertyFlags & want) == want) return i;
  throw std::runtime_error(
      fmt::format("device '{}' has no suitable memory type for a storage buffer", probe.info.name));
}

}  // namespace brdfgen::backends::vk
