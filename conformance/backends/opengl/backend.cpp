// The OpenGL backend: the Backend and Program implementations over a GL context
// (conformance/backends/opengl/egl_context.h): buffers, dispatch, read-back, timestamps and
// the watchdog'd wait; and the backend's public entry points (conformance/backends/opengl/backend.h).
#include "conformance/backends/opengl/backend.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "conformance/backends/opengl/buffer_calls.h"
#include "conformance/backends/opengl/device_wait.h"
#include "conformance/backends/opengl/egl_context.h"
#include "conformance/backends/opengl/fragment_program.h"
#include "conformance/backends/opengl/gl_functions.h"
#include "conformance/backends/opengl/program.h"
#include "model/error.h"

namespace brdfgen::backends {
namespace {

using opengl::abiUniforms;
using opengl::allocateBuffer;
using opengl::compileAndLink;
using opengl::Context;
using opengl::createBuffer;
using opengl::createTimestampQueries;
using opengl::Current;
using opengl::fillBuffer;
using opengl::Gl;
using opengl::glErrorName;
using opengl::kGpuDisjoint;
using opengl::lower;
using opengl::readBuffer;
using opengl::writeBuffer;

constexpr const char* kInstallHint =
    "install libegl1 libegl-mesa0 libgl1-mesa-dri (Mesa, incl. llvmpipe) or your GPU's GL driver";

class GlProgram final : public Program {
 public:
  GlProgram(std::shared_ptr<Context> ctx, GLuint program, const KernelSource& kernel, bool hasCount, bool hasSeed)
      : ctx_(std::move(ctx)),
        program_(program),
        label_(kernel.label),
        localSizeX_(kernel.localSizeX),
        hasCount_(hasCount),
        hasSeed_(hasSeed) {}

  const DeviceInfo* device() const override { return &ctx_->info; }

  ~GlProgram() override {
    if (ctx_->abandoned) return;
    try {
      Current current(*ctx_);
      const Gl& gl = ctx_->gl;
      for (Buffer* b : {&input_, &output_})
        if (b->id) gl.DeleteBuffers(1, &b->id);
      if (!queries_.empty()) gl.DeleteQueries(static_cast<GLsizei>(queries_.size()), queries_.data());
      gl.DeleteProgram(program_);
    } catch (...) {
      // The context could not be made current; destroying it frees these anyway.
    }
  }

  double run(std::span<const float> input, std::span<float> output, uint32_t count, uint32_t seed) override {
    Current current(*ctx_);
    const Gl& gl = ctx_->gl;
    const GLuint groups = groupsFor(count);
    const auto inBytes = bytes(input.size(), "input");
    const auto outBytes = bytes(output.size(), "output");
    reserve(input_, inBytes);
    reserve(output_, outBytes);
    if (inBytes) writeBuffer(gl, input_.id, inBytes, input.data());
    // Elements the kernel leaves unwritten read back as NaN, never as an earlier call's.
    const GLuint nanBits = 0xffffffffu;
    if (outBytes) fillBuffer(gl, output_.id, outBytes, nanBits);
    bind(inBytes, outBytes, count, seed);

    const bool timed = ctx_->timerBits > 0;
    if (timed) ensureQueries(1);
    if (timed) disjoint();  // reading the flag clears it: what follows is about these queries only
    if (timed) gl.QueryCounter(queries_[0], GL_TIMESTAMP);
    gl.DispatchCompute(groups, 1, 1);
    if (timed) gl.QueryCounter(queries_[1], GL_TIMESTAMP);
    gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);  // makes shader writes visible to the read
    waitForDevice();
    if (outBytes) readBuffer(gl, output_.id, outBytes, output.data());
    const double ns = timed && !disjoint() ? elapsedNs(0) : -1.0;
    check("running");
    return ns;
  }

  std::vector<double> time(uint32_t count, uint32_t outputFloats, int repeats, uint32_t seed) override {
    if (repeats <= 0) return {};
    Current current(*ctx_);
    const Gl& gl = ctx_->gl;
    const GLuint groups = groupsFor(count);
    const auto outBytes = bytes(outputFloats, "output");
    reserve(input_, 0);
    reserve(output_, outBytes);
    bind(0, outBytes, count, seed);
    if (ctx_->timerBits == 0) return std::vector<double>(repeats, -1.0);

    ensureQueries(static_cast<size_t>(repeats));
    disjoint();
    for (int i = 0; i < repeats; ++i) {
      gl.QueryCounter(queries_[2 * i], GL_TIMESTAMP);
      gl.DispatchCompute(groups, 1, 1);
      gl.QueryCounter(queries_[2 * i + 1], GL_TIMESTAMP);
      // Successive dispatches write the same buffer.
      gl.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
    waitForDevice();
    std::vector<double> ns(repeats);
    const bool valid = !disjoint();
    for (int i = 0; i < repeats; ++i) ns[i] = valid ? elapsedNs(i) : -1.0;
    check("timing");
    return ns;
  }

 private:
  struct Buffer {
    GLuint id = 0;
    GLsizeiptr capacity = 0;
  };
  // GL rejects empty binding ranges; the kernel sees this many bytes at least.
  static constexpr GLsizeiptr kMinBinding = 16;

  GLuint groupsFor(uint32_t count) const {
    const uint64_t groups = (uint64_t{count} + localSizeX_ - 1) / localSizeX_;
    if (groups > static_cast<uint64_t>(ctx_->maxGroupsX))
      throw UserError(
          fmt::format("kernel '{}': {} invocations need {} workgroups of {}, over the {} this OpenGL device "
                      "allows (GL_MAX_COMPUTE_WORK_GROUP_COUNT); run fewer invocations per call",
                      label_, count, groups, localSizeX_, ctx_->maxGroupsX));
    return static_cast<GLuint>(groups);
  }

  GLsizeiptr bytes(size_t floats, const char* what) const {
    const uint64_t n = uint64_t{floats} * sizeof(float);
    if (n > static_cast<uint64_t>(ctx_->maxSsboBytes))
      throw UserError(
          fmt::format("kernel '{}': the {} buffer of {} bytes is over the {} this OpenGL device allows "
                      "(GL_MAX_SHADER_STORAGE_BLOCK_SIZE); run fewer invocations per call",
                      label_, what, n, ctx_->maxSsboBytes));
    return static_cast<GLsizeiptr>(n);
  }

  // Buffers persist across calls and only grow, doubling (within the device limit) so a
  // rising series of sizes does not reallocate every call.
  void reserve(Buffer& buffer, GLsizeiptr need) {
    const Gl& gl = ctx_->gl;
    need = std::max(need, kMinBinding);
    if (!buffer.id) buffer.id = createBuffer(gl);
    if (need <= buffer.capacity) return;
    const GLsizeiptr grown = std::max(need, std::min<GLsizeiptr>(2 * buffer.capacity, ctx_->maxSsboBytes));
    allocateBuffer(gl, buffer.id, grown);
    if (GLenum e = gl.GetError(); e != GL_NO_ERROR)
      throw UserError(
          fmt::format("kernel '{}': cannot allocate a {}-byte OpenGL buffer ({}); run fewer invocations per "
                      "call",
                      label_, grown, glErrorName(e)));
    buffer.capacity = grown;
  }

  // Binding exact ranges makes data.length() in the kernel the caller's size, as in Vulkan.
  void bind(GLsizeiptr inBytes, GLsizeiptr outBytes, uint32_t count, uint32_t seed) {
    const Gl& gl = ctx_->gl;
    gl.BindBufferRange(GL_SHADER_STORAGE_BUFFER, 0, input_.id, 0, std::max(inBytes, kMinBinding));
    gl.BindBufferRange(GL_SHADER_STORAGE_BUFFER, 1, output_.id, 0, std::max(outBytes, kMinBinding));
    // Setting a uniform the compiler dropped is GL_INVALID_OPERATION, so only set live ones.
    if (hasCount_) gl.ProgramUniform1ui(program_, 0, count);
    if (hasSeed_) gl.ProgramUniform1ui(program_, 1, seed);
    gl.UseProgram(program_);
  }

  // Dispatches are timed by a pair of GL_TIMESTAMP queries around them, not by a
  // GL_TIME_ELAPSED query: llvmpipe (Mesa 22.3) reports 1 ns for TIME_ELAPSED around any
  // compute dispatch, while a timestamp is taken once all earlier commands completed,
  // which brackets the dispatch on every driver.
  void ensureQueries(size_t dispatches) {
    const size_t n = 2 * dispatches, old = queries_.size();
    if (old >= n) return;
    queries_.resize(n);
    createTimestampQueries(ctx_->gl, static_cast<GLsizei>(n - old), queries_.data() + old);
  }

  // GL_EXT_disjoint_timer_query (ES): a disturbed clock (a frequency change, a context switch)
  // since the last query makes the timestamps meaningless; those runs have no device time.
  bool disjoint() const {
    if (!ctx_->gl.es) return false;
    GLint disturbed = 0;
    ctx_->gl.GetIntegerv(kGpuDisjoint, &disturbed);
    return disturbed != 0;
  }

  double elapsedNs(int dispatch) const {
    GLuint64 begin = 0, end = 0;
    ctx_->gl.GetQueryObjectui64v(queries_[2 * dispatch], GL_QUERY_RESULT, &begin);
    ctx_->gl.GetQueryObjectui64v(queries_[2 * dispatch + 1], GL_QUERY_RESULT, &end);
    return end > begin ? static_cast<double>(end - begin) : 0.0;
  }

  void waitForDevice() { opengl::waitForDevice(*ctx_, label_); }
  void check(const char* doing) const { opengl::checkGlError(*ctx_, label_, doing); }

  std::shared_ptr<Context> ctx_;
  GLuint program_;
  std::string label_;
  uint32_t localSizeX_;
  bool hasCount_, hasSeed_;
  Buffer input_, output_;
  std::vector<GLuint> queries_;
};

// One device's contexts: GLSL kernels run on the GL 4.5 context, GLSL ES kernels (a
// "#version 310 es" compute or "300 es" fragment shader) on the ES 3.2 context beside it.
class GlBackend final : public Backend {
 public:
  explicit GlBackend(opengl::Device device) : device_(std::move(device)) {}
  const DeviceInfo& device() const override { return device_.gl->info; }

  std::unique_ptr<Program> load(const KernelSource& kernel) override {
    if (kernel.usesFloat16)
      throw UserError(
          fmt::format("kernel '{}': the opengl backend runs fp32 only: core GLSL has no 16-bit arithmetic; "
                      "run the fp16 variants on the vulkan backend",
                      kernel.label));
    if (kernel.glsl.empty())
      throw UserError(
          fmt::format("kernel '{}' has no GLSL source; the opengl backend needs KernelSource::glsl", kernel.label));
    const bool es = opengl::isGlslEs(kernel.glsl);
    if (es && !device_.es)
      throw UserError(fmt::format("kernel '{}' is GLSL ES, and OpenGL '{}' gives no OpenGL ES 3.2 context ({}); {}",
                                  kernel.label, device_.gl->info.name, device_.esWhy, kInstallHint));
    if (kernel.fragment && !es)
      throw UserError(fmt::format("kernel '{}': the opengl backend's fragment stage runs GLSL ES only", kernel.label));
    if (kernel.fragment) return opengl::loadFragmentCheck(device_.es, kernel);
    if (kernel.localSizeX == 0)
      throw UserError(fmt::format("kernel '{}' has localSizeX 0; set it to the shader's local_size_x", kernel.label));
    const std::shared_ptr<Context>& ctx = es ? device_.es : device_.gl;

    Current current(*ctx);
    const Gl& gl = ctx->gl;
    const GLuint program = compileAndLink(*ctx, kernel);
    try {
      GLint size[3] = {0, 0, 0};
      gl.GetProgramiv(program, GL_COMPUTE_WORK_GROUP_SIZE, size);
      if (static_cast<uint32_t>(size[0]) != kernel.localSizeX || size[1] != 1 || size[2] != 1)
        throw UserError(
            fmt::format("kernel '{}' declares local_size ({}, {}, {}) but KernelSource::localSizeX is {} "
                        "(the ABI wants ({}, 1, 1)); make them agree",
                        kernel.label, size[0], size[1], size[2], kernel.localSizeX, kernel.localSizeX));
      auto [hasCount, hasSeed] = abiUniforms(*ctx, program, kernel.label);
      return std::make_unique<GlProgram>(ctx, program, kernel, hasCount, hasSeed);
    } catch (...) {
      gl.DeleteProgram(program);
      throw;
    }
  }

 private:
  opengl::Device device_;
};

}  // namespace

std::vector<DeviceInfo> listOpenGLDevices() {
  std::string why;
  std::vector<DeviceInfo> devices;
  for (const auto& device : opengl::openAll(why)) devices.push_back(device.gl->info);
  return devices;
}

std::unique_ptr<Backend> openOpenGL(const std::string& selector) {
  std::string why;
  std::vector<opengl::Device> devices = opengl::openAll(why);
  if (devices.empty()) throw UserError(fmt::format("no OpenGL 4.5 context via EGL ({}); {}", why, kInstallHint));
  if (selector.empty()) return std::make_unique<GlBackend>(devices.front());

  const bool isIndex = std::all_of(selector.begin(), selector.end(), [](unsigned char c) { return std::isdigit(c); });
  for (const auto& device : devices) {
    const DeviceInfo& info = device.gl->info;
    const bool match =
        isIndex ? selector == std::to_string(info.index) : lower(info.name).find(lower(selector)) != std::string::npos;
    if (match) return std::make_unique<GlBackend>(device);
  }
  std::string available;
  for (const auto& device : devices)
    available += fmt::format("{}{} = {}", available.empty() ? "" : ", ", device.gl->info.index, device.gl->info.name);
  throw UserError(fmt::format("no OpenGL device matches '{}'; pick one by index or name: {}", selector, available));
}

}  // namespace brdfgen::backends
