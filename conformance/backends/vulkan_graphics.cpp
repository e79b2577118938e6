// The graphics path on a device openVulkan opened (its vk::Context): a render pass with
// float colour targets, one pipeline (full-screen triangle, no vertex input), a mapped
// storage buffer for the fragment shader's input and one readback buffer for the targets.
// The buffers, targets, render pass and submit are backends/vulkan/'s.
#include "conformance/backends/vulkan_graphics.h"

#include <fmt/format.h>
#include <vulkan/vulkan.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <utility>

#include "conformance/backends/vulkan/buffer.h"
#include "conformance/backends/vulkan/colour_target.h"
#include "conformance/backends/vulkan/command_buffer.h"
#include "conformance/backends/vulkan/context.h"
#include "conformance/backends/vulkan/render_pass.h"
#include "conformance/backends/vulkan/vk_core.h"
#include "conformance/backends/vulkan_device.h"
#include "model/error.h"

#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace brdfgen::backends {
namespace {

constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkDeviceSize kPixelBytes = 16;

using vk::check;
using vk::make;

std::shared_ptr<vk::Context> contextOf(Backend& backend) {
  std::shared_ptr<vk::Context> ctx = vulkanContextOf(backend);
  if (!ctx)
    throw UserError(
        fmt::format("the fragment stage and `render` run on Vulkan only, not on the {} backend; "
                    "use --backend vulkan",
                    backend.device().backend));
  return ctx;
}

// Why this device cannot run the graphics path, or "".
std::string whyNoGraphics(const vk::Context& ctx) {
  if (!(ctx.queueFlags & VK_QUEUE_GRAPHICS_BIT))
    return fmt::format(
        "device '{}' was opened on a queue without graphics; pick a device with a graphics queue "
        "(`brdfgen devices`)",
        ctx.probe.info.name);
  VkFormatProperties fp;
  vkGetPhysicalDeviceFormatProperties(ctx.probe.handle, kFormat, &fp);
  if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT))
    return fmt::format("device '{}' cannot render to R32G32B32A32_SFLOAT; pick another device (`brdfgen devices`)",
                       ctx.probe.info.name);
  return "";
}

class VulkanGraphicsProgram final : public GraphicsProgram {
 public:
  VulkanGraphicsProgram(std::shared_ptr<vk::Context> ctx, const GraphicsSource& src)
      : ctx_(std::move(ctx)),
        label_(src.label),
        targets_(src.colourTargets),
        pushBytes_(src.pushBytes),
        commands_(*ctx_, label_) {
    VkDevice dev = ctx_->device.get();
    const VkPhysicalDeviceLimits& lim = ctx_->limits();
    if (targets_ == 0 || targets_ > lim.maxColorAttachments)
      throw UserError(fmt::format("graphics program '{}' wants {} colour targets; device '{}' has 1..{}", label_,
                                  targets_, ctx_->probe.info.name, lim.maxColorAttachments));
    if (pushBytes_ % 4 || pushBytes_ > 128 || pushBytes_ > lim.maxPushConstantsSize)
      throw UserError(fmt::format("graphics program '{}' has a {}-byte push block; at most 128, a multiple of 4",
                                  label_, pushBytes_));

    const VkDescriptorSetLayoutBinding binding{.binding = 0,
                                               .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                               .descriptorCount = 1,
                                               .stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT};
    setLayout_ = make<vk::UniqueSetLayout>(
        dev, vkCreateDescriptorSetLayout,
        VkDescriptorSetLayoutCreateInfo{
            .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO, .bindingCount = 1, .pBindings = &binding},
        "vkCreateDescriptorSetLayout", label_);
    const VkPushConstantRange push{.stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT, .size = pushBytes_};
    const VkDescriptorSetLayout set = setLayout_.get();
    layout_ = make<vk::UniquePipelineLayout>(
        dev, vkCreatePipelineLayout,
        VkPipelineLayoutCreateInfo{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                   .setLayoutCount = 1,
                                   .pSetLayouts = &set,
                                   .pushConstantRangeCount = pushBytes_ ? 1u : 0u,
                                   .pPushConstantRanges = &push},
        "vkCreatePipelineLayout", label_);
    renderPass_ = vk::makeReadbackRenderPass(dev, kFormat, targets_, label_);
    createPipeline(src);

    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1};
    pool_ = make<vk::UniqueDescriptorPool>(
        dev, vkCreateDescriptorPool,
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
    input_.reserve(*ctx_, 0, label_);
    writeSet();
  }

  // Buffers and images are destroyed after this; the device must be done with them.
  ~VulkanGraphicsProgram() override { commands_.waitIfPending(); }

  const DeviceInfo& device() const override { return ctx_->probe.info; }

  std::span<float> mapInput(size_t floats) override {
    if (input_.reserve(*ctx_, floats * sizeof(float), label_)) writeSet();
    return {static_cast<float*>(input_.data()), floats};
  }

  std::vector<std::span<const float>> draw(uint32_t width, uint32_t height, std::span<const std::byte> push) override {
    if (push.size() != pushBytes_)
      throw std::logic_error(
          fmt::format("'{}': push block of {} bytes, the program declares {}", label_, push.size(), pushBytes_));
    const VkPhysicalDeviceLimits& lim = ctx_->limits();
    const uint32_t maxW = std::min(lim.maxFramebufferWidth, lim.maxImageDimension2D);
    const uint32_t maxH = std::min(lim.maxFramebufferHeight, lim.maxImageDimension2D);
    if (width == 0 || height == 0 || width > maxW || height > maxH)
      throw UserError(fmt::format("cannot draw {}x{} pixels on device '{}' (at most {}x{}); draw a smaller image",
                                  width, height, ctx_->probe.info.name, maxW, maxH));
    if (width != width_ || height != height_) resize(width, height);

    const VkCommandBuffer cmd = commands_.begin();
    // Cleared to NaN-free zero: a pixel the triangle misses would read as black, not garbage.
    std::vector<VkClearValue> clears(targets_, VkClearValue{.color = {.float32 = {0, 0, 0, 0}}});
    const VkRenderPassBeginInfo pass{.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO,
                                     .renderPass = renderPass_.get(),
                                     .framebuffer = framebuffer_.get(),
                                     .renderArea = {{0, 0}, {width, height}},
                                     .clearValueCount = targets_,
                                     .pClearValues = clears.data()};
    vkCmdBeginRenderPass(cmd, &pass, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set_, 0, nullptr);
    if (pushBytes_) vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, pushBytes_, push.data());
    const VkViewport viewport{0, 0, float(width), float(height), 0, 1};
    const VkRect2D scissor{{0, 0}, {width, height}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRenderPass(cmd);
    const VkDeviceSize targetBytes = VkDeviceSize(width) * height * kPixelBytes;
    for (uint32_t t = 0; t < targets_; ++t) {
      const VkBufferImageCopy region{.bufferOffset = t * targetBytes,
                                     .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                     .imageExtent = {width, height, 1}};
      vkCmdCopyImageToBuffer(cmd, colourTargets_[t].image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.get(),
                             1, &region);
    }
    const VkMemoryBarrier toHost{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER,
                                 .srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT,
                                 .dstAccessMask = VK_ACCESS_HOST_READ_BIT};
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &toHost, 0, nullptr, 0,
                         nullptr);
    // The compute backend's watchdog: a fragment shader that does not end fails the run.
    commands_.submitAndWait();

    std::vector<std::span<const float>> out;
    const size_t floats = size_t(width) * height * 4;
    for (uint32_t t = 0; t < targets_; ++t)
      out.emplace_back(static_cast<const float*>(readback_.data()) + t * floats, floats);
    return out;
  }

 private:
  void createPipeline(const GraphicsSource& src) {
    VkDevice dev = ctx_->device.get();
    const auto module = [&](const std::vector<uint32_t>& words, const char* stage) {
      VkShaderModule m = VK_NULL_HANDLE;
      const VkShaderModuleCreateInfo info{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                          .codeSize = words.size() * sizeof(uint32_t),
                                          .pCode = words.data()};
      if (words.empty() || vkCreateShaderModule(dev, &info, nullptr, &m) != VK_SUCCESS)
        throw UserError(
            fmt::format("the {} shader of '{}' was rejected by vkCreateShaderModule; regenerate it", stage, label_));
      return vk::UniqueShaderModule(dev, m);
    };
    const vk::UniqueShaderModule vs = module(src.vertexSpirv, "vertex"), fs = module(src.fragmentSpirv, "fragment");
    // Built on the watchdog's thread from copies of the handles (vk_core.h).
    const auto create = [dev, cache = ctx_->cache.get(), vsModule = vs.get(), fsModule = fs.get(), targets = targets_,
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
    if (VkResult r = vk::createPipelineWithWatchdog(create, pipeline, label_, ctx_->probe.info.name); r != VK_SUCCESS)
      throw UserError(
          fmt::format("device '{}' could not build the graphics pipeline of '{}' "
                      "(vkCreateGraphicsPipelines: VkResult {}); check its features with `brdfgen devices`",
                      ctx_->probe.info.name, label_, static_cast<int>(r)));
    pipeline_ = vk::UniquePipeline(dev, pipeline);
    ctx_->cacheDirty = true;
  }

  void writeSet() {
    const VkDescriptorBufferInfo buffer{input_.get(), 0, VK_WHOLE_SIZE};
    const VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                     .dstSet = set_,
                                     .dstBinding = 0,
                                     .descriptorCount = 1,
                                     .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                     .pBufferInfo = &buffer};
    vkUpdateDescriptorSets(ctx_->device.get(), 1, &write, 0, nullptr);
  }

  void resize(uint32_t width, uint32_t height) {
    framebuffer_.reset();
    colourTargets_.clear();
    std::vector<VkImageView> views;
    for (uint32_t t = 0; t < targets_; ++t) {
      colourTargets_.push_back(vk::makeColourTarget(*ctx_, kFormat, width, height, label_));
      views.push_back(colourTargets_.back().view.get());
    }
    framebuffer_ = vk::makeFramebuffer(ctx_->device.get(), renderPass_.get(), views, width, height, label_);
    readback_.reserve(*ctx_, VkDeviceSize(width) * height * kPixelBytes * targets_, label_);
    width_ = width;
    height_ = height;
  }

  std::shared_ptr<vk::Context> ctx_;  // first: keeps the device alive for every handle below
  std::string label_;
  uint32_t targets_, pushBytes_;
  vk::UniqueSetLayout setLayout_;
  vk::UniquePipelineLayout layout_;
  vk::UniqueRenderPass renderPass_;
  vk::UniquePipeline pipeline_;
  vk::UniqueDescriptorPool pool_;  // frees the set
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  vk::CommandBuffer commands_;
  vk::Buffer input_{vk::BufferUse::Upload};
  vk::Buffer readback_{vk::BufferUse::ImageReadback};
  std::vector<vk::ColourTarget> colourTargets_;
  vk::UniqueFramebuffer framebuffer_;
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
    const FragmentPushConstants push{.count = count, .width = width};
    const auto pixels = g_->draw(width, height, std::as_bytes(std::span(&push, 1)))[0];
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
  std::shared_ptr<vk::Context> ctx = contextOf(backend);
  if (const std::string why = whyNoGraphics(*ctx); !why.empty()) throw UserError(why);
  if (source.usesFloat16 && !ctx->probe.info.shaderFloat16)
    throw UserError(
        fmt::format("device '{}' has no shaderFloat16; fp16 variants need it (pick another device or "
                    "drop the fp16 variants)",
                    ctx->probe.info.name));
  return std::make_unique<VulkanGraphicsProgram>(std::move(ctx), source);
}

uint32_t maxGraphicsExtent(Backend& backend) {
  const VkPhysicalDeviceLimits& l = contextOf(backend)->limits();
  return std::min({l.maxFramebufferWidth, l.maxFramebufferHeight, l.maxImageDimension2D});
}

std::unique_ptr<Program> fragmentCheckProgram(Backend& backend, const GraphicsSource& source) {
  return std::make_unique<FragmentCheckProgram>(loadGraphics(backend, source));
}

}  // namespace brdfgen::backends
