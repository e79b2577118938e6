// Vulkan compute backend. A Context per opened device holds what every program shares
// (device, queue, pipeline layout, pipeline cache); each Program owns its pipeline,
// buffers, command buffer and fence, so programs share nothing at run time but the queue.
#include "conformance/backends/vulkan_backend.h"
#include "conformance/backends/vulkan_device.h"

#include <fmt/format.h>
#include <unistd.h>
#include <vulkan/vulkan.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "model/error.h"

// Vulkan structs are filled with designated initializers, which value-initialise every
// field they do not name (sType/pNext chains stay short and readable); GCC 12 still
// flags each omitted field under -Wextra.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace brdfgen::backends {
namespace {

namespace fs = std::filesystem;

// ---- Vulkan boilerplate --------------------------------------------------------------

std::string resultString(VkResult r) {
  switch (r) {
#define BRDFGEN_VK_RESULT(name) \
  case name:                    \
    return #name;
    BRDFGEN_VK_RESULT(VK_NOT_READY)
    BRDFGEN_VK_RESULT(VK_TIMEOUT)
    BRDFGEN_VK_RESULT(VK_INCOMPLETE)
    BRDFGEN_VK_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
    BRDFGEN_VK_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    BRDFGEN_VK_RESULT(VK_ERROR_INITIALIZATION_FAILED)
    BRDFGEN_VK_RESULT(VK_ERROR_DEVICE_LOST)
    BRDFGEN_VK_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
    BRDFGEN_VK_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
    BRDFGEN_VK_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
    BRDFGEN_VK_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
    BRDFGEN_VK_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
    BRDFGEN_VK_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
    BRDFGEN_VK_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
    BRDFGEN_VK_RESULT(VK_ERROR_INVALID_SHADER_NV)
    BRDFGEN_VK_RESULT(VK_ERROR_UNKNOWN)
#undef BRDFGEN_VK_RESULT
    default:
      return fmt::format("VkResult {}", static_cast<int>(r));
  }
}

// Set once a wait timed out or the device was lost: the device may still be running (or
// reading) what it was given, so nothing is destroyed from then on (leaked until exit) and
// every later submit fails at once.
std::atomic<bool> gAbandoned{false};

[[noreturn]] void deviceLost(std::string_view call, std::string_view label) {
  gAbandoned.store(true);
  throw DeviceFailure(fmt::format("device lost (VK_ERROR_DEVICE_LOST from {}) running kernel '{}'; the run failed",
                                  call, label));
}

// Failures after a successful load (lost device, out of memory) are not the user's doing.
void check(VkResult r, const char* call, std::string_view label = {}) {
  if (r == VK_SUCCESS) return;
  if (r == VK_ERROR_DEVICE_LOST) deviceLost(call, label);
  if (label.empty()) throw std::runtime_error(fmt::format("{} failed: {}", call, resultString(r)));
  throw std::runtime_error(
      fmt::format("{} failed for kernel '{}': {}", call, label, resultString(r)));
}

std::string versionString(uint32_t v) {
  return fmt::format("{}.{}.{}", VK_API_VERSION_MAJOR(v), VK_API_VERSION_MINOR(v),
                     VK_API_VERSION_PATCH(v));
}

// Owns one child object of a VkDevice; the destroy function is part of the type, so a
// member's declaration says what it is and its place in the class says when it dies.
template <typename T, auto Destroy>
class Owned {
 public:
  Owned() = default;
  Owned(VkDevice device, T handle) : device_(device), handle_(handle) {}
  Owned(Owned&& o) noexcept
      : device_(o.device_), handle_(std::exchange(o.handle_, VK_NULL_HANDLE)) {}
  Owned& operator=(Owned&& o) noexcept {
    if (this != &o) {
      reset();
      device_ = o.device_;
      handle_ = std::exchange(o.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }
  ~Owned() { reset(); }
  void reset() {
    if (handle_ != VK_NULL_HANDLE && !gAbandoned.load()) Destroy(device_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }
  T get() const { return handle_; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  T handle_ = VK_NULL_HANDLE;
};

using UniqueBuffer = Owned<VkBuffer, vkDestroyBuffer>;
using UniqueMemory = Owned<VkDeviceMemory, vkFreeMemory>;
using UniqueShaderModule = Owned<VkShaderModule, vkDestroyShaderModule>;
using UniquePipeline = Owned<VkPipeline, vkDestroyPipeline>;
using UniquePipelineLayout = Owned<VkPipelineLayout, vkDestroyPipelineLayout>;
using UniquePipelineCache = Owned<VkPipelineCache, vkDestroyPipelineCache>;
using UniqueSetLayout = Owned<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using UniqueDescriptorPool = Owned<VkDescriptorPool, vkDestroyDescriptorPool>;
using UniqueCommandPool = Owned<VkCommandPool, vkDestroyCommandPool>;
using UniqueFence = Owned<VkFence, vkDestroyFence>;
using UniqueQueryPool = Owned<VkQueryPool, vkDestroyQueryPool>;

// Creates a device child with `create` and wraps it, so each object is one statement.
template <typename Unique, typename Info, typename Create>
Unique make(VkDevice device, Create create, const Info& info, const char* call) {
  decltype(Unique().get()) handle = VK_NULL_HANDLE;
  check(create(device, &info, nullptr, &handle), call);
  return Unique(device, handle);
}

class Instance {
 public:
  Instance() {
    uint32_t loader = VK_API_VERSION_1_0;
    vkEnumerateInstanceVersion(&loader);
    if (loader < VK_API_VERSION_1_1)
      throw UserError(fmt::format(
          "the Vulkan loader is version {}, brdfgen needs 1.1; install a newer libvulkan1",
          versionString(loader)));
    // 1.2 makes driver properties and fp16 features core; 1.1 works through extensions.
    apiVersion_ = loader >= VK_API_VERSION_1_2 ? VK_API_VERSION_1_2 : VK_API_VERSION_1_1;
    const VkApplicationInfo app{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
                                .pApplicationName = "brdfgen",
                                .apiVersion = apiVersion_};
    const VkInstanceCreateInfo info{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                                    .pApplicationInfo = &app};
    if (VkResult r = vkCreateInstance(&info, nullptr, &handle_); r != VK_SUCCESS)
      throw UserError(
          fmt::format("no Vulkan loader/ICD found (vkCreateInstance failed: {}); install "
                      "mesa-vulkan-drivers and libvulkan1",
                      resultString(r)));
  }
  Instance(Instance&& o) noexcept
      : handle_(std::exchange(o.handle_, VK_NULL_HANDLE)), apiVersion_(o.apiVersion_) {}
  Instance& operator=(Instance&&) = delete;
  ~Instance() {
    if (handle_ != VK_NULL_HANDLE && !gAbandoned.load()) vkDestroyInstance(handle_, nullptr);
  }

  uint32_t apiVersion() const { return apiVersion_; }
  std::vector<VkPhysicalDevice> physicalDevices() const {
    uint32_t n = 0;
    check(vkEnumeratePhysicalDevices(handle_, &n, nullptr), "vkEnumeratePhysicalDevices");
    std::vector<VkPhysicalDevice> devices(n);
    check(vkEnumeratePhysicalDevices(handle_, &n, devices.data()), "vkEnumeratePhysicalDevices");
    devices.resize(n);
    return devices;
  }

 private:
  VkInstance handle_ = VK_NULL_HANDLE;
  uint32_t apiVersion_ = 0;
};

// ---- Physical devices ----------------------------------------------------------------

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

bool hasExtension(VkPhysicalDevice device, const char* name) {
  uint32_t n = 0;
  if (vkEnumerateDeviceExtensionProperties(device, nullptr, &n, nullptr) != VK_SUCCESS)
    return false;
  std::vector<VkExtensionProperties> extensions(n);
  if (vkEnumerateDeviceExtensionProperties(device, nullptr, &n, extensions.data()) != VK_SUCCESS)
    return false;
  return std::any_of(
      extensions.begin(), extensions.begin() + n,
      [&](const VkExtensionProperties& e) { return !std::strcmp(e.extensionName, name); });
}

const char* typeString(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return "cpu";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return "integrated-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return "discrete-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return "virtual-gpu";
    default:
      return "other";
  }
}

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

  VkPhysicalDeviceDriverProperties driver{.sType =
                                              VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props2{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  const bool hasDriver = core12 || hasExtension(device, VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME);
  if (hasDriver) props2.pNext = &driver;
  vkGetPhysicalDeviceProperties2(device, &props2);
  if (hasDriver) {
    p.info.driver = driver.driverName;
    p.info.driverInfo = driver.driverInfo;
  }

  VkPhysicalDeviceShaderFloat16Int8Features f16{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES};
  VkPhysicalDevice16BitStorageFeatures s16{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_16BIT_STORAGE_FEATURES,
      .pNext = p.float16Chainable ? &f16 : nullptr};
  VkPhysicalDeviceFeatures2 features{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2,
                                     .pNext = &s16};
  vkGetPhysicalDeviceFeatures2(device, &features);
  p.info.shaderFloat16 = p.float16Chainable && f16.shaderFloat16;
  p.storage16 = s16.storageBuffer16BitAccess;
  p.int16 = features.features.shaderInt16;
  p.robustBufferAccess = features.features.robustBufferAccess;
  p.lavapipe = (hasDriver && driver.driverID == VK_DRIVER_ID_MESA_LLVMPIPE) ||
               p.info.name.find("llvmpipe") != std::string::npos;
  return p;
}

std::vector<Probe> probeAll(const Instance& instance) {
  std::vector<Probe> probes;
  for (VkPhysicalDevice device : instance.physicalDevices())
    probes.push_back(probe(instance, device, static_cast<uint32_t>(probes.size())));
  return probes;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

const Probe& select(const std::vector<Probe>& devices, const std::string& selector) {
  if (devices.empty())
    throw UserError(
        "no Vulkan device found; install mesa-vulkan-drivers (lavapipe) or your GPU's Vulkan "
        "driver");
  if (selector.empty()) {
    auto it =
        std::find_if(devices.begin(), devices.end(), [](const Probe& p) { return p.lavapipe; });
    return it != devices.end() ? *it : devices.front();
  }
  if (std::all_of(selector.begin(), selector.end(),
                  [](unsigned char c) { return std::isdigit(c); })) {
    // Compare as text first so a huge number cannot overflow the conversion.
    if (selector.size() < 10 && std::stoul(selector) < devices.size())
      return devices[std::stoul(selector)];
    throw UserError(
        fmt::format("no Vulkan device {} (there are {}); run `brdfgen devices` to list them",
                    selector, devices.size()));
  }
  const std::string needle = lower(selector);
  for (const Probe& p : devices)
    if (lower(p.info.name).find(needle) != std::string::npos ||
        lower(p.info.driver).find(needle) != std::string::npos)
      return p;
  throw UserError(
      fmt::format("no Vulkan device matches '{}'; run `brdfgen devices` to list them", selector));
}

// ---- Pipeline cache file -------------------------------------------------------------

std::optional<std::string> gCacheDir;  // setPipelineCacheDir
std::mutex gCacheDirMutex;

// Candidate cache files, best first; empty when there is nowhere to look.
std::vector<fs::path> cacheFiles(const VkPhysicalDeviceProperties& props) {
  std::string uuid;
  for (uint8_t byte : props.pipelineCacheUUID) uuid += fmt::format("{:02x}", byte);
  const std::string name = fmt::format("vk-pipeline-cache-{}.bin", uuid);
  std::vector<fs::path> files;
  std::optional<std::string> dir;
  {
    std::lock_guard lock(gCacheDirMutex);
    dir = gCacheDir;
  }
  if (dir) {
    if (!dir->empty()) files.push_back(fs::path(*dir) / name);
    return files;
  }
  // The XDG spec says relative values are invalid and must be ignored.
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && xdg[0] == '/')
    files.push_back(fs::path(xdg) / "brdfgen" / name);
  if (const char* home = std::getenv("HOME"); home && home[0] == '/')
    files.push_back(fs::path(home) / ".cache" / "brdfgen" / name);
  return files;
}

// Drivers are supposed to reject foreign cache data, but not all do it gracefully, so
// only data whose header names this very device is handed over. "" when it does; else why not.
std::string cacheMismatch(const std::vector<char>& data, const VkPhysicalDeviceProperties& props) {
  VkPipelineCacheHeaderVersionOne header;
  if (data.size() < sizeof header) return fmt::format("{} bytes, shorter than a cache header", data.size());
  std::memcpy(&header, data.data(), sizeof header);
  if (header.headerSize < sizeof header || header.headerSize > data.size())
    return fmt::format("its header size {} is not a version-one header's", header.headerSize);
  if (header.headerVersion != VK_PIPELINE_CACHE_HEADER_VERSION_ONE)
    return fmt::format("header version {}, not {}", static_cast<int>(header.headerVersion),
                       static_cast<int>(VK_PIPELINE_CACHE_HEADER_VERSION_ONE));
  if (header.vendorID != props.vendorID || header.deviceID != props.deviceID)
    return fmt::format("it is device 0x{:x}:0x{:x}'s, this is 0x{:x}:0x{:x}", header.vendorID, header.deviceID,
                       props.vendorID, props.deviceID);
  if (std::memcmp(header.pipelineCacheUUID, props.pipelineCacheUUID, VK_UUID_SIZE))
    return "its pipelineCacheUUID is another driver build's";
  return "";
}

std::vector<char> readCache(const std::vector<fs::path>& files, const VkPhysicalDeviceProperties& props,
                            bool noteMismatch) noexcept {
  try {
    for (const fs::path& file : files) {
      std::error_code ec;
      if (!fs::exists(file, ec)) continue;
      std::ifstream in(file, std::ios::binary);
      std::vector<char> data((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
      const std::string why = in.bad() ? "unreadable" : cacheMismatch(data, props);
      if (why.empty()) return data;
      if (noteMismatch)
        fmt::print(stderr, "brdfgen: note: ignoring pipeline cache {}: {}; starting with an empty one\n",
                   file.string(), why);
    }
  } catch (...) {  // an unreadable cache is an empty one
  }
  return {};
}

// Temp file + rename, so a reader (another brdfgen) never sees half a file.
bool writeAtomically(const fs::path& file, const std::vector<char>& data, const void* writer) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec) return false;
  fs::path temp = file;
  temp += fmt::format(".{}-{}.tmp", static_cast<long>(getpid()), writer);
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(data.data(), static_cast<std::streamsize>(data.size()));
    out.close();
    if (!out) {
      fs::remove(temp, ec);
      return false;
    }
  }
  fs::rename(temp, file, ec);
  if (ec) fs::remove(temp, ec);
  return !ec;
}

// ---- The opened device ---------------------------------------------------------------

struct PushConstants {
  uint32_t count;
  uint32_t seed;
  uint32_t base;  // see the ABI comment in backend.h
};

class DeviceHandle {
 public:
  explicit DeviceHandle(VkDevice device) : device_(device) {}
  DeviceHandle(const DeviceHandle&) = delete;
  DeviceHandle& operator=(const DeviceHandle&) = delete;
  ~DeviceHandle() {
    if (!gAbandoned.load()) vkDestroyDevice(device_, nullptr);
  }
  VkDevice get() const { return device_; }

 private:
  VkDevice device_;
};

VkDevice createDevice(const Probe& p, uint32_t family) {
  const float priority = 1.0f;
  const VkDeviceQueueCreateInfo queue{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                      .queueFamilyIndex = family,
                                      .queueCount = 1,
                                      .pQueuePriorities = &priority};
  // Kernels may compute in fp16 and use 16-bit types; enable what the device has.
  VkPhysicalDeviceShaderFloat16Int8Features f16{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES,
      .shaderFloat16 = p.info.shaderFloat16};
  VkPhysicalDevice16BitStorageFeatures s16{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_16BIT_STORAGE_FEATURES,
      .pNext = p.float16Chainable ? &f16 : nullptr,
      .storageBuffer16BitAccess = p.storage16};
  VkPhysicalDeviceFeatures2 features{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2,
                                     .pNext = &s16};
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

// A compute queue family, preferring one that can write timestamps.
uint32_t pickQueueFamily(const Probe& p, uint32_t* timestampBits) {
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(p.handle, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(p.handle, &n, families.data());
  std::optional<uint32_t> best;
  for (uint32_t i = 0; i < n; ++i) {
    if (!(families[i].queueFlags & VK_QUEUE_COMPUTE_BIT)) continue;
    if (!best || (families[*best].timestampValidBits == 0 && families[i].timestampValidBits > 0))
      best = i;
  }
  if (!best)
    throw UserError(fmt::format(
        "device '{}' has no compute queue; pick another one (`brdfgen devices` lists them)",
        p.info.name));
  *timestampBits = families[*best].timestampValidBits;
  return *best;
}

struct Context {
  Context(Instance instance_, Probe probe_)
      : instance(std::move(instance_)),
        probe(std::move(probe_)),
        queueFamily(pickQueueFamily(probe, &timestampBits)),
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
    setLayout =
        make<UniqueSetLayout>(dev, vkCreateDescriptorSetLayout,
                              VkDescriptorSetLayoutCreateInfo{
                                  .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                  .bindingCount = 2,
                                  .pBindings = bindings},
                              "vkCreateDescriptorSetLayout");
    const VkPushConstantRange push{.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT,
                                   .size = sizeof(PushConstants)};
    const VkDescriptorSetLayout set = setLayout.get();
    layout = make<UniquePipelineLayout>(
        dev, vkCreatePipelineLayout,
        VkPipelineLayoutCreateInfo{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                   .setLayoutCount = 1,
                                   .pSetLayouts = &set,
                                   .pushConstantRangeCount = 1,
                                   .pPushConstantRanges = &push},
        "vkCreatePipelineLayout");

    cachePaths = cacheFiles(probe.props);
    bool explicitDir = false;
    {
      std::lock_guard lock(gCacheDirMutex);
      explicitDir = gCacheDir && !gCacheDir->empty();
    }
    const std::vector<char> data = readCache(cachePaths, probe.props, explicitDir);
    VkPipelineCacheCreateInfo info{.sType = VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO,
                                   .initialDataSize = data.size(),
                                   .pInitialData = data.data()};
    // The cache is an optimisation: start empty, or go without, rather than fail.
    VkPipelineCache handle = VK_NULL_HANDLE;
    if (vkCreatePipelineCache(dev, &info, nullptr, &handle) != VK_SUCCESS) {
      info.initialDataSize = 0;
      info.pInitialData = nullptr;
      if (vkCreatePipelineCache(dev, &info, nullptr, &handle) != VK_SUCCESS)
        handle = VK_NULL_HANDLE;
    }
    cache = UniquePipelineCache(dev, handle);
  }

  // Never throws: losing the cache only costs compile time on the next start.
  void saveCache(const void* writer) noexcept {
    if (!cacheDirty || cachePaths.empty() || cache.get() == VK_NULL_HANDLE || gAbandoned.load()) return;
    try {
      size_t size = 0;
      if (vkGetPipelineCacheData(device.get(), cache.get(), &size, nullptr) != VK_SUCCESS) return;
      std::vector<char> data(size);
      if (vkGetPipelineCacheData(device.get(), cache.get(), &size, data.data()) != VK_SUCCESS)
        return;
      data.resize(size);
      for (const fs::path& file : cachePaths)
        if (writeAtomically(file, data, writer)) return;
    } catch (...) {
    }
  }

  uint32_t findMemoryType(uint32_t allowed, VkMemoryPropertyFlags need,
                          VkMemoryPropertyFlags prefer) const {
    for (VkMemoryPropertyFlags want : {need | prefer, need})
      for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
        if ((allowed & (1u << i)) && (memory.memoryTypes[i].propertyFlags & want) == want) return i;
    throw std::runtime_error(fmt::format(
        "device '{}' has no suitable memory type for a storage buffer", probe.info.name));
  }

  const VkPhysicalDeviceLimits& limits() const { return probe.props.limits; }

  // Declaration order is destruction order in reverse: children, device, instance.
  Instance instance;
  Probe probe;
  uint32_t timestampBits = 0;
  uint32_t queueFamily;
  DeviceHandle device;
  VkQueue queue = VK_NULL_HANDLE;
  std::mutex queueMutex;  // vkQueueSubmit needs the queue externally synchronised
  VkPhysicalDeviceMemoryProperties memory{};
  UniqueSetLayout setLayout;
  UniquePipelineLayout layout;
  UniquePipelineCache cache;
  std::vector<fs::path> cachePaths;
  std::atomic<bool> cacheDirty{false};
};

// ---- Buffers -------------------------------------------------------------------------

enum class BufferUse {
  Upload,    // host writes, kernel reads
  Readback,  // kernel writes, host reads: cached memory makes the memcpy out fast
  Scratch,   // kernel only (timing output): device-local, never mapped
};

// A storage buffer mapped for its whole life, so a run is a memcpy rather than
// map/unmap, and grown (never shrunk) so repeated runs reuse it.
class StorageBuffer {
 public:
  explicit StorageBuffer(BufferUse use) : use_(use) {}

  // Makes room for `bytes`. Returns true when the VkBuffer changed, i.e. descriptors
  // pointing at the old one must be rewritten. Only call while the device is idle.
  bool reserve(const Context& ctx, VkDeviceSize bytes, std::string_view label) {
    bytes = std::max<VkDeviceSize>(bytes, 256);  // Vulkan has no empty buffers
    if (bytes <= size_) return false;
    const VkDeviceSize limit = ctx.limits().maxStorageBufferRange;
    if (bytes > limit)
      throw UserError(fmt::format(
          "kernel '{}' needs a {}-byte buffer but device '{}' binds at most {}; run fewer "
          "invocations per call",
          label, bytes, ctx.probe.info.name, limit));
    // Geometric growth: a sweep over rising sizes reallocates only a few times.
    const VkDeviceSize size = std::max(bytes, std::min(size_ * 2, limit));
    buffer_.reset();  // free first: the old buffer is idle and may be large
    memory_.reset();
    mapped_ = nullptr;
    size_ = 0;

    VkDevice dev = ctx.device.get();
    buffer_ = make<UniqueBuffer>(dev, vkCreateBuffer,
                                 VkBufferCreateInfo{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                                                    .size = size,
                                                    .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                    .sharingMode = VK_SHARING_MODE_EXCLUSIVE},
                                 "vkCreateBuffer");
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(dev, buffer_.get(), &req);
    VkMemoryPropertyFlags need =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    VkMemoryPropertyFlags prefer = 0;
    if (use_ == BufferUse::Readback) prefer = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
    if (use_ == BufferUse::Scratch) {
      need = 0;
      prefer = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    }
    const uint32_t type = ctx.findMemoryType(req.memoryTypeBits, need, prefer);
    memory_ =
        make<UniqueMemory>(dev, vkAllocateMemory,
                           VkMemoryAllocateInfo{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                                                .allocationSize = req.size,
                                                .memoryTypeIndex = type},
                           "vkAllocateMemory");
    check(vkBindBufferMemory(dev, buffer_.get(), memory_.get(), 0), "vkBindBufferMemory", label);
    if (use_ != BufferUse::Scratch)
      check(vkMapMemory(dev, memory_.get(), 0, VK_WHOLE_SIZE, 0, &mapped_), "vkMapMemory", label);
    size_ = size;
    return true;
  }

  VkBuffer get() const { return buffer_.get(); }
  void* data() const { return mapped_; }

 private:
  BufferUse use_;
  UniqueMemory memory_;  // freeing it unmaps it; declared first so it outlives the buffer
  UniqueBuffer buffer_;
  void* mapped_ = nullptr;
  VkDeviceSize size_ = 0;
};

// ---- SPIR-V facts checked at load time ---------------------------------------------

struct SpirvFacts {
  std::optional<uint32_t> localSizeX;  // unset when it cannot be read off the module
  bool pushBase = false;               // push block has the third member, `base`
};

// A local size that disagrees with KernelSource, or a split dispatch of a kernel that
// ignores `base`, would give wrong numbers silently; a short scan turns both into errors.
SpirvFacts scanSpirv(const std::vector<uint32_t>& words, const std::string& label) {
  enum : uint32_t {
    kMagic = 0x07230203,
    kOpExecutionMode = 16,
    kOpTypeStruct = 30,
    kOpTypePointer = 32,
    kOpConstant = 43,
    kOpConstantComposite = 44,
    kOpSpecConstant = 50,
    kOpSpecConstantComposite = 51,
    kOpVariable = 59,
    kOpDecorate = 71,
    kOpExecutionModeId = 331,
    kModeLocalSize = 17,
    kModeLocalSizeId = 38,
    kDecorationBuiltIn = 11,
    kBuiltInWorkgroupSize = 25,
    kStoragePushConstant = 9,
  };
  const auto invalid = [&] {
    return UserError(fmt::format("kernel '{}' is not a valid SPIR-V module; regenerate it", label));
  };
  if (words.size() < 5 || words[0] != kMagic) throw invalid();
  // The local size comes from, in rising precedence: LocalSize, LocalSizeId, a
  // WorkgroupSize builtin constant (glslang always emits one). Specialisation constants
  // count with their defaults, since the backend never specialises.
  std::optional<uint32_t> localSize, localSizeId, workgroupSizeId;
  std::unordered_map<uint32_t, uint32_t> constants;      // id -> 32-bit value
  std::unordered_map<uint32_t, uint32_t> firstElement;   // composite id -> its x component
  std::unordered_map<uint32_t, uint32_t> structMembers;  // struct type -> member count
  std::unordered_map<uint32_t, uint32_t> pushPointee;    // push-constant pointer type -> pointee
  std::vector<uint32_t> pushVariableTypes;
  for (size_t i = 5; i < words.size();) {
    const uint32_t length = words[i] >> 16, op = words[i] & 0xffff;
    if (length == 0 || i + length > words.size()) throw invalid();
    const uint32_t* w = &words[i];
    i += length;
    if (length < 3) continue;
    switch (op) {
      case kOpExecutionMode:
        if (length >= 4 && w[2] == kModeLocalSize) localSize = w[3];
        break;
      case kOpExecutionModeId:
        if (length >= 4 && w[2] == kModeLocalSizeId) localSizeId = w[3];
        break;
      case kOpDecorate:
        if (length >= 4 && w[2] == kDecorationBuiltIn && w[3] == kBuiltInWorkgroupSize)
          workgroupSizeId = w[1];
        break;
      case kOpConstant:
      case kOpSpecConstant:
        if (length == 4) constants[w[2]] = w[3];
        break;
      case kOpConstantComposite:
      case kOpSpecConstantComposite:
        if (length >= 4) firstElement[w[2]] = w[3];
        break;
      case kOpTypeStruct:
        structMembers[w[1]] = length - 2;
        break;
      case kOpTypePointer:
        if (length >= 4 && w[2] == kStoragePushConstant) pushPointee[w[1]] = w[3];
        break;
      case kOpVariable:
        if (length >= 4 && w[3] == kStoragePushConstant) pushVariableTypes.push_back(w[1]);
        break;
    }
  }
  const auto constant = [&](std::optional<uint32_t> id) -> std::optional<uint32_t> {
    if (!id) return std::nullopt;
    auto c = constants.find(*id);
    return c == constants.end() ? std::nullopt : std::optional(c->second);
  };
  SpirvFacts facts;
  if (workgroupSizeId) {
    auto x = firstElement.find(*workgroupSizeId);
    facts.localSizeX = x == firstElement.end() ? std::nullopt : constant(x->second);
  } else if (localSizeId) {
    facts.localSizeX = constant(localSizeId);
  } else {
    facts.localSizeX = localSize;
  }
  for (uint32_t type : pushVariableTypes)
    if (auto p = pushPointee.find(type); p != pushPointee.end())
      if (auto s = structMembers.find(p->second); s != structMembers.end() && s->second >= 3)
        facts.pushBase = true;
  return facts;
}

// ---- Programs ------------------------------------------------------------------------

class VulkanProgram final : public Program {
 public:
  VulkanProgram(std::shared_ptr<Context> ctx, const KernelSource& kernel, bool pushBase)
      : ctx_(std::move(ctx)),
        label_(kernel.label),
        localSizeX_(kernel.localSizeX),
        pushBase_(pushBase) {
    VkDevice dev = ctx_->device.get();
    VkShaderModule module = VK_NULL_HANDLE;
    const VkShaderModuleCreateInfo moduleInfo{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                              .codeSize = kernel.spirv.size() * sizeof(uint32_t),
                                              .pCode = kernel.spirv.data()};
    if (VkResult r = vkCreateShaderModule(dev, &moduleInfo, nullptr, &module); r != VK_SUCCESS)
      throw UserError(fmt::format(
          "kernel '{}' was rejected by vkCreateShaderModule ({}); regenerate it and check it "
          "with spirv-val",
          label_, resultString(r)));
    const UniqueShaderModule moduleOwner(dev, module);  // the pipeline no longer needs it
    const VkComputePipelineCreateInfo pipelineInfo{
        .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
        .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                  .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                  .module = module,
                  .pName = "main"},
        .layout = ctx_->layout.get(),
        .basePipelineIndex = -1};
    VkPipeline pipeline = VK_NULL_HANDLE;
    if (VkResult r =
            vkCreateComputePipelines(dev, ctx_->cache.get(), 1, &pipelineInfo, nullptr, &pipeline);
        r != VK_SUCCESS)
      throw UserError(fmt::format(
          "device '{}' could not build kernel '{}' (vkCreateComputePipelines: {}); check the "
          "features it needs against `brdfgen devices`",
          ctx_->probe.info.name, label_, resultString(r)));
    pipeline_ = UniquePipeline(dev, pipeline);
    ctx_->cacheDirty = true;

    // One set per slot binds its (input, output); time() binds (dummy, scratch), so
    // switching between them never rewrites a descriptor.
    constexpr uint32_t kSets = kSlots + 1;
    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2 * kSets};
    descriptorPool_ = make<UniqueDescriptorPool>(
        dev, vkCreateDescriptorPool,
        VkDescriptorPoolCreateInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                   .maxSets = kSets,
                                   .poolSizeCount = 1,
                                   .pPoolSizes = &poolSize},
        "vkCreateDescriptorPool");
    VkDescriptorSetLayout layouts[kSets];
    for (auto& l : layouts) l = ctx_->setLayout.get();
    VkDescriptorSet sets[kSets];
    const VkDescriptorSetAllocateInfo setInfo{
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
        .descriptorPool = descriptorPool_.get(),
        .descriptorSetCount = kSets,
        .pSetLayouts = layouts};
    check(vkAllocateDescriptorSets(dev, &setInfo, sets), "vkAllocateDescriptorSets", label_);
    for (unsigned k = 0; k < kSlots; ++k) slots_[k].set = sets[k];
    timeSet_ = sets[kSlots];

    commandPool_ = make<UniqueCommandPool>(
        dev, vkCreateCommandPool,
        VkCommandPoolCreateInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                .flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
                                .queueFamilyIndex = ctx_->queueFamily},
        "vkCreateCommandPool");
    const VkCommandBufferAllocateInfo commandInfo{
        .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
        .commandPool = commandPool_.get(),
        .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
        .commandBufferCount = 1};
    check(vkAllocateCommandBuffers(dev, &commandInfo, &commands_), "vkAllocateCommandBuffers",
          label_);
    fence_ = make<UniqueFence>(dev, vkCreateFence,
                               VkFenceCreateInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO},
                               "vkCreateFence");
    if (timed()) reserveQueries(2);

    // Slot 0 is what run/mapInput/runMapped use; the others get memory when first mapped.
    slots_[0].input.reserve(*ctx_, 0, label_);
    slots_[0].output.reserve(*ctx_, 0, label_);
    dummy_.reserve(*ctx_, 0, label_);
    writeSet(slots_[0].set, slots_[0].input.get(), slots_[0].output.get());
  }

  double run(std::span<const float> input, std::span<float> output, uint32_t count,
             uint32_t seed) override {
    if (!input.empty()) std::memcpy(mapInput(input.size()).data(), input.data(), input.size_bytes());
    double ns = 0;
    const auto out = runMapped(count, output.size(), ns, seed);
    if (!output.empty()) std::memcpy(output.data(), out.data(), output.size_bytes());
    return ns;
  }

  std::span<float> mapInput(size_t floats) override { return mapInputSlot(0, floats); }

  std::span<const float> runMapped(uint32_t count, size_t outputFloats, double& deviceNs,
                                   uint32_t seed) override {
    return runSlot(0, count, outputFloats, deviceNs, seed);
  }

  unsigned slots() const override { return kSlots; }

  std::span<float> mapInputSlot(unsigned slot, size_t floats) override {
    Slot& s = slots_.at(slot);
    s.inputMoved = s.input.reserve(*ctx_, floats * sizeof(float), label_) || s.inputMoved;
    return {static_cast<float*>(s.input.data()), floats};
  }

  std::span<const float> runMappedSlot(unsigned slot, uint32_t count, size_t outputFloats,
                                       double& deviceNs) override {
    return runSlot(slot, count, outputFloats, deviceNs, 0);
  }

  std::vector<double> time(uint32_t count, uint32_t outputFloats, int repeats,
                           uint32_t seed) override {
    if (repeats <= 0) return {};
    checkCount(count);
    if (scratch_.reserve(*ctx_, VkDeviceSize(outputFloats) * sizeof(float), label_))
      writeSet(timeSet_, dummy_.get(), scratch_.get());
    const uint32_t n = static_cast<uint32_t>(repeats);
    if (timed()) reserveQueries(2 * n);

    begin(timeSet_, timed() ? 2 * n : 0);
    for (uint32_t k = 0; k < n; ++k) {
      // Serialise the dispatches so each timestamp pair brackets exactly one of them.
      if (k > 0)
        barrier(VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
      timestamp(2 * k);
      dispatch(count, seed);
      timestamp(2 * k + 1);
    }
    submitAndWait();
    return timed() ? readTimes(n) : std::vector<double>(n, -1.0);
  }

 private:
  // Each slot has its own input and output buffers and descriptor set; one command buffer,
  // fence and query pool serve them all, since a run submits and waits before it returns.
  static constexpr unsigned kSlots = 3;
  struct Slot {
    StorageBuffer input{BufferUse::Upload};
    StorageBuffer output{BufferUse::Readback};
    bool inputMoved = false;  // mapInputSlot grew the input buffer: rewrite the set
    VkDescriptorSet set = VK_NULL_HANDLE;
  };

  std::span<const float> runSlot(unsigned slot, uint32_t count, size_t outputFloats, double& deviceNs,
                                 uint32_t seed) {
    Slot& s = slots_.at(slot);
    checkCount(count);
    if (s.output.reserve(*ctx_, outputFloats * sizeof(float), label_) || s.inputMoved)
      writeSet(s.set, s.input.get(), s.output.get());
    s.inputMoved = false;
    begin(s.set, timed() ? 2 : 0);
    timestamp(0);
    dispatch(count, seed);
    timestamp(1);
    // Coherent memory needs no flush, but the writes must still be made host-visible.
    barrier(VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
    submitAndWait();
    deviceNs = timed() ? readTimes(1)[0] : -1.0;
    return {static_cast<const float*>(s.output.data()), outputFloats};
  }

  bool timed() const { return ctx_->timestampBits > 0; }

  uint64_t groupsFor(uint32_t count) const {
    return (uint64_t(count) + localSizeX_ - 1) / localSizeX_;
  }

  void checkCount(uint32_t count) const {
    const uint32_t maxGroups = ctx_->limits().maxComputeWorkGroupCount[0];
    if (!pushBase_ && groupsFor(count) > maxGroups)
      throw UserError(fmt::format(
          "kernel '{}' cannot run {} invocations on device '{}' in one dispatch (at most {}); "
          "add `uint base` as the third push constant (see backend.h) or run fewer",
          label_, count, ctx_->probe.info.name, uint64_t(maxGroups) * localSizeX_));
  }

  void writeSet(VkDescriptorSet set, VkBuffer in, VkBuffer out) {
    const VkDescriptorBufferInfo buffers[2] = {{in, 0, VK_WHOLE_SIZE}, {out, 0, VK_WHOLE_SIZE}};
    VkWriteDescriptorSet writes[2];
    for (uint32_t b = 0; b < 2; ++b)
      writes[b] = {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                   .dstSet = set,
                   .dstBinding = b,
                   .descriptorCount = 1,
                   .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                   .pBufferInfo = &buffers[b]};
    vkUpdateDescriptorSets(ctx_->device.get(), 2, writes, 0, nullptr);
  }

  void reserveQueries(uint32_t n) {
    if (n <= queryCapacity_) return;
    queries_ = make<UniqueQueryPool>(
        ctx_->device.get(), vkCreateQueryPool,
        VkQueryPoolCreateInfo{.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
                              .queryType = VK_QUERY_TYPE_TIMESTAMP,
                              .queryCount = n},
        "vkCreateQueryPool");
    queryCapacity_ = n;
  }

  // Re-recording is a handful of commands, far cheaper than the dispatch, and keeps one
  // code path for every count and seed.
  void begin(VkDescriptorSet set, uint32_t queries) {
    check(vkResetCommandPool(ctx_->device.get(), commandPool_.get(), 0), "vkResetCommandPool",
          label_);
    const VkCommandBufferBeginInfo info{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                        .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    check(vkBeginCommandBuffer(commands_, &info), "vkBeginCommandBuffer", label_);
    if (queries > 0) vkCmdResetQueryPool(commands_, queries_.get(), 0, queries);
    vkCmdBindPipeline(commands_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
    vkCmdBindDescriptorSets(commands_, VK_PIPELINE_BIND_POINT_COMPUTE, ctx_->layout.get(), 0, 1,
                            &set, 0, nullptr);
  }

  // At the compute stage on both ends: the start waits for earlier dispatches to finish,
  // the end for this one.
  void timestamp(uint32_t query) {
    if (timed())
      vkCmdWriteTimestamp(commands_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, queries_.get(), query);
  }

  // One logical dispatch; split when it needs more groups than the device takes at once.
  // The pieces write disjoint ranges, so they need no barrier between them.
  void dispatch(uint32_t count, uint32_t seed) {
    const uint64_t groups = groupsFor(count);
    const uint32_t maxGroups = ctx_->limits().maxComputeWorkGroupCount[0];
    for (uint64_t first = 0; first < groups; first += maxGroups) {
      const PushConstants push{count, seed, static_cast<uint32_t>(first * localSizeX_)};
      vkCmdPushConstants(commands_, ctx_->layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push,
                         &push);
      vkCmdDispatch(commands_, static_cast<uint32_t>(std::min<uint64_t>(maxGroups, groups - first)),
                    1, 1);
    }
  }

  void barrier(VkPipelineStageFlags dstStage, VkAccessFlags dstAccess) {
    const VkMemoryBarrier b{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER,
                            .srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT,
                            .dstAccessMask = dstAccess};
    vkCmdPipelineBarrier(commands_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, dstStage, 0, 1, &b, 0,
                         nullptr, 0, nullptr);
  }

  void submitAndWait() {
    if (gAbandoned.load())
      throw DeviceFailure(fmt::format("device '{}' did not finish an earlier kernel in time or was lost; the run of "
                                      "kernel '{}' failed", ctx_->probe.info.name, label_));
    check(vkEndCommandBuffer(commands_), "vkEndCommandBuffer", label_);
    VkDevice dev = ctx_->device.get();
    const VkFence fence = fence_.get();
    check(vkResetFences(dev, 1, &fence), "vkResetFences", label_);
    const VkSubmitInfo submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO,
                              .commandBufferCount = 1,
                              .pCommandBuffers = &commands_};
    {
      std::lock_guard lock(ctx_->queueMutex);
      check(vkQueueSubmit(ctx_->queue, 1, &submit, fence), "vkQueueSubmit", label_);
    }
    // The watchdog: a kernel that does not end (a GPU driver need not cut loops, as
    // llvmpipe does at 65 535 iterations) fails the run after deviceTimeout() seconds. The
    // device may still be using the buffers, so it is abandoned (nothing destroyed).
    const double seconds = deviceTimeout();
    const VkResult r = vkWaitForFences(dev, 1, &fence, VK_TRUE, static_cast<uint64_t>(seconds * 1e9));
    if (r == VK_TIMEOUT) {
      gAbandoned.store(true);
      throw DeviceFailure(fmt::format("device did not finish in {:g} s running kernel '{}' on '{}'; the run failed "
                                      "(a kernel that does not end? raise --timeout for a slow device)",
                                      seconds, label_, ctx_->probe.info.name));
    }
    check(r, "vkWaitForFences", label_);
  }

  std::vector<double> readTimes(uint32_t pairs) {
    ticks_.resize(2 * size_t(pairs));
    check(vkGetQueryPoolResults(ctx_->device.get(), queries_.get(), 0, 2 * pairs,
                                ticks_.size() * sizeof(uint64_t), ticks_.data(), sizeof(uint64_t),
                                VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
          "vkGetQueryPoolResults", label_);
    const uint32_t bits = ctx_->timestampBits;
    const uint64_t mask = bits >= 64 ? ~uint64_t(0) : (uint64_t(1) << bits) - 1;  // wraps
    const double period = ctx_->limits().timestampPeriod;
    std::vector<double> ns(pairs);
    for (uint32_t k = 0; k < pairs; ++k)
      ns[k] = double((ticks_[2 * k + 1] - ticks_[2 * k]) & mask) * period;
    return ns;
  }

  // ctx_ first: it must outlive every handle below.
  std::shared_ptr<Context> ctx_;
  std::string label_;
  uint32_t localSizeX_;
  bool pushBase_;
  UniquePipeline pipeline_;
  UniqueDescriptorPool descriptorPool_;  // frees the sets
  VkDescriptorSet timeSet_ = VK_NULL_HANDLE;
  UniqueCommandPool commandPool_;  // frees the command buffer
  VkCommandBuffer commands_ = VK_NULL_HANDLE;
  UniqueFence fence_;
  UniqueQueryPool queries_;
  uint32_t queryCapacity_ = 0;
  std::vector<uint64_t> ticks_;
  std::array<Slot, kSlots> slots_;
  StorageBuffer dummy_{BufferUse::Upload};  // time() has no input but binding 0 must be valid
  StorageBuffer scratch_{BufferUse::Scratch};
};

class VulkanBackend final : public Backend {
 public:
  explicit VulkanBackend(std::shared_ptr<Context> ctx) : ctx_(std::move(ctx)) {}
  ~VulkanBackend() override { ctx_->saveCache(this); }

  const DeviceInfo& device() const override { return ctx_->probe.info; }
  const std::shared_ptr<Context>& context() const { return ctx_; }  // for vulkanDeviceOf

  std::unique_ptr<Program> load(const KernelSource& kernel) override {
    const DeviceInfo& info = ctx_->probe.info;
    if (kernel.usesFloat16 && !info.shaderFloat16)
      throw UserError(fmt::format(
          "device '{}' has no shaderFloat16; fp16 variants need it (pick another device or "
          "drop the fp16 variants)",
          info.name));
    const VkPhysicalDeviceLimits& limits = ctx_->limits();
    const uint32_t maxLocal =
        std::min(limits.maxComputeWorkGroupSize[0], limits.maxComputeWorkGroupInvocations);
    if (kernel.localSizeX == 0 || kernel.localSizeX > maxLocal)
      throw UserError(
          fmt::format("kernel '{}' has local size {} but device '{}' allows 1..{}; "
                      "regenerate it with a smaller local size",
                      kernel.label, kernel.localSizeX, info.name, maxLocal));
    const SpirvFacts facts = scanSpirv(kernel.spirv, kernel.label);
    if (facts.localSizeX && *facts.localSizeX != kernel.localSizeX)
      throw UserError(fmt::format(
          "kernel '{}' declares local_size_x = {} but its KernelSource says {}; regenerate it",
          kernel.label, *facts.localSizeX, kernel.localSizeX));
    return std::make_unique<VulkanProgram>(ctx_, kernel, facts.pushBase);
  }

 private:
  std::shared_ptr<Context> ctx_;
};

}  // namespace

void setPipelineCacheDir(std::optional<std::string> dir) {
  std::lock_guard lock(gCacheDirMutex);
  gCacheDir = std::move(dir);
}

std::vector<DeviceInfo> listVulkanDevices() {
  const Instance instance;
  std::vector<DeviceInfo> devices;
  for (const Probe& p : probeAll(instance)) devices.push_back(p.info);
  return devices;
}

std::unique_ptr<Backend> openVulkan(const std::string& selector) {
  Instance instance;
  const std::vector<Probe> probes = probeAll(instance);
  const Probe& chosen = select(probes, selector);
  if (chosen.version < VK_API_VERSION_1_1)
    throw UserError(
        fmt::format("device '{}' supports only Vulkan {}, brdfgen needs 1.1; update "
                    "its driver or pick another device",
                    chosen.info.name, chosen.info.apiVersion));
  return std::make_unique<VulkanBackend>(std::make_shared<Context>(std::move(instance), chosen));
}

// The graphics path (vulkan_graphics.cpp) shares this device: see vulkan_device.h.
std::optional<VulkanDeviceView> vulkanDeviceOf(Backend& backend) {
  auto* vulkan = dynamic_cast<VulkanBackend*>(&backend);
  if (!vulkan) return std::nullopt;
  const std::shared_ptr<Context>& ctx = vulkan->context();
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(ctx->probe.handle, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(ctx->probe.handle, &n, families.data());
  VulkanDeviceView view;
  view.physical = ctx->probe.handle;
  view.device = ctx->device.get();
  view.queue = ctx->queue;
  view.queueFamily = ctx->queueFamily;
  view.queueFlags = ctx->queueFamily < n ? families[ctx->queueFamily].queueFlags : 0;
  view.queueMutex = &ctx->queueMutex;
  view.cache = ctx->cache.get();
  view.cacheDirty = &ctx->cacheDirty;
  view.props = &ctx->probe.props;
  view.info = &ctx->probe.info;
  const Context* raw = ctx.get();
  view.findMemoryType = [raw](uint32_t allowed, VkMemoryPropertyFlags need, VkMemoryPropertyFlags prefer) {
    return raw->findMemoryType(allowed, need, prefer);
  };
  view.keepAlive = ctx;
  return view;
}

}  // namespace brdfgen::backends
