#include "conformance/backends/vulkan/vk_core.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "conformance/backends/backend.h"
#include "model/error.h"

// Vulkan structs are filled with designated initializers, which value-initialise every
// field they do not name; GCC 12 still flags each omitted field under -Wextra.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace brdfgen::backends::vk {
namespace {

std::atomic<bool> gAbandoned{false};

}  // namespace

std::string resultString(VkResult r) {
  switch (r) {
#define BRDFGEN_VK_RESULT(name) \
  case name: return #name;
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
    default: return fmt::format("VkResult {}", static_cast<int>(r));
  }
}

bool abandoned() { return gAbandoned.load(); }
void abandon() { gAbandoned.store(true); }

[[noreturn]] void deviceLost(std::string_view call, std::string_view label) {
  abandon();
  throw DeviceFailure(
      fmt::format("device lost (VK_ERROR_DEVICE_LOST from {}) running kernel '{}'; the run failed", call, label));
}

void check(VkResult r, const char* call, std::string_view label) {
  if (r == VK_SUCCESS) return;
  if (r == VK_ERROR_DEVICE_LOST) deviceLost(call, label);
  if (label.empty()) throw std::runtime_error(fmt::format("{} failed: {}", call, resultString(r)));
  throw std::runtime_error(fmt::format("{} failed for kernel '{}': {}", call, label, resultString(r)));
}

void failIfAbandoned(std::string_view device, std::string_view label) {
  if (abandoned())
    throw DeviceFailure(
        fmt::format("device '{}' did not finish an earlier kernel in time or was lost; the run of kernel '{}' failed",
                    device, label));
}

void waitWithWatchdog(VkDevice device, VkFence fence, std::string_view label, std::string_view deviceName) {
  const double seconds = deviceTimeout();
  const VkResult r = vkWaitForFences(device, 1, &fence, VK_TRUE, static_cast<uint64_t>(seconds * 1e9));
  if (r == VK_TIMEOUT) {
    abandon();
    throw DeviceFailure(
        fmt::format("device did not finish in {:g} s running kernel '{}' on '{}'; the run failed "
                    "(a kernel that does not end? raise --timeout for a slow device)",
                    seconds, label, deviceName));
  }
  check(r, "vkWaitForFences", label);
}

VkResult createPipelineWithWatchdog(std::function<VkResult(VkPipeline*)> create, VkPipeline& pipeline,
                                    std::string_view label, std::string_view deviceName) {
  // Shared with the builder thread, which may outlive this call.
  struct Build {
    std::mutex mutex;
    std::condition_variable doneSignal;
    bool done = false;
    VkResult result = VK_ERROR_UNKNOWN;
    VkPipeline pipeline = VK_NULL_HANDLE;
  };
  auto build = std::make_shared<Build>();
  std::thread([build, create = std::move(create)] {
    VkPipeline p = VK_NULL_HANDLE;
    const VkResult r = create(&p);
    const std::lock_guard<std::mutex> lock(build->mutex);
    build->result = r;
    build->pipeline = p;
    build->done = true;
    build->doneSignal.notify_all();
  }).detach();
  const double seconds = deviceTimeout();
  std::unique_lock<std::mutex> lock(build->mutex);
  if (!build->doneSignal.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return build->done; })) {
    abandon();
    throw DeviceFailure(
        fmt::format("device did not build kernel '{}' in {:g} s on '{}' (vkCreate*Pipelines, where the driver "
                    "compiles it); the run failed (a kernel too large to compile? raise --timeout for a slow device)",
                    label, seconds, deviceName));
  }
  pipeline = build->pipeline;
  return build->result;
}

std::string versionString(uint32_t v) {
  return fmt::format("{}.{}.{}", VK_API_VERSION_MAJOR(v), VK_API_VERSION_MINOR(v), VK_API_VERSION_PATCH(v));
}

Instance::Instance() {
  uint32_t loader = VK_API_VERSION_1_0;
  vkEnumerateInstanceVersion(&loader);
  if (loader < VK_API_VERSION_1_1)
    throw UserError(fmt::format("the Vulkan loader is version {}, brdfgen needs 1.1; install a newer libvulkan1",
                                versionString(loader)));
  // 1.2 makes driver properties and fp16 features core; 1.1 works through extensions.
  apiVersion_ = loader >= VK_API_VERSION_1_2 ? VK_API_VERSION_1_2 : VK_API_VERSION_1_1;
  const VkApplicationInfo app{
      .sType = VK_STRUCTURE_TYPE_APPLICATION_INFO, .pApplicationName = "brdfgen", .apiVersion = apiVersion_};
  const VkInstanceCreateInfo info{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, .pApplicationInfo = &app};
  if (VkResult r = vkCreateInstance(&info, nullptr, &handle_); r != VK_SUCCESS)
    throw UserError(
        fmt::format("no Vulkan loader/ICD found (vkCreateInstance failed: {}); install "
                    "mesa-vulkan-drivers and libvulkan1",
                    resultString(r)));
}

Instance::~Instance() {
  if (handle_ != VK_NULL_HANDLE && !abandoned()) vkDestroyInstance(handle_, nullptr);
}

std::vector<VkPhysicalDevice> Instance::physicalDevices() const {
  uint32_t n = 0;
  check(vkEnumeratePhysicalDevices(handle_, &n, nullptr), "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> devices(n);
  check(vkEnumeratePhysicalDevices(handle_, &n, devices.data()), "vkEnumeratePhysicalDevices");
  devices.resize(n);
  return devices;
}

}  // namespace brdfgen::backends::vk
