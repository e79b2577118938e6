// The fragment check program on the GL ES context (conformance/backends/opengl/fragment_program.h).
#include "conformance/backends/opengl/fragment_program.h"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <string_view>

#include "conformance/backends/kernel_abi.h"
#include "conformance/backends/opengl/device_wait.h"
#include "conformance/backends/opengl/program.h"
#include "model/error.h"

namespace brdfgen::backends::opengl {
namespace {

// The full-screen triangle: gl_VertexID 0, 1, 2 -> clip (-1,-1), (3,-1), (-1,3), as the Vulkan
// path's vertex shader (conformance/kernel/kernel.cpp's fullScreenVertexSpirv).
constexpr const char* kVertexShader = R"(#version 300 es
void main()
{
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

// The colour target's width: kernel_abi.h's, so both fragment paths put a vector on the same pixel.
constexpr GLsizei kWidth = static_cast<GLsizei>(kFragmentCheckWidth);
// The input texture's width in texels (floats); 2048 is every ES 3 context's least
// GL_MAX_TEXTURE_SIZE.
constexpr GLsizei kInputWidth = 2048;

class FragmentCheckProgram final : public Program {
 public:
  FragmentCheckProgram(std::shared_ptr<Context> ctx, GLuint program, std::string label)
      : ctx_(std::move(ctx)), program_(program), label_(std::move(label)) {
    const Gl& gl = ctx_->gl;
    for (const char* name : {"brdf_in_texels", "brdf_in_width"})
      locations_.push_back(gl.GetUniformLocation(program_, name));
    for (std::string_view field : kFragmentPushFields)  // brdf_push_count, brdf_push_width
      locations_.push_back(gl.GetUniformLocation(program_, ("brdf_push_" + std::string(field)).c_str()));
    gl.GenVertexArrays(1, &vertexArray_);
    gl.GenFramebuffers(1, &framebuffer_);
    gl.GenTextures(1, &input_);
    gl.GenTextures(1, &colour_);
    gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize_);
  }

  ~FragmentCheckProgram() override {
    if (ctx_->abandoned) return;
    try {
      Current current(*ctx_);
      const Gl& gl = ctx_->gl;
      gl.DeleteTextures(1, &input_);
      gl.DeleteTextures(1, &colour_);
      gl.DeleteFramebuffers(1, &framebuffer_);
      gl.DeleteVertexArrays(1, &vertexArray_);
      gl.DeleteProgram(program_);
    } catch (...) {
      // The context could not be made current; destroying it frees these anyway.
    }
  }

  const DeviceInfo* device() const override { return &ctx_->info; }

  double run(std::span<const float> input, std::span<float> output, uint32_t count, uint32_t) override {
    std::fill(output.begin(), output.end(), 0.0f);
    if (count == 0) return -1;
    Current current(*ctx_);
    const Gl& gl = ctx_->gl;
    const GLsizei width = std::min<GLsizei>(static_cast<GLsizei>(count), kWidth);
    const GLsizei rows = static_cast<GLsizei>((count + width - 1) / width);
    const GLsizei inputRows = static_cast<GLsizei>((input.size() + kInputWidth - 1) / kInputWidth);
    if (std::max(rows, inputRows) > maxSize_)
      throw UserError(
          fmt::format("kernel '{}': {} vectors need a texture of {} rows, over the {} this OpenGL ES "
                      "context allows (GL_MAX_TEXTURE_SIZE); run fewer vectors per call",
                      label_, count, std::max(rows, inputRows), maxSize_));
    upload(input, std::max<GLsizei>(inputRows, 1));
    target(width, rows);

    gl.Viewport(0, 0, width, rows);
    gl.UseProgram(program_);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, input_);
    // A uniform the compiler dropped has location -1, which glUniform ignores.
    gl.Uniform1i(locations_[0], 0);
    gl.Uniform1ui(locations_[1], kInputWidth);
    gl.Uniform1ui(locations_[2], count);
    gl.Uniform1ui(locations_[3], static_cast<GLuint>(width));
    gl.BindVertexArray(vertexArray_);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    waitForDevice(*ctx_, label_);
    pixels_.resize(static_cast<size_t>(width) * rows * 4);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.ReadPixels(0, 0, width, rows, GL_RGBA, GL_FLOAT, pixels_.data());
    checkGlError(*ctx_, label_, "drawing");
    const size_t per = output.size() / count;  // 3 for the check kernel
    for (size_t i = 0; i < count; ++i)
      for (size_t c = 0; c < per && c < 4; ++c) output[i * per + c] = pixels_[i * 4 + c];
    return -1;
  }

  std::vector<double> time(uint32_t, uint32_t, int, uint32_t) override {
    throw UserError("the fragment stage is not timed; time kernels with the compute stage");
  }

 private:
  // The input floats as an R32F texture kInputWidth wide, the last row's tail unused. Unpacking
  // of whole rows and then the part row keeps every upload inside `input`.
  void upload(std::span<const float> input, GLsizei rows) {
    const Gl& gl = ctx_->gl;
    gl.BindTexture(GL_TEXTURE_2D, input_);
    if (rows > inputRows_) {
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R32F, kInputWidth, rows, 0, GL_RED, GL_FLOAT, nullptr);
      // R32F filters nothing; texelFetch ignores the filter, but a complete texture needs these.
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      inputRows_ = rows;
    }
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    const GLsizei full = static_cast<GLsizei>(input.size() / kInputWidth);
    const GLsizei rest = static_cast<GLsizei>(input.size() % kInputWidth);
    if (full) gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kInputWidth, full, GL_RED, GL_FLOAT, input.data());
    if (rest)
      gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, full, rest, 1, GL_RED, GL_FLOAT,
                       input.data() + static_cast<size_t>(full) * kInputWidth);
  }

  // The RGBA32F colour target, grown to width x rows, attached to the framebuffer.
  void target(GLsizei width, GLsizei rows) {
    const Gl& gl = ctx_->gl;
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    if (width > targetWidth_ || rows > targetRows_) {
      targetWidth_ = std::max(width, targetWidth_);
      targetRows_ = std::max(rows, targetRows_);
      gl.BindTexture(GL_TEXTURE_2D, colour_);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, targetWidth_, targetRows_, 0, GL_RGBA, GL_FLOAT, nullptr);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_, 0);
      if (GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER); status != GL_FRAMEBUFFER_COMPLETE)
        throw UserError(
            fmt::format("kernel '{}': OpenGL ES '{}' cannot render to an RGBA32F target of {} x {} "
                        "(framebuffer status {:#x}); run the fragment stage on --backend vulkan",
                        label_, ctx_->info.name, targetWidth_, targetRows_, status));
    }
  }

  std::shared_ptr<Context> ctx_;
  GLuint program_;
  std::string label_;
  std::vector<GLint> locations_;  // brdf_in_texels, brdf_in_width, brdf_count, brdf_width
  GLuint vertexArray_ = 0, framebuffer_ = 0, input_ = 0, colour_ = 0;
  GLint maxSize_ = 0;
  GLsizei inputRows_ = 0, targetWidth_ = 0, targetRows_ = 0;
  std::vector<float> pixels_;
};

}  // namespace

std::unique_ptr<Program> loadFragmentCheck(std::shared_ptr<Context> es, const KernelSource& kernel) {
  if (!es->colourBufferFloat)
    throw UserError(
        fmt::format("kernel '{}': OpenGL ES '{}' has no GL_EXT_color_buffer_float, so it cannot render "
                    "the fragment stage's RGBA32F target; run the fragment stage on --backend vulkan",
                    kernel.label, es->info.name));
  Current current(*es);
  const GLuint program = compileAndLinkGraphics(*es, kVertexShader, kernel);
  return std::make_unique<FragmentCheckProgram>(std::move(es), program, kernel.label);
}

}  // namespace brdfgen::backends::opengl
