// OpenGL 4.5 core compute over headless EGL. All EGL/GL boilerplate lives here: GL
// entry points come from eglGetProcAddress (no loader library), types and constants
// from Khronos' glcorearb.h.
#include "conformance/backends/opengl_backend.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <map>
#include <mutex>
#include <string_view>

#include "model/error.h"

namespace brdfgen::backends {
namespace {

constexpr const char* kInstallHint =
    "install libegl1 libegl-mesa0 libgl1-mesa-dri (Mesa, incl. llvmpipe) or your GPU's GL driver";

// Every GL function the backend calls. Core 4.5 only, so any conformant driver has them.
#define BRDFGEN_GL_FUNCTIONS(X)                                \
  X(PFNGLGETSTRINGPROC, GetString)                             \
  X(PFNGLGETERRORPROC, GetError)                               \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                         \
  X(PFNGLGETINTEGERI_VPROC, GetIntegeri_v)                     \
  X(PFNGLGETINTEGER64VPROC, GetInteger64v)                     \
  X(PFNGLCREATESHADERPROC, CreateShader)                       \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                       \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                     \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                         \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)               \
  X(PFNGLDELETESHADERPROC, DeleteShader)                       \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                     \
  X(PFNGLATTACHSHADERPROC, AttachShader)                       \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                         \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                       \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)             \
  X(PFNGLGETPROGRAMINTERFACEIVPROC, GetProgramInterfaceiv)     \
  X(PFNGLGETPROGRAMRESOURCEIVPROC, GetProgramResourceiv)       \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                     \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                           \
  X(PFNGLPROGRAMUNIFORM1UIPROC, ProgramUniform1ui)             \
  X(PFNGLCREATEBUFFERSPROC, CreateBuffers)                     \
  X(PFNGLNAMEDBUFFERDATAPROC, NamedBufferData)                 \
  X(PFNGLNAMEDBUFFERSUBDATAPROC, NamedBufferSubData)           \
  X(PFNGLCLEARNAMEDBUFFERSUBDATAPROC, ClearNamedBufferSubData) \
  X(PFNGLGETNAMEDBUFFERSUBDATAPROC, GetNamedBufferSubData)     \
  X(PFNGLBINDBUFFERRANGEPROC, BindBufferRange)                 \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                     \
  X(PFNGLDISPATCHCOMPUTEPROC, DispatchCompute)                 \
  X(PFNGLMEMORYBARRIERPROC, MemoryBarrier)                     \
  X(PFNGLCREATEQUERIESPROC, CreateQueries)                     \
  X(PFNGLDELETEQUERIESPROC, DeleteQueries)                     \
  X(PFNGLQUERYCOUNTERPROC, QueryCounter)                       \
  X(PFNGLGETQUERYIVPROC, GetQueryiv)                           \
  X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)         \
  X(PFNGLFENCESYNCPROC, FenceSync)                             \
  X(PFNGLCLIENTWAITSYNCPROC, ClientWaitSync)                   \
  X(PFNGLDELETESYNCPROC, DeleteSync)

struct Gl {
#define BRDFGEN_GL_MEMBER(type, name) type name = nullptr;
  BRDFGEN_GL_FUNCTIONS(BRDFGEN_GL_MEMBER)
#undef BRDFGEN_GL_MEMBER

  // Returns the first missing function's name, or "" when all resolved. GL function
  // pointers are only meaningful once a context is current.
  std::string load() {
#define BRDFGEN_GL_LOAD(type, name)                             \
  name = reinterpret_cast<type>(eglGetProcAddress("gl" #name)); \
  if (!name) return "gl" #name;
    BRDFGEN_GL_FUNCTIONS(BRDFGEN_GL_LOAD)
#undef BRDFGEN_GL_LOAD
    return "";
  }
};

bool hasExtension(const char* list, std::string_view name) {
  if (!list) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    size_t end = rest.find(' ');
    if (rest.substr(0, end) == name) return true;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return false;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// Mesa's "S:LINE(COL): error: message" where LINE (or S) comes from the #line directives
// around the kernel's include (conformance/kernel/kernel.cpp, backend.h's kPastedLineBase): "FILE:LINE: message". Empty when the
// first error is in the kernel itself or the log has another form.
std::string locatedError(std::string_view log, const std::vector<std::string>& names) {
  const size_t at = log.find("error:");
  if (at == std::string_view::npos) return "";
  size_t begin = log.rfind('\n', at);
  begin = begin == std::string_view::npos ? 0 : begin + 1;
  size_t end = log.find('\n', at);
  std::string_view line = log.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin);
  unsigned source = 0, number = 0;
  size_t i = 0;
  auto digits = [&](unsigned& v) {
    const size_t s0 = i;
    while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) v = v * 10 + (line[i++] - '0');
    return i > s0;
  };
  if (!digits(source) || i >= line.size() || line[i++] != ':' || !digits(number)) return "";
  if (source == 0) {
    source = number / kPastedLineBase;
    number %= kPastedLineBase;
  }
  if (source == 0 || source >= names.size()) return "";
  size_t msg = line.find("error:") + 6;
  while (msg < line.size() && line[msg] == ' ') ++msg;
  std::string text(line.substr(msg));
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  return names[source] + ":" + std::to_string(number) + ": " + text;
}

// Info logs are multi-line and the CLI prints errors on one line: keep the first few
// non-empty lines, joined, and cap the length.
std::string condenseLog(std::string_view log) {
  std::string out;
  int lines = 0;
  while (!log.empty() && lines < 3) {
    size_t end = log.find('\n');
    std::string_view line = log.substr(0, end);
    log.remove_prefix(end == std::string_view::npos ? log.size() : end + 1);
    auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
    while (!line.empty() && blank(line.front())) line.remove_prefix(1);
    while (!line.empty() && blank(line.back())) line.remove_suffix(1);
    if (line.empty()) continue;
    if (!out.empty()) out += " | ";
    out += line;
    ++lines;
  }
  for (char& c : out)
    if (c == '\r' || c == '\t') c = ' ';
  if (out.size() > 400) out = out.substr(0, 397) + "...";
  return out.empty() ? "(empty info log)" : out;
}

const char* glErrorName(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default: return "GL error";
  }
}

// eglTerminate acts on the display, not on a caller: two backends on one display (or a
// listOpenGLDevices probe next to an open backend) must not terminate it under each
// other, so count our users and terminate only when the last one goes.
std::mutex gDisplayMutex;
std::map<EGLDisplay, int> gDisplayUsers;

bool acquireDisplay(EGLDisplay display) {
  std::lock_guard lock(gDisplayMutex);
  if (!eglInitialize(display, nullptr, nullptr)) return false;
  ++gDisplayUsers[display];
  return true;
}

void releaseDisplay(EGLDisplay display) {
  std::lock_guard lock(gDisplayMutex);
  auto it = gDisplayUsers.find(display);
  if (it == gDisplayUsers.end() || --it->second > 0) return;
  gDisplayUsers.erase(it);
  eglTerminate(display);
}

// The bound client API is per-thread EGL state that other code (a GLES user, say) may
// rely on; bind OpenGL for our calls and put the old one back.
class ApiBinding {
 public:
  ApiBinding() : previous_(eglQueryAPI()) { eglBindAPI(EGL_OPENGL_API); }
  ~ApiBinding() { eglBindAPI(previous_); }
  ApiBinding(const ApiBinding&) = delete;
  ApiBinding& operator=(const ApiBinding&) = delete;
  bool ok() const { return eglQueryAPI() == EGL_OPENGL_API; }

 private:
  EGLenum previous_;
};

// One GL context on one EGL display, shared by a backend and its programs so either
// may outlive the other.
struct Context {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  Gl gl;
  DeviceInfo info;
  int timerBits = 0;         // GL_QUERY_COUNTER_BITS of GL_TIMESTAMP; 0 = cannot time
  GLint maxGroupsX = 0;      // GL_MAX_COMPUTE_WORK_GROUP_COUNT[0]
  GLint64 maxSsboBytes = 0;  // GL_MAX_SHADER_STORAGE_BLOCK_SIZE

  Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  bool abandoned = false;  // a wait timed out: the driver may still run it, destroy nothing
  ~Context() {
    if (abandoned) return;
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    if (display != EGL_NO_DISPLAY) releaseDisplay(display);
  }
};

// Makes the context current on this thread for one call and then restores whatever was
// current before (another backend's context, the app's own, or none). A context can be
// current on one thread only, hence "one backend, one thread at a time".
class Current {
 public:
  explicit Current(const Context& ctx) {
    previousContext_ = eglGetCurrentContext();
    if (previousContext_ == ctx.context) return;
    previousDisplay_ = eglGetCurrentDisplay();
    previousDraw_ = eglGetCurrentSurface(EGL_DRAW);
    previousRead_ = eglGetCurrentSurface(EGL_READ);
    if (!eglMakeCurrent(ctx.display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx.context))
      throw UserError(
          fmt::format("cannot make the OpenGL context of '{}' current (EGL error {:#x}); use each opengl "
                      "backend from one thread at a time",
                      ctx.info.name, eglGetError()));
    display_ = ctx.display;
  }
  ~Current() {
    if (display_ == EGL_NO_DISPLAY) return;
    if (previousContext_ != EGL_NO_CONTEXT)
      eglMakeCurrent(previousDisplay_, previousDraw_, previousRead_, previousContext_);
    else
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  Current(const Current&) = delete;
  Current& operator=(const Current&) = delete;

 private:
  ApiBinding api_;                       // first member: bound before the constructor body, restored last
  EGLDisplay display_ = EGL_NO_DISPLAY;  // set once we switched
  EGLContext previousContext_ = EGL_NO_CONTEXT;
  EGLDisplay previousDisplay_ = EGL_NO_DISPLAY;
  EGLSurface previousDraw_ = EGL_NO_SURFACE;
  EGLSurface previousRead_ = EGL_NO_SURFACE;
};

std::string glString(const Gl& gl, GLenum name) {
  const GLubyte* s = gl.GetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

// Creates a 4.5 core context on `display` and fills in what the backend needs to know
// about it. On failure returns null and says why in `why`.
std::shared_ptr<Context> createContext(EGLDisplay display, bool softwareDevice, std::string& why) {
  if (display == EGL_NO_DISPLAY) {
    why = "no EGL display";
    return nullptr;
  }
  if (!acquireDisplay(display)) {
    why = fmt::format("eglInitialize failed, EGL error {:#x}", eglGetError());
    return nullptr;
  }
  auto ctx = std::make_shared<Context>();
  ctx->display = display;  // from here on ~Context releases the display

  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
    why = "the EGL display lacks EGL_KHR_surfaceless_context";
    return nullptr;
  }
  {
    ApiBinding api;
    if (!api.ok()) {
      why = "the EGL display has no desktop OpenGL (eglBindAPI failed)";
      return nullptr;
    }
    // A config only matters for surfaces, and we have none.
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
      const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLint n = 0;
      if (!eglChooseConfig(display, wanted, &config, 1, &n) || n < 1) {
        why = "the EGL display has no OpenGL-renderable config";
        return nullptr;
      }
    }
    const EGLint attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION,           4,       EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    ctx->context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
    if (ctx->context == EGL_NO_CONTEXT) {
      why = fmt::format("eglCreateContext(OpenGL 4.5 core) failed, EGL error {:#x}", eglGetError());
      return nullptr;
    }
  }

  Current current(*ctx);
  Gl& gl = ctx->gl;
  if (std::string missing = gl.load(); !missing.empty()) {
    why = fmt::format("the GL driver does not export {}", missing);
    return nullptr;
  }
  GLint major = 0, minor = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 45) {
    why = fmt::format("the context is OpenGL {}.{}, not 4.5", major, minor);
    return nullptr;
  }
  gl.GetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 0, &ctx->maxGroupsX);
  gl.GetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &ctx->maxSsboBytes);
  gl.GetQueryiv(GL_TIMESTAMP, GL_QUERY_COUNTER_BITS, &ctx->timerBits);

  DeviceInfo& info = ctx->info;
  info.backend = "opengl";
  info.name = glString(gl, GL_RENDERER);
  info.driver = glString(gl, GL_VENDOR);
  info.driverInfo = glString(gl, GL_VERSION);
  info.apiVersion = info.driverInfo;
  // GL cannot tell integrated from discrete; it can tell a software rasterizer.
  const std::string renderer = lower(info.name);
  const bool software = softwareDevice || renderer.starts_with("llvmpipe") || renderer.starts_with("softpipe") ||
                        renderer.starts_with("swr");
  info.type = software ? "cpu" : "other";
  info.shaderFloat16 = false;
  if (GLenum e = gl.GetError(); e != GL_NO_ERROR) {
    why = fmt::format("{} while querying the new context", glErrorName(e));
    return nullptr;
  }
  return ctx;
}

struct Candidate {
  EGLDisplay display;
  bool software;
  const char* what;  // for error messages
};

// EGL devices first (hardware before software, so the default is a GPU when there is
// one); Mesa's surfaceless platform where there is no device enumeration.
std::vector<Candidate> deviceDisplays(const char* clientExtensions,
                                      PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay) {
  std::vector<Candidate> out;
  if (!hasExtension(clientExtensions, "EGL_EXT_device_enumeration") ||
      !hasExtension(clientExtensions, "EGL_EXT_platform_device"))
    return out;
  auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto queryDeviceString =
      reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  EGLint count = 0;
  if (!queryDevices || !queryDeviceString || !queryDevices(0, nullptr, &count) || count <= 0) return out;
  std::vector<EGLDeviceEXT> devices(count);
  if (!queryDevices(count, devices.data(), &count)) return out;
  devices.resize(count);
  for (EGLDeviceEXT device : devices) {
    const bool software = hasExtension(queryDeviceString(device, EGL_EXTENSIONS), "EGL_MESA_device_software");
    EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    if (display != EGL_NO_DISPLAY) out.push_back({display, software, "EGL device"});
  }
  std::stable_partition(out.begin(), out.end(), [](const Candidate& c) { return !c.software; });
  return out;
}

// Opens a context on every usable device. `why` gets the first failure, for the error
// message when nothing opens.
std::vector<std::shared_ptr<Context>> openAll(std::string& why) {
  std::vector<std::shared_ptr<Context>> contexts;
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!clientExtensions || !getPlatformDisplay) {
    why = "the EGL library has no client extensions (EGL_EXT_platform_base)";
    return contexts;
  }
  auto tryOpen = [&](const Candidate& candidate) {
    std::string reason;
    try {
      if (auto ctx = createContext(candidate.display, candidate.software, reason)) {
        contexts.push_back(std::move(ctx));
        return;
      }
    } catch (const UserError& e) {  // the context would not become current
      reason = e.what();
    }
    if (why.empty()) why = fmt::format("{}: {}", candidate.what, reason);
  };
  for (const Candidate& c : deviceDisplays(clientExtensions, getPlatformDisplay)) tryOpen(c);
  if (contexts.empty() && hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
    tryOpen({getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), false,
             "surfaceless display"});
  }
  if (contexts.empty() && why.empty())
    why = "EGL offers neither EGL_EXT_platform_device nor EGL_MESA_platform_surfaceless";
  for (size_t i = 0; i < contexts.size(); ++i) contexts[i]->info.index = static_cast<uint32_t>(i);
  return contexts;
}

class GlProgram final : public Program {
 public:
  GlProgram(std::shared_ptr<Context> ctx, GLuint program, const KernelSource& kernel, bool hasCount, bool hasSeed)
      : ctx_(std::move(ctx)),
        program_(program),
        label_(kernel.label),
        localSizeX_(kernel.localSizeX),
        hasCount_(hasCount),
        hasSeed_(hasSeed) {}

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
    if (inBytes) gl.NamedBufferSubData(input_.id, 0, inBytes, input.data());
    // Elements the kernel leaves unwritten read back as NaN, never as an earlier call's.
    const GLuint nanBits = 0xffffffffu;
    if (outBytes)
      gl.ClearNamedBufferSubData(output_.id, GL_R32UI, 0, outBytes, GL_RED_INTEGER, GL_UNSIGNED_INT, &nanBits);
    bind(inBytes, outBytes, count, seed);

    const bool timed = ctx_->timerBits > 0;
    if (timed) ensureQueries(1);
    if (timed) gl.QueryCounter(queries_[0], GL_TIMESTAMP);
    gl.DispatchCompute(groups, 1, 1);
    if (timed) gl.QueryCounter(queries_[1], GL_TIMESTAMP);
    gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);  // makes shader writes visible to the read
    waitForDevice();
    if (outBytes) gl.GetNamedBufferSubData(output_.id, 0, outBytes, output.data());
    const double ns = timed ? elapsedNs(0) : -1.0;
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
    for (int i = 0; i < repeats; ++i) {
      gl.QueryCounter(queries_[2 * i], GL_TIMESTAMP);
      gl.DispatchCompute(groups, 1, 1);
      gl.QueryCounter(queries_[2 * i + 1], GL_TIMESTAMP);
      // Successive dispatches write the same buffer.
      gl.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
    waitForDevice();
    std::vector<double> ns(repeats);
    for (int i = 0; i < repeats; ++i) ns[i] = elapsedNs(i);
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
    if (!buffer.id) gl.CreateBuffers(1, &buffer.id);
    if (need <= buffer.capacity) return;
    const GLsizeiptr grown = std::max(need, std::min<GLsizeiptr>(2 * buffer.capacity, ctx_->maxSsboBytes));
    gl.NamedBufferData(buffer.id, grown, nullptr, GL_DYNAMIC_COPY);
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
    ctx_->gl.CreateQueries(GL_TIMESTAMP, static_cast<GLsizei>(n - old), queries_.data() + old);
  }

  double elapsedNs(int dispatch) const {
    GLuint64 begin = 0, end = 0;
    ctx_->gl.GetQueryObjectui64v(queries_[2 * dispatch], GL_QUERY_RESULT, &begin);
    ctx_->gl.GetQueryObjectui64v(queries_[2 * dispatch + 1], GL_QUERY_RESULT, &end);
    return end > begin ? static_cast<double>(end - begin) : 0.0;
  }

  // The watchdog (backend.h): a fence after the dispatches, waited for at most
  // deviceTimeout() seconds; on a timeout the context is abandoned, never destroyed.
  void waitForDevice() {
    const Gl& gl = ctx_->gl;
    if (ctx_->abandoned)
      throw DeviceFailure(
          fmt::format("OpenGL '{}' did not finish an earlier kernel in time; the run of kernel '{}' "
                      "failed",
                      ctx_->info.name, label_));
    GLsync sync = gl.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    if (!sync) return;  // no fence: the read below waits, as before
    const double seconds = deviceTimeout();
    const GLenum r = gl.ClientWaitSync(sync, GL_SYNC_FLUSH_COMMANDS_BIT, static_cast<GLuint64>(seconds * 1e9));
    if (r == GL_TIMEOUT_EXPIRED) {
      ctx_->abandoned = true;
      throw DeviceFailure(
          fmt::format("device did not finish in {:g} s running kernel '{}' on OpenGL '{}'; the run "
                      "failed (a kernel that does not end? raise --timeout for a slow device)",
                      seconds, label_, ctx_->info.name));
    }
    gl.DeleteSync(sync);
    if (r == GL_WAIT_FAILED) check("waiting for");
  }

  void check(const char* doing) const {
    const GLenum e = ctx_->gl.GetError();
    if (e == GL_NO_ERROR) return;
    while (ctx_->gl.GetError() != GL_NO_ERROR) {}
    throw UserError(fmt::format("{} ({:#06x}) while {} kernel '{}' on OpenGL '{}'; {}", glErrorName(e), e, doing,
                                label_, ctx_->info.name,
                                e == GL_OUT_OF_MEMORY ? "run fewer invocations per call"
                                                      : "this is a backend or driver bug, please report it"));
  }

  std::shared_ptr<Context> ctx_;
  GLuint program_;
  std::string label_;
  uint32_t localSizeX_;
  bool hasCount_, hasSeed_;
  Buffer input_, output_;
  std::vector<GLuint> queries_;
};

class GlBackend final : public Backend {
 public:
  explicit GlBackend(std::shared_ptr<Context> ctx) : ctx_(std::move(ctx)) {}
  const DeviceInfo& device() const override { return ctx_->info; }

  std::unique_ptr<Program> load(const KernelSource& kernel) override {
    if (kernel.usesFloat16)
      throw UserError(
          fmt::format("kernel '{}': the opengl backend runs fp32 only: core GLSL has no 16-bit arithmetic; "
                      "run the fp16 variants on the vulkan backend",
                      kernel.label));
    if (kernel.glsl.empty())
      throw UserError(
          fmt::format("kernel '{}' has no GLSL source; the opengl backend needs KernelSource::glsl", kernel.label));
    if (kernel.localSizeX == 0)
      throw UserError(fmt::format("kernel '{}' has localSizeX 0; set it to the shader's local_size_x", kernel.label));

    Current current(*ctx_);
    const Gl& gl = ctx_->gl;
    const GLuint program = compileAndLink(kernel);
    try {
      GLint size[3] = {0, 0, 0};
      gl.GetProgramiv(program, GL_COMPUTE_WORK_GROUP_SIZE, size);
      if (static_cast<uint32_t>(size[0]) != kernel.localSizeX || size[1] != 1 || size[2] != 1)
        throw UserError(
            fmt::format("kernel '{}' declares local_size ({}, {}, {}) but KernelSource::localSizeX is {} "
                        "(the ABI wants ({}, 1, 1)); make them agree",
                        kernel.label, size[0], size[1], size[2], kernel.localSizeX, kernel.localSizeX));
      auto [hasCount, hasSeed] = abiUniforms(program, kernel.label);
      return std::make_unique<GlProgram>(ctx_, program, kernel, hasCount, hasSeed);
    } catch (...) {
      gl.DeleteProgram(program);
      throw;
    }
  }

 private:
  GLuint compileAndLink(const KernelSource& kernel) {
    const Gl& gl = ctx_->gl;
    const GLuint shader = gl.CreateShader(GL_COMPUTE_SHADER);
    const char* source = kernel.glsl.data();
    const GLint length = static_cast<GLint>(kernel.glsl.size());
    gl.ShaderSource(shader, 1, &source, &length);
    gl.CompileShader(shader);
    GLint ok = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      std::string log = infoLog(shader, gl.GetShaderiv, gl.GetShaderInfoLog);
      gl.DeleteShader(shader);
      if (std::string located = locatedError(log, kernel.sourceNames); !located.empty())
        throw UserError(located + " (OpenGL '" + ctx_->info.name + "')");
      throw UserError(fmt::format("kernel '{}' does not compile on OpenGL '{}': {}", kernel.label, ctx_->info.name,
                                  condenseLog(log)));
    }
    const GLuint program = gl.CreateProgram();
    gl.AttachShader(program, shader);
    gl.LinkProgram(program);
    gl.DeleteShader(shader);  // flagged only; the program keeps it while attached
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      std::string log = infoLog(program, gl.GetProgramiv, gl.GetProgramInfoLog);
      gl.DeleteProgram(program);
      throw UserError(
          fmt::format("kernel '{}' does not link on OpenGL '{}': {}", kernel.label, ctx_->info.name, condenseLog(log)));
    }
    return program;
  }

  template <typename GetIv, typename GetLog>
  static std::string infoLog(GLuint object, GetIv getIv, GetLog getLog) {
    GLint length = 0;
    getIv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::max(length, 1), '\0');
    GLsizei written = 0;
    getLog(object, static_cast<GLsizei>(log.size()), &written, log.data());
    log.resize(std::clamp<GLsizei>(written, 0, static_cast<GLsizei>(log.size())));
    return log;
  }

  // Which of the ABI uniforms (location 0 = count, 1 = seed) survived compilation, after
  // checking they are uint: a float or int there would make every glProgramUniform1ui fail.
  std::pair<bool, bool> abiUniforms(GLuint program, const std::string& label) {
    const Gl& gl = ctx_->gl;
    bool live[2] = {false, false};
    GLint uniforms = 0;
    gl.GetProgramInterfaceiv(program, GL_UNIFORM, GL_ACTIVE_RESOURCES, &uniforms);
    for (GLint i = 0; i < uniforms; ++i) {
      const GLenum props[2] = {GL_LOCATION, GL_TYPE};
      GLint values[2] = {-1, 0};
      gl.GetProgramResourceiv(program, GL_UNIFORM, static_cast<GLuint>(i), 2, props, 2, nullptr, values);
      if (values[0] != 0 && values[0] != 1) continue;
      if (values[1] != GL_UNSIGNED_INT)
        throw UserError(fmt::format("kernel '{}': the uniform at location {} must be 'uint {}' (the GL kernel ABI)",
                                    label, values[0], values[0] == 0 ? "count" : "seed"));
      live[values[0]] = true;
    }
    return {live[0], live[1]};
  }

  std::shared_ptr<Context> ctx_;
};

}  // namespace

std::vector<DeviceInfo> listOpenGLDevices() {
  std::string why;
  std::vector<DeviceInfo> devices;
  for (const auto& ctx : openAll(why)) devices.push_back(ctx->info);
  return devices;
}

std::unique_ptr<Backend> openOpenGL(const std::string& selector) {
  std::string why;
  std::vector<std::shared_ptr<Context>> contexts = openAll(why);
  if (contexts.empty()) throw UserError(fmt::format("no OpenGL 4.5 context via EGL ({}); {}", why, kInstallHint));
  if (selector.empty()) return std::make_unique<GlBackend>(contexts.front());

  const bool isIndex = std::all_of(selector.begin(), selector.end(), [](unsigned char c) { return std::isdigit(c); });
  for (const auto& ctx : contexts) {
    const bool match = isIndex ? selector == std::to_string(ctx->info.index)
                               : lower(ctx->info.name).find(lower(selector)) != std::string::npos;
    if (match) return std::make_unique<GlBackend>(ctx);
  }
  std::string available;
  for (const auto& ctx : contexts)
    available += fmt::format("{}{} = {}", available.empty() ? "" : ", ", ctx->info.index, ctx->info.name);
  throw UserError(fmt::format("no OpenGL device matches '{}'; pick one by index or name: {}", selector, available));
}

}  // namespace brdfgen::backends
