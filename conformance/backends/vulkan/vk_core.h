// The Vulkan backend's vocabulary: VkResult checks, the abandoned-device flag, owning
// handles for device children, and the instance. Internal to conformance/backends.
#pragma once
#include <vulkan/vulkan.h>

#include <functional>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace brdfgen::backends::vk {

std::string resultString(VkResult r);
std::string versionString(uint32_t v);

// Set once a wait timed out or the device was lost: the device may still be running (or
// reading) what it was given, so nothing is destroyed from then on (leaked until exit) and
// every later submit fails at once.
bool abandoned();
void abandon();

// VK_ERROR_DEVICE_LOST from `call`: abandons the device and throws DeviceFailure (backend.h),
// "device lost (VK_ERROR_DEVICE_LOST from CALL) running kernel 'LABEL'; the run failed".
[[noreturn]] void deviceLost(std::string_view call, std::string_view label);

// Throws DeviceFailure when the device was abandoned: "device 'DEVICE' did not finish an earlier
// kernel in time or was lost; the run of kernel 'LABEL' failed".
void failIfAbandoned(std::string_view device, std::string_view label);

// The watchdog (backend.h): waits for `fence` at most deviceTimeout() seconds. A kernel that does
// not end (a GPU driver need not cut loops, as llvmpipe does at 65 535 iterations) fails the run:
// the device is abandoned (it may still be using the buffers, so nothing is destroyed) and
// DeviceFailure thrown, "device did not finish in S s running kernel 'LABEL' on 'DEVICE'; ...".
// VK_ERROR_DEVICE_LOST is deviceLost().
void waitWithWatchdog(VkDevice device, VkFence fence, std::string_view label, std::string_view deviceName);

// The watchdog on pipeline creation, where a driver compiles the kernel (a 60 000-element
// constant array kept lavapipe's compiler busy for minutes): `create` runs on a thread of its
// own and is waited for at most deviceTimeout() seconds. On expiry the device is abandoned (its
// compiler may still be running; nothing is destroyed) and DeviceFailure is thrown, "device did
// not build kernel 'LABEL' in S s on 'DEVICE'; ...". `create` must own everything it reads (it
// builds its create info from copies of handles), since this thread unwinds while it may run.
VkResult createPipelineWithWatchdog(std::function<VkResult(VkPipeline*)> create, VkPipeline& pipeline,
                                    std::string_view label, std::string_view deviceName);

// Failures after a successful load (lost device, out of memory) are not the user's doing:
// VK_ERROR_DEVICE_LOST is deviceLost(), any other error a std::runtime_error naming the call.
void check(VkResult r, const char* call, std::string_view label = {});

// Owns one child object of a VkDevice; the destroy function is part of the type, so a
// member's declaration says what it is and its place in the class says when it dies.
template <typename T, auto Destroy>
class Owned {
 public:
  Owned() = default;
  Owned(VkDevice device, T handle) : device_(device), handle_(handle) {}
  Owned(Owned&& o) noexcept : device_(o.device_), handle_(std::exchange(o.handle_, VK_NULL_HANDLE)) {}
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
    if (handle_ != VK_NULL_HANDLE && !abandoned()) Destroy(device_, handle_, nullptr);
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
using UniqueImage = Owned<VkImage, vkDestroyImage>;
using UniqueImageView = Owned<VkImageView, vkDestroyImageView>;
using UniqueRenderPass = Owned<VkRenderPass, vkDestroyRenderPass>;
using UniqueFramebuffer = Owned<VkFramebuffer, vkDestroyFramebuffer>;

// Creates a device child with `create` and wraps it, so each object is one statement; `label`
// names the kernel or program in an error.
template <typename Unique, typename Info, typename Create>
Unique make(VkDevice device, Create create, const Info& info, const char* call, std::string_view label = {}) {
  decltype(Unique().get()) handle = VK_NULL_HANDLE;
  check(create(device, &info, nullptr, &handle), call, label);
  return Unique(device, handle);
}

// A Vulkan 1.1 or 1.2 instance (1.2 when the loader has it: driver properties and fp16
// features are core there). Throws UserError naming the package when there is no loader/ICD.
class Instance {
 public:
  Instance();
  Instance(Instance&& o) noexcept : handle_(std::exchange(o.handle_, VK_NULL_HANDLE)), apiVersion_(o.apiVersion_) {}
  Instance& operator=(Instance&&) = delete;
  ~Instance();

  uint32_t apiVersion() const { return apiVersion_; }
  std::vector<VkPhysicalDevice> physicalDevices() const;

 private:
  VkInstance handle_ = VK_NULL_HANDLE;
  uint32_t apiVersion_ = 0;
};

}  // namespace brdfgen::backends::vk
