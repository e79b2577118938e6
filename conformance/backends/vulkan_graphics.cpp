// The graphics path on a device openVulkan opened: a render pass with float colour
// targets, one pipeline (full-screen triangle, no vertex input), a mapped storage buffer
// for the fragment shader's input and a readback buffer per target.
#include "conformance/backends/vulkan_graphics.h"

#include <fmt/format.h>
#include <vulkan/vulkan.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "conformance/backends/vulkan/vk_core.h"
#include "conformance/backends/vulkan_device.h"
#include "model/error.h"

#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace brdfgen::backends {
namespace {

constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkDeviceSize kPixelBytes = 16;

using vk::check;
using vk::Owned;

using UBuffer = Owned<VkBuffer, vkDestroyBuffer>;
using UMemory = Owned<VkDeviceMemory, vkFreeMemory>;
using UImage = Owned<VkImage, vkDestroyImage>;
using UView = Owned<VkImageView, vkDestroyImageView>;
using UShader = Owned<VkShaderModule, vkDestroyShaderModule>;
using UPipeline = Owned<VkPipeline, vkDestroyPipeline>;
using ULayout = Owned<VkPipelineLayout, vkDestroyPipelineLayout>;
using USetLayout = Owned<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using UPool = Owned<VkDescriptorPool, vkDestroyDescriptorPool>;
using URenderPass = Owned<VkRenderPass, vkDestroyRenderPass>;
using UFramebuffer = Owned<VkFramebuffer, vkDestroyFramebuffer>;
using UCommandPool = Owned<VkCommandPool, vkDestroyCommandPool>;
using UFence = Owned<VkFence, vkDestroyFence>;

using vk::make;

VulkanDeviceView viewOf(Backend& backend) {
  auto view = vulkanDeviceOf(backend);
  if (!view)
    throw UserError(
        fmt::format("the fragment stage and `render` run on Vulkan only, not on the {} backend; "
                    "use --backend vulkan",
                    backend.device().backend));
  return *view;
}

// Why this device cannot run the graphics path, or "".
std::string whyNoGraphics(const VulkanDeviceView& v) {
  if (!(v.queueFlags & VK_QUEUE_GRAPHICS_BIT))
    return fmt::format(
        "device '{}' was opened on a queue without graphics; pick a device with a graphics queue "
        "(`brdfgen devices`)",
        v.info->name);
  VkFormatProperties fp;
  vkGetPhysicalDeviceFormatProperties(v.physical, kFormat, &fp);
  if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT))
    return fmt::format("device '{}' cannot render to R32G32B32A32_SFLOAT; pick another device (`brdfgen devices`)",
                       v.info->name);
  return "";
}

// A buffer with host-visible memory, mapped for its life.
class MappedBuffer {
 public:
  explicit MappedBuffer(VkBufferUsageFlags usage, VkMemoryPropertyFlags prefer) : usage_(usage), prefer_(prefer) {}
  // True when the VkBuffer changed (descriptors must be rewritten). Device must be idle.
  bool reserve(const VulkanDeviceView& v, VkDeviceSize bytes, const std::string& label) {
    bytes = std::max<VkDeviceSize>(bytes, 256);
    if (bytes <= size_) return false;
    const VkDeviceSize size = std::max(bytes, size_ * 2);
    buffer_.reset();
    memory_.reset();
    mapped_ = nullptr;
    size_ = 0;
    buffer_ = make<UBuffer>(v.device, vkCreateBuffer,
                            VkBufferCreateInfo{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                                               .size = size,
                                               .usage = usage_,
                                               .sharingMode = VK_SHARING_MODE_EXCLUSIVE},
                            "vkCreateBuffer", label);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(v.device, buffer_.get(), &req);
    const uint32_t type = v.findMemoryType(
        req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, prefer_);
    memory_ = make<UMemory>(
        v.device, vkAllocateMemory,
        VkMemoryAllocateInfo{
            .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, .allocationSize = req.size, .memoryTypeIndex = type},
        "vkAllocateMemory", label);
    check(vkBindBufferMemory(v.device, buffer_.get(), memory_.get(), 0), "vkBindBufferMemory", label);
    check(vkMapMemory(v.device, memory_.get(), 0, VK_WHOLE_SIZE, 0, &mapped_), "vkMapMemory", label);
    size_ = size;
    return true;
  }
  VkBuffer get() const { return buffer_.get(); }
  void* data() const { return mapped_; }

 private:
  VkBufferUsageFlags usage_;
  VkMemoryPropertyFlags prefer_;
  UMemory memory_;  // outlives the buffer
  UBuffer buffer_;
  void* mapped_ = nullptr;
  VkDeviceSize size_ = 0;
};

class VulkanGraphicsProgram final : public GraphicsProgram {
 public:
  VulkanGraphicsProgram(VulkanDeviceView view, const GraphicsSource& src)
      : v_(std::move(view)), label_(src.label), targets_(src.colourTargets), pushBytes_(src.pushBytes) {
    VkDevice dev = v_.device;
    if (targets_ == 0 || targets_ > v_.props->limits.maxColorAttachments)
      throw UserError(fmt::format("graphics program '{}' wants {} colour targets; device '{}' has 1..{}", label_,
                                  targets_, v_.info->name, v_.props->limits.maxColorAttachments));
    if (pushBytes_ % 4 || pushBytes_ > 128 || pushBytes_ > v_.props->limits.maxPushConstantsSize)
      throw UserError(fmt::format("graphics program '{}' has a {}-byte push block; at most 128, a multiple of 4",
                                  label_, pushBytes_));

    const VkDescriptorSetLayoutBinding binding{.binding = 0,
                                               .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                               .descriptorCount = 1,
                                               .stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT};
    setLayout_ = make<USetLayout>(
        dev, vkCreateDescriptorSetLayout,
        VkDescriptorSetLayoutCreateInfo{
            .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO, .bindingCount = 1, .pBindings = &binding},
        "vkCreateDescriptorSetLayout", label_);
    const VkPushConstantRange push{.stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT, .size = pushBytes_};
    const VkDescriptorSetLayout set = setLayout_.get();
    layout_ = make<ULayout>(dev, vkCreatePipelineLayout,
                            VkPipelineLayoutCreateInfo{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                                       .setLayoutCount = 1,
                                                       .pSetLayouts = &set,
                                                       .pushConstantRangeCount = pushBytes_ ? 1u : 0u,
                                                       .pPushConstantRanges = &push},
                            "vkCreatePipelineLayout", label_);

    // The targets end in TRANSFER_SRC for the copy to the readback buffer.
    std::vector<VkAttachmentDescription> attachments(
        targets_, VkAttachmentDescription{.format = kFormat,
                                          .samples = VK_SAMPLE_COUNT_1_BIT,
                                          .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                          .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                          .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                          .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                          .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
                                          .finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL});
    std::vector<VkAttachmentReference> refs(targets_);
    for (uint32_t t = 0; t < targets_; ++t) refs[t] = {t, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    const VkSubpassDescription subpass{.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS,
                                       .colorAttachmentCount = targets_,
                                       .pColorAttachments = refs.data()};
    const VkSubpassDependency after{.srcSubpass = 0,
                                    .dstSubpass = VK_SUBPASS_EXTERNAL,
                                    .srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                    .dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT,
                                    .srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                                    .dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT};
    renderPass_ = make<URenderPass>(dev, vkCreateRenderPass,
                                    VkRenderPassCreateInfo{.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO,
                                                           .attachmentCount = targets_,
                                                           .pAttachments = attachments.data(),
                                                           .subpassCount = 1,
                                                           .pSubpasses = &subpass,
                                                           .dependencyCount = 1,
                                                           .pDependencies = &after},
                                    "vkCreateRenderPass", label_);
    createPipeline(src);

    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1};
    pool_ = make<UPool>(dev, vkCreateDescriptorPool,
                        VkDescriptorPoolCreateInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                                   .maxSets = 1,
                                                   .poolSizeCount = 1,
                                                   .pPoolSizes = &poolSize},
                        "vkCreateDescriptorPool", label_);
    const VkDescriptorSetAllocateInfo setInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                              .descriptorPool = pool_.get(),
                                              .descriptorSetCount = 1,
                                              .pSetLayouts = &set};
    check(vkAllocateDescriptorSets(dev, &setInfo, &set_), "vkAllocateDescriptorSets", label_);
    commandPool_ = make<UCommandPool>(dev, vkCreateCommandPool,
                                      VkCommandPoolCreateInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                                              .flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
                                                              .queueFamilyIndex = v_.queueFamily},
                                      "vkCreateCommandPool", label_);
    const VkCommandBufferAllocateInfo commandInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                                  .commandPool = commandPool_.get(),
                                                  .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                                  .commandBufferCount = 1};
    check(vkAllocateCommandBuffers(dev, &commandInfo, &commands_), "vkAllocateCommandBuffers", label_);
    fence_ = make<UFence>(dev, vkCreateFence, VkFenceCreateInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO},
                          "vkCreateFence", label_);
    input_.reserve(v_, 0, label_);
    writeSet();
  }

  ~VulkanGraphicsProgram() override {
    // Buffers and images are destroyed after this; the device must be done with them (an
    // abandoned device destroys nothing, so it is not waited for; nor longer than the watchdog).
    if (submitted_ && !vk::abandoned())
      vkWaitForFences(v_.device, 1, &fenceHandle_, VK_TRUE, static_cast<uint64_t>(deviceTimeout() * 1e9));
  }

  const DeviceInfo& device() const override { return *v_.info; }

  std::span<float> mapInput(size_t floats) override {
    if (input_.reserve(v_, floats * sizeof(float), label_)) writeSet();
    return {static_cast<float*>(input_.data()), floats};
  }

  std::vector<std::span<const float>> draw(uint32_t width, uint32_t height, std::span<const std::byte> push) override {
    if (push.size() != pushBytes_)
      throw std::logic_error(
          fmt::format("'{}': push block of {} bytes, the program declares {}", label_, push.size(), pushBytes_));
    const VkPhysicalDeviceLimits& lim = v_.props->limits;
    const uint32_t maxW = std::min(lim.maxFramebufferWidth, lim.maxImageDimension2D);
    const uint32_t maxH = std::min(lim.maxFramebufferHeight, lim.maxImageDimension2D);
    if (width == 0 || height == 0 || width > maxW || height > maxH)
      throw UserError(fmt::format("cannot draw {}x{} pixels on device '{}' (at most {}x{}); draw a smaller image",
                                  width, height, v_.info->name, maxW, maxH));
    if (width != width_ || height != height_) resize(width, height);

    check(vkResetCommandPool(v_.device, commandPool_.get(), 0), "vkResetCommandPool", label_);
    const VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                         .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    check(vkBeginCommandBuffer(commands_, &begin), "vkBeginCommandBuffer", label_);
    // Cleared to NaN-free zero: a pixel the triangle misses would read as black, not garbage.
    std::vector<VkClearValue> clears(targets_, VkClearValue{.color = {.float32 = {0, 0, 0, 0}}});
    const VkRenderPassBeginInfo pass{.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO,
                                     .renderPass = renderPass_.get(),
                                     .framebuffer = framebuffer_.get(),
                                     .renderArea = {{0, 0}, {width, height}},
                                     .clearValueCount = targets_,
                                     .pClearValues = clears.data()};
    vkCmdBeginRenderPass(commands_, &pass, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(commands_, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    vkCmdBindDescriptorSets(commands_, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set_, 0, nullptr);
    if (pushBytes_)
      vkCmdPushConstants(commands_, layout_.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, pushBytes_, push.data());
    const VkViewport viewport{0, 0, float(width), float(height), 0, 1};
    const VkRect2D scissor{{0, 0}, {width, height}};
    vkCmdSetViewport(commands_, 0, 1, &viewport);
    vkCmdSetScissor(commands_, 0, 1, &scissor);
    vkCmdDraw(commands_, 3, 1, 0, 0);
    vkCmdEndRenderPass(commands_);
    const VkDeviceSize targetBytes = VkDeviceSize(width) * height * kPixelBytes;
    for (uint32_t t = 0; t < targets_; ++t) {
      const VkBufferImageCopy region{.bufferOffset = t * targetBytes,
                                     .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                     .imageExtent = {width, height, 1}};
      vkCmdCopyImageToBuffer(commands_, images_[t].get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.get(), 1,
                             &region);
    }
    const VkMemoryBarrier toHost{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER,
                                 .srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT,
                                 .dstAccessMask = VK_ACCESS_HOST_READ_BIT};
    vkCmdPipelineBarrier(commands_, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &toHost, 0,
                         nullptr, 0, nullptr);
    check(vkEndCommandBuffer(commands_), "vkEndCommandBuffer", label_);
    submitAndWait();

    std::vector<std::span<const float>> out;
    const size_t floats = size_t(width) * height * 4;
    for (uint32_t t = 0; t < targets_; ++t)
      out.emplace_back(static_cast<const float*>(readback_.data()) + t * floats, floats);
    return out;
  }

 private:
  void createPipeline(const GraphicsSource& src) {
    VkDevice dev = v_.device;
    const auto module = [&](const std::vector<uint32_t>& words, const char* stage) {
      VkShaderModule m = VK_NULL_HANDLE;
      const VkShaderModuleCreateInfo info{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                          .codeSize = words.size() * sizeof(uint32_t),
                                          .pCode = words.data()};
      if (words.empty() || vkCreateShaderModule(dev, &info, nullptr, &m) != VK_SUCCESS)
        throw UserError(
            fmt::format("the {} shader of '{}' was rejected by vkCreateShaderModule; regenerate it", stage, label_));
      return UShader(dev, m);
    };
    const UShader vs = module(src.vertexSpirv, "vertex"), fs = module(src.fragmentSpirv, "fragment");
    // Built on the watchdog's thread from copies of the handles (vk_core.h).
    const auto create = [dev, cache = v_.cache, vsModule = vs.get(), fsModule = fs.get(), targets = targets_,
                         layout = layout_.get(), renderPass = renderPass_.get()](VkPipeline* out) {
      const VkPipelineShaderStageCreateInfo stages[2] = {{.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                                                          .stage = VK_SHADER_STAGE_VERTEX_BIT,
                                                          .module = vsModule,
                                                          .pName = "main"},
                                                         {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                                                          .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
                                                          .module = fsModule,
                                                          .pName = "main"}};
      const VkPipelineVertexInputStateCreateInfo vertexInput{
          .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
      const VkPipelineInputAssemblyStateCreateInfo assembly{
          .sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
          .topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST};
      const VkPipelineViewportStateCreateInfo viewport{
          .sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO, .viewportCount = 1, .scissorCount = 1};
      const VkPipelineRasterizationStateCreateInfo raster{
          .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
          .polygonMode = VK_POLYGON_MODE_FILL,
          .cullMode = VK_CULL_MODE_NONE,
          .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
          .lineWidth = 1.0f};
      const VkPipelineMultisampleStateCreateInfo multisample{
          .sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
          .rasterizationSamples = VK_SAMPLE_COUNT_1_BIT};
      const std::vector<VkPipelineColorBlendAttachmentState> blend(
          targets,
          VkPipelineColorBlendAttachmentState{.blendEnable = VK_FALSE,
                                              .colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                                                VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT});
      const VkPipelineColorBlendStateCreateInfo colour{
          .sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
          .attachmentCount = targets,
          .pAttachments = blend.data()};
      const VkDynamicState dynamics[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
      const VkPipelineDynamicStateCreateInfo dynamic{.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
                                                     .dynamicStateCount = 2,
                                                     .pDynamicStates = dynamics};
      const VkGraphicsPipelineCreateInfo info{.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                              .stageCount = 2,
                                              .pStages = stages,
                                              .pVertexInputState = &vertexInput,
                                              .pInputAssemblyState = &assembly,
                                              .pViewportState = &viewport,
                                              .pRasterizationState = &raster,
                                              .pMultisampleState = &multisample,
                                              .pColorBlendState = &colour,
                                              .pDynamicState = &dynamic,
                                              .layout = layout,
                                              .renderPass = renderPass,
                                              .subpass = 0,
                                              .basePipelineIndex = -1};
      return vkCreateGraphicsPipelines(dev, cache, 1, &info, nullptr, out);
    };
    VkPipeline pipeline = VK_NULL_HANDLE;
    if (VkResult r = vk::createPipelineWithWatchdog(create, pipeline, label_, v_.info->name); r != VK_SUCCESS)
      throw UserError(
          fmt::format("device '{}' could not build the graphics pipeline of '{}' "
                      "(vkCreateGraphicsPipelines: VkResult {}); check its features with `brdfgen devices`",
                      v_.info->name, label_, static_cast<int>(r)));
    pipeline_ = UPipeline(dev, pipeline);
    if (v_.cacheDirty) *v_.cacheDirty = true;
  }

  void writeSet() {
    const VkDescriptorBufferInfo buffer{input_.get(), 0, VK_WHOLE_SIZE};
    const VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                     .dstSet = set_,
                                     .dstBinding = 0,
                                     .descriptorCount = 1,
                                     .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                     .pBufferInfo = &buffer};
    vkUpdateDescriptorSets(v_.device, 1, &write, 0, nullptr);
  }

  void resize(uint32_t width, uint32_t height) {
    VkDevice dev = v_.device;
    framebuffer_.reset();
    views_.clear();
    images_.clear();
    imageMemory_.clear();
    std::vector<VkImageView> views;
    for (uint32_t t = 0; t < targets_; ++t) {
      images_.push_back(
          make<UImage>(dev, vkCreateImage,
                       VkImageCreateInfo{.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
                                         .imageType = VK_IMAGE_TYPE_2D,
                                         .format = kFormat,
                                         .extent = {width, height, 1},
                                         .mipLevels = 1,
                                         .arrayLayers = 1,
                                         .samples = VK_SAMPLE_COUNT_1_BIT,
                                         .tiling = VK_IMAGE_TILING_OPTIMAL,
                                         .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                         .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
                                         .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED},
                       "vkCreateImage", label_));
      VkMemoryRequirements req;
      vkGetImageMemoryRequirements(dev, images_.back().get(), &req);
      imageMemory_.push_back(make<UMemory>(
          dev, vkAllocateMemory,
          VkMemoryAllocateInfo{
              .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
              .allocationSize = req.size,
              .memoryTypeIndex = v_.findMemoryType(req.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)},
          "vkAllocateMemory", label_));
      check(vkBindImageMemory(dev, images_.back().get(), imageMemory_.back().get(), 0), "vkBindImageMemory", label_);
      views_.push_back(make<UView>(dev, vkCreateImageView,
                                   VkImageViewCreateInfo{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                                                         .image = images_.back().get(),
                                                         .viewType = VK_IMAGE_VIEW_TYPE_2D,
                                                         .format = kFormat,
                                                         .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}},
                                   "vkCreateImageView", label_));
      views.push_back(views_.back().get());
    }
    framebuffer_ = make<UFramebuffer>(dev, vkCreateFramebuffer,
                                      VkFramebufferCreateInfo{.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO,
                                                              .renderPass = renderPass_.get(),
                                                              .attachmentCount = targets_,
                                                              .pAttachments = views.data(),
                                                              .width = width,
                                                              .height = height,
                                                              .layers = 1},
                                      "vkCreateFramebuffer", label_);
    readback_.reserve(v_, VkDeviceSize(width) * height * kPixelBytes * targets_, label_);
    width_ = width;
    height_ = height;
  }

  void submitAndWait() {
    vk::failIfAbandoned(v_.info->name, label_);
    fenceHandle_ = fence_.get();
    check(vkResetFences(v_.device, 1, &fenceHandle_), "vkResetFences", label_);
    const VkSubmitInfo submit{
        .sType = VK_STRUCTURE_TYPE_SUBMIT_INFO, .commandBufferCount = 1, .pCommandBuffers = &commands_};
    {
      std::lock_guard lock(*v_.queueMutex);
      check(vkQueueSubmit(v_.queue, 1, &submit, fenceHandle_), "vkQueueSubmit", label_);
    }
    submitted_ = true;
    // The compute backend's watchdog: a fragment shader that does not end fails the run.
    vk::waitWithWatchdog(v_.device, fenceHandle_, label_, v_.info->name);
    submitted_ = false;
  }

  VulkanDeviceView v_;  // first: keeps the device alive for every handle below
  std::string label_;
  uint32_t targets_, pushBytes_;
  USetLayout setLayout_;
  ULayout layout_;
  URenderPass renderPass_;
  UPipeline pipeline_;
  UPool pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  UCommandPool commandPool_;
  VkCommandBuffer commands_ = VK_NULL_HANDLE;
  UFence fence_;
  VkFence fenceHandle_ = VK_NULL_HANDLE;
  bool submitted_ = false;
  MappedBuffer input_{VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, 0};
  MappedBuffer readback_{VK_BUFFER_USAGE_TRANSFER_DST_BIT, VK_MEMORY_PROPERTY_HOST_CACHED_BIT};
  std::vector<UMemory> imageMemory_;  // outlives the images
  std::vector<UImage> images_;
  std::vector<UView> views_;
  UFramebuffer framebuffer_;
  uint32_t width_ = 0, height_ = 0;
};

// One vector per pixel of a kFragmentCheckWidth-wide target.
class FragmentCheckProgram final : public Program {
 public:
  explicit FragmentCheckProgram(std::unique_ptr<GraphicsProgram> g) : g_(std::move(g)) {}

  std::span<float> mapInput(size_t floats) override { return g_->mapInput(floats); }

  std::span<const float> runMapped(uint32_t count, size_t outputFloats, double& deviceNs, uint32_t) override {
    deviceNs = -1;
    out_.assign(outputFloats, 0.0f);
    if (count == 0) return out_;
    const uint32_t width = std::min(count, kFragmentCheckWidth);
    const uint32_t height = (count + width - 1) / width;
    const uint32_t push[4] = {count, width, 0, 0};
    const auto pixels = g_->draw(width, height, std::as_bytes(std::span(push)))[0];
    const size_t per = count ? outputFloats / count : 0;  // 3 for the check kernel
    for (size_t i = 0; i < count; ++i)
      for (size_t c = 0; c < per && c < 4; ++c) out_[i * per + c] = pixels[i * 4 + c];
    return out_;
  }

  double run(std::span<const float> input, std::span<float> output, uint32_t count, uint32_t seed) override {
    std::span<float> in = mapInput(input.size());
    if (!input.empty()) std::memcpy(in.data(), input.data(), input.size_bytes());
    double ns = 0;
    const auto out = runMapped(count, output.size(), ns, seed);
    std::copy(out.begin(), out.end(), output.begin());
    return ns;
  }

  std::vector<double> time(uint32_t, uint32_t, int, uint32_t) override {
    throw UserError("the fragment stage is not timed; time kernels with the compute stage");
  }

 private:
  std::unique_ptr<GraphicsProgram> g_;
  std::vector<float> out_;
};

}  // namespace

std::unique_ptr<GraphicsProgram> loadGraphics(Backend& backend, const GraphicsSource& source) {
  VulkanDeviceView view = viewOf(backend);
  if (const std::string why = whyNoGraphics(view); !why.empty()) throw UserError(why);
  if (source.usesFloat16 && !view.info->shaderFloat16)
    throw UserError(
        fmt::format("device '{}' has no shaderFloat16; fp16 variants need it (pick another device or "
                    "drop the fp16 variants)",
                    view.info->name));
  return std::make_unique<VulkanGraphicsProgram>(std::move(view), source);
}

uint32_t maxGraphicsExtent(Backend& backend) {
  const VulkanDeviceView view = viewOf(backend);
  const VkPhysicalDeviceLimits& l = view.props->limits;
  return std::min({l.maxFramebufferWidth, l.maxFramebufferHeight, l.maxImageDimension2D});
}

std::unique_ptr<Program> fragmentCheckProgram(Backend& backend, const GraphicsSource& source) {
  return std::make_unique<FragmentCheckProgram>(loadGraphics(backend, source));
}

}  // namespace brdfgen::backends
