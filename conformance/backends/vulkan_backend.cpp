// Vulkan compute backend. A Context per opened device (vulkan/context.h) holds what every
// program shares (device, queue, pipeline layout, pipeline cache); each Program owns its
// pipeline, buffers, command buffer and fence, so programs share nothing at run time but the
// queue. The pieces, one job a file, are in vulkan/: vk_core (results, owned handles, the
// instance), physical_device (probing and --device), pipeline_cache_file, context, buffer,
// command_buffer (and the graphics path's colour_target, render_pass); the kernel's SPIR-V
// facts are read next to the compiler (gen/spirv_facts.h).
#include "conformance/backends/vulkan_backend.h"
#include "conformance/backends/vulkan_device.h"

#include <fmt/format.h>
#include <vulkan/vulkan.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>

#include "conformance/backends/vulkan/buffer.h"
#include "conformance/backends/vulkan/command_buffer.h"
#include "conformance/backends/vulkan/context.h"
#include "conformance/backends/vulkan/physical_device.h"
#include "conformance/backends/vulkan/pipeline_cache_file.h"
#include "conformance/backends/vulkan/vk_core.h"
#include "gen/spirv_facts.h"
#include "model/error.h"

// Vulkan structs are filled with designated initializers, which value-initialise every
// field they do not name (sType/pNext chains stay short and readable); GCC 12 still
// flags each omitted field under -Wextra.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace brdfgen::backends {
namespace {

using namespace vk;

class VulkanProgram final : public Program {
 public:
  VulkanProgram(std::shared_ptr<Context> ctx, const KernelSource& kernel, bool pushBase)
      : ctx_(std::move(ctx)),
        label_(kernel.label),
        localSizeX_(kernel.localSizeX),
        pushBase_(pushBase),
        commands_(*ctx_, label_) {
    VkDevice dev = ctx_->device.get();
    VkShaderModule module = VK_NULL_HANDLE;
    const VkShaderModuleCreateInfo moduleInfo{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                              .codeSize = kernel.spirv.size() * sizeof(uint32_t),
                                              .pCode = kernel.spirv.data()};
    if (VkResult r = vkCreateShaderModule(dev, &moduleInfo, nullptr, &module); r != VK_SUCCESS)
      throw UserError(
          fmt::format("kernel '{}' was rejected by vkCreateShaderModule ({}); regenerate it and check it "
                      "with spirv-val",
                      label_, resultString(r)));
    const UniqueShaderModule moduleOwner(dev, module);  // the pipeline no longer needs it
    // Built on the watchdog's thread from copies of the handles (vk_core.h).
    const auto create = [dev, cache = ctx_->cache.get(), module, layout = ctx_->layout.get()](VkPipeline* out) {
      const VkComputePipelineCreateInfo pipelineInfo{
          .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
          .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                    .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                    .module = module,
                    .pName = "main"},
          .layout = layout,
          .basePipelineIndex = -1};
      return vkCreateComputePipelines(dev, cache, 1, &pipelineInfo, nullptr, out);
    };
    VkPipeline pipeline = VK_NULL_HANDLE;
    if (VkResult r = createPipelineWithWatchdog(create, pipeline, label_, ctx_->probe.info.name); r != VK_SUCCESS)
      throw UserError(
          fmt::format("device '{}' could not build kernel '{}' (vkCreateComputePipelines: {}); check the "
                      "features it needs against `brdfgen devices`",
                      ctx_->probe.info.name, label_, resultString(r)));
    pipeline_ = UniquePipeline(dev, pipeline);
    ctx_->cacheDirty = true;

    // One set per slot binds its (input, output); time() binds (dummy, scratch), so
    // switching between them never rewrites a descriptor.
    constexpr uint32_t kSets = kSlots + 1;
    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2 * kSets};
    descriptorPool_ =
        make<UniqueDescriptorPool>(dev, vkCreateDescriptorPool,
                                   VkDescriptorPoolCreateInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                                              .maxSets = kSets,
                                                              .poolSizeCount = 1,
                                                              .pPoolSizes = &poolSize},
                                   "vkCreateDescriptorPool");
    VkDescriptorSetLayout layouts[kSets];
    for (auto& l : layouts) l = ctx_->setLayout.get();
    VkDescriptorSet sets[kSets];
    const VkDescriptorSetAllocateInfo setInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                              .descriptorPool = descriptorPool_.get(),
                                              .descriptorSetCount = kSets,
                                              .pSetLayouts = layouts};
    check(vkAllocateDescriptorSets(dev, &setInfo, sets), "vkAllocateDescriptorSets", label_);
    for (unsigned k = 0; k < kSlots; ++k) slots_[k].set = sets[k];
    timeSet_ = sets[kSlots];

    if (timed()) reserveQueries(2);

    // Slot 0 is what run/mapInput/runMapped use; the others get memory when first mapped.
    slots_[0].input.reserve(*ctx_, 0, label_);
    slots_[0].output.reserve(*ctx_, 0, label_);
    dummy_.reserve(*ctx_, 0, label_);
    writeSet(slots_[0].set, slots_[0].input.get(), slots_[0].output.get());
  }

  double run(std::span<const float> input, std::span<float> output, uint32_t count, uint32_t seed) override {
    if (!input.empty()) std::memcpy(mapInput(input.size()).data(), input.data(), input.size_bytes());
    double ns = 0;
    const auto out = runMapped(count, output.size(), ns, seed);
    if (!output.empty()) std::memcpy(output.data(), out.data(), output.size_bytes());
    return ns;
  }

  std::span<float> mapInput(size_t floats) override { return mapInputSlot(0, floats); }

  std::span<const float> runMapped(uint32_t count, size_t outputFloats, double& deviceNs, uint32_t seed) override {
    return runSlot(0, count, outputFloats, deviceNs, seed);
  }

  unsigned slots() const override { return kSlots; }

  std::span<float> mapInputSlot(unsigned slot, size_t floats) override {
    Slot& s = slots_.at(slot);
    s.inputMoved = s.input.reserve(*ctx_, floats * sizeof(float), label_) || s.inputMoved;
    return {static_cast<float*>(s.input.data()), floats};
  }

  std::span<const float> runMappedSlot(unsigned slot, uint32_t count, size_t outputFloats, double& deviceNs) override {
    return runSlot(slot, count, outputFloats, deviceNs, 0);
  }

  std::vector<double> time(uint32_t count, uint32_t outputFloats, int repeats, uint32_t seed) override {
    if (repeats <= 0) return {};
    checkCount(count);
    if (scratch_.reserve(*ctx_, VkDeviceSize(outputFloats) * sizeof(float), label_))
      writeSet(timeSet_, dummy_.get(), scratch_.get());
    const uint32_t n = static_cast<uint32_t>(repeats);
    if (timed()) reserveQueries(2 * n);

    begin(timeSet_, timed() ? 2 * n : 0);
    for (uint32_t k = 0; k < n; ++k) {
      // Serialise the dispatches so each timestamp pair brackets exactly one of them.
      if (k > 0) barrier(VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
      timestamp(2 * k);
      dispatch(count, seed);
      timestamp(2 * k + 1);
    }
    commands_.submitAndWait();
    return timed() ? readTimes(n) : std::vector<double>(n, -1.0);
  }

 private:
  // Each slot has its own input and output buffers and descriptor set; one command buffer,
  // fence and query pool serve them all, since a run submits and waits before it returns.
  static constexpr unsigned kSlots = 3;
  struct Slot {
    Buffer input{BufferUse::Upload};
    Buffer output{BufferUse::Readback};
    bool inputMoved = false;  // mapInputSlot grew the input buffer: rewrite the set
    VkDescriptorSet set = VK_NULL_HANDLE;
  };

  std::span<const float> runSlot(unsigned slot, uint32_t count, size_t outputFloats, double& deviceNs, uint32_t seed) {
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
    commands_.submitAndWait();
    deviceNs = timed() ? readTimes(1)[0] : -1.0;
    return {static_cast<const float*>(s.output.data()), outputFloats};
  }

  bool timed() const { return ctx_->timestampBits > 0; }

  uint64_t groupsFor(uint32_t count) const { return (uint64_t(count) + localSizeX_ - 1) / localSizeX_; }

  void checkCount(uint32_t count) const {
    const uint32_t maxGroups = ctx_->limits().maxComputeWorkGroupCount[0];
    if (!pushBase_ && groupsFor(count) > maxGroups)
      throw UserError(
          fmt::format("kernel '{}' cannot run {} invocations on device '{}' in one dispatch (at most {}); "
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
        VkQueryPoolCreateInfo{
            .sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO, .queryType = VK_QUERY_TYPE_TIMESTAMP, .queryCount = n},
        "vkCreateQueryPool");
    queryCapacity_ = n;
  }

  // Re-recording is a handful of commands, far cheaper than the dispatch, and keeps one
  // code path for every count and seed.
  void begin(VkDescriptorSet set, uint32_t queries) {
    const VkCommandBuffer cmd = commands_.begin();
    if (queries > 0) vkCmdResetQueryPool(cmd, queries_.get(), 0, queries);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, ctx_->layout.get(), 0, 1, &set, 0, nullptr);
  }

  // At the compute stage on both ends: the start waits for earlier dispatches to finish,
  // the end for this one.
  void timestamp(uint32_t query) {
    if (timed()) vkCmdWriteTimestamp(commands_.get(), VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, queries_.get(), query);
  }

  // One logical dispatch; split when it needs more groups than the device takes at once.
  // The pieces write disjoint ranges, so they need no barrier between them.
  void dispatch(uint32_t count, uint32_t seed) {
    const uint64_t groups = groupsFor(count);
    const uint32_t maxGroups = ctx_->limits().maxComputeWorkGroupCount[0];
    for (uint64_t first = 0; first < groups; first += maxGroups) {
      const PushConstants push{count, seed, static_cast<uint32_t>(first * localSizeX_)};
      vkCmdPushConstants(commands_.get(), ctx_->layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
      vkCmdDispatch(commands_.get(), static_cast<uint32_t>(std::min<uint64_t>(maxGroups, groups - first)), 1, 1);
    }
  }

  void barrier(VkPipelineStageFlags dstStage, VkAccessFlags dstAccess) {
    const VkMemoryBarrier b{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER,
                            .srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT,
                            .dstAccessMask = dstAccess};
    vkCmdPipelineBarrier(commands_.get(), VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, dstStage, 0, 1, &b, 0, nullptr, 0,
                         nullptr);
  }

  std::vector<double> readTimes(uint32_t pairs) {
    ticks_.resize(2 * size_t(pairs));
    check(vkGetQueryPoolResults(ctx_->device.get(), queries_.get(), 0, 2 * pairs, ticks_.size() * sizeof(uint64_t),
                                ticks_.data(), sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
          "vkGetQueryPoolResults", label_);
    const uint32_t bits = ctx_->timestampBits;
    const uint64_t mask = bits >= 64 ? ~uint64_t(0) : (uint64_t(1) << bits) - 1;  // wraps
    const double period = ctx_->limits().timestampPeriod;
    std::vector<double> ns(pairs);
    for (uint32_t k = 0; k < pairs; ++k) ns[k] = double((ticks_[2 * k + 1] - ticks_[2 * k]) & mask) * period;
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
  CommandBuffer commands_;
  UniqueQueryPool queries_;
  uint32_t queryCapacity_ = 0;
  std::vector<uint64_t> ticks_;
  std::array<Slot, kSlots> slots_;
  Buffer dummy_{BufferUse::Upload};  // time() has no input but binding 0 must be valid
  Buffer scratch_{BufferUse::Scratch};
};

class VulkanBackend final : public Backend {
 public:
  explicit VulkanBackend(std::shared_ptr<Context> ctx) : ctx_(std::move(ctx)) {}
  ~VulkanBackend() override { ctx_->saveCache(this); }

  const DeviceInfo& device() const override { return ctx_->probe.info; }
  const std::shared_ptr<Context>& context() const { return ctx_; }  // for vulkanContextOf

  std::unique_ptr<Program> load(const KernelSource& kernel) override {
    const DeviceInfo& info = ctx_->probe.info;
    if (kernel.usesFloat16 && !info.shaderFloat16)
      throw UserError(
          fmt::format("device '{}' has no shaderFloat16; fp16 variants need it (pick another device or "
                      "drop the fp16 variants)",
                      info.name));
    const VkPhysicalDeviceLimits& limits = ctx_->limits();
    const uint32_t maxLocal = std::min(limits.maxComputeWorkGroupSize[0], limits.maxComputeWorkGroupInvocations);
    if (kernel.localSizeX == 0 || kernel.localSizeX > maxLocal)
      throw UserError(
          fmt::format("kernel '{}' has local size {} but device '{}' allows 1..{}; "
                      "regenerate it with a smaller local size",
                      kernel.label, kernel.localSizeX, info.name, maxLocal));
    const ComputeKernelFacts facts = computeKernelFacts(kernel.spirv, kernel.label);
    if (facts.localSizeX && *facts.localSizeX != kernel.localSizeX)
      throw UserError(fmt::format("kernel '{}' declares local_size_x = {} but its KernelSource says {}; regenerate it",
                                  kernel.label, *facts.localSizeX, kernel.localSizeX));
    return std::make_unique<VulkanProgram>(ctx_, kernel, facts.pushBase);
  }

 private:
  std::shared_ptr<Context> ctx_;
};

}  // namespace

void setPipelineCacheDir(std::optional<std::string> dir) { vk::setCacheDir(std::move(dir)); }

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
std::shared_ptr<Context> vulkanContextOf(Backend& backend) {
  auto* vulkan = dynamic_cast<VulkanBackend*>(&backend);
  return vulkan ? vulkan->context() : nullptr;
}

}  // namespace brdfgen::backends
