// The EGL displays, the OpenGL 4.5 core and OpenGL ES 3.2 contexts on each, and the current-context scope
// (conformance/backends/opengl/egl_context.h).
#include "conformance/backends/opengl/egl_context.h"

#include <EGL/eglext.h>
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <mutex>

#include "model/error.h"

namespace brdfgen::backends::opengl {
namespace {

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

}  // namespace

ApiBinding::ApiBinding(EGLenum api) : previous_(eglQueryAPI()), api_(api) { eglBindAPI(api); }
ApiBinding::~ApiBinding() { eglBindAPI(previous_); }
bool ApiBinding::ok() const { return eglQueryAPI() == api_; }

Context::~Context() {
  if (abandoned) return;
  if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
  if (display != EGL_NO_DISPLAY) releaseDisplay(display);
}

Current::Current(const Context& ctx) : api_(ctx.api) {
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
Current::~Current() {
  if (display_ == EGL_NO_DISPLAY) return;
  if (previousContext_ != EGL_NO_CONTEXT)
    eglMakeCurrent(previousDisplay_, previousDraw_, previousRead_, previousContext_);
  else
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

namespace {

// What differs between the two contexts a display gives.
struct ContextKind {
  EGLenum api;
  EGLint renderable;  // EGL_RENDERABLE_TYPE bit of a config, where the display needs one
  EGLint major, minor;
  const char* name;  // for error messages
};
constexpr ContextKind kDesktop = {EGL_OPENGL_API, EGL_OPENGL_BIT, 4, 5, "OpenGL 4.5 core"};
constexpr ContextKind kEs = {EGL_OPENGL_ES_API, EGL_OPENGL_ES3_BIT, 3, 2, "OpenGL ES 3.2"};

// Creates a context of `kind` on `display` and fills in what the backend needs to know
// about it. On failure returns null and says why in `why`.
std::shared_ptr<Context> createContext(EGLDisplay display, bool softwareDevice, const ContextKind& kind,
                                       std::string& why) {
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
  ctx->api = kind.api;

  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
    why = "the EGL display lacks EGL_KHR_surfaceless_context";
    return nullptr;
  }
  {
    ApiBinding api(kind.api);
    if (!api.ok()) {
      why = fmt::format("the EGL display has no {} (eglBindAPI failed)",
                        kind.api == EGL_OPENGL_API ? "desktop OpenGL" : "OpenGL ES");
      return nullptr;
    }
    // A config only matters for surfaces, and we have none.
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
      const EGLint wanted[] = {EGL_RENDERABLE_TYPE, kind.renderable, EGL_NONE};
      EGLint n = 0;
      if (!eglChooseConfig(display, wanted, &config, 1, &n) || n < 1) {
        why = fmt::format("the EGL display has no {}-renderable config", kind.name);
        return nullptr;
      }
    }
    const EGLint desktop[] = {EGL_CONTEXT_MAJOR_VERSION,
                              kind.major,
                              EGL_CONTEXT_MINOR_VERSION,
                              kind.minor,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_NONE};
    const EGLint es[] = {EGL_CONTEXT_MAJOR_VERSION, kind.major, EGL_CONTEXT_MINOR_VERSION, kind.minor, EGL_NONE};
    ctx->context = eglCreateContext(display, config, EGL_NO_CONTEXT, kind.api == EGL_OPENGL_API ? desktop : es);
    if (ctx->context == EGL_NO_CONTEXT) {
      why = fmt::format("eglCreateContext({}) failed, EGL error {:#x}", kind.name, eglGetError());
      return nullptr;
    }
  }

  Current current(*ctx);
  Gl& gl = ctx->gl;
  const bool isEs = kind.api == EGL_OPENGL_ES_API;
  if (std::string missing = gl.load(isEs); !missing.empty()) {
    why = fmt::format("the GL driver does not export {} ({})", missing, kind.name);
    return nullptr;
  }
  GLint major = 0, minor = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < kind.major * 10 + kind.minor) {
    why = fmt::format("the context is {}.{}, not {}", major, minor, kind.name);
    return nullptr;
  }
  gl.GetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 0, &ctx->maxGroupsX);
  gl.GetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &ctx->maxSsboBytes);
  const std::string glExtensions = isEs ? glString(gl, GL_EXTENSIONS) : "";
  ctx->colourBufferFloat = isEs && hasExtension(glExtensions.c_str(), "GL_EXT_color_buffer_float");
  // ES times through GL_EXT_disjoint_timer_query (same enums as core 4.5's timer query) or not at all.
  if (!isEs || (hasExtension(glExtensions.c_str(), "GL_EXT_disjoint_timer_query") && gl.loadEsTimer())) {
    gl.GetQueryiv(GL_TIMESTAMP, GL_QUERY_COUNTER_BITS, &ctx->timerBits);
    // A driver that lists the extension but refuses its query target cannot time: no timer, not no context.
    if (isEs && gl.GetError() != GL_NO_ERROR) ctx->timerBits = 0;
  }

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
    why = fmt::format("{} while querying the new {} context", glErrorName(e), kind.name);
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

}  // namespace

std::vector<Device> openAll(std::string& why) {
  std::vector<Device> devices;
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!clientExtensions || !getPlatformDisplay) {
    why = "the EGL library has no client extensions (EGL_EXT_platform_base)";
    return devices;
  }
  auto create = [](const Candidate& candidate, const ContextKind& kind, std::string& reason) {
    try {
      return createContext(candidate.display, candidate.software, kind, reason);
    } catch (const UserError& e) {  // the context would not become current
      reason = e.what();
      return std::shared_ptr<Context>();
    }
  };
  auto tryOpen = [&](const Candidate& candidate) {
    std::string reason;
    Device device;
    device.gl = create(candidate, kDesktop, reason);
    if (!device.gl) {
      if (why.empty()) why = fmt::format("{}: {}", candidate.what, reason);
      return;
    }
    // The ES context is the same display's second context; a device without one still runs GLSL.
    device.es = create(candidate, kEs, device.esWhy);
    if (device.es) device.gl->info.esContext = device.es->info.apiVersion;
    devices.push_back(std::move(device));
  };
  for (const Candidate& c : deviceDisplays(clientExtensions, getPlatformDisplay)) tryOpen(c);
  if (devices.empty() && hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
    tryOpen({getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), false,
             "surfaceless display"});
  }
  if (devices.empty() && why.empty())
    why = "EGL offers neither EGL_EXT_platform_device nor EGL_MESA_platform_surfaceless";
  for (size_t i = 0; i < devices.size(); ++i) {
    devices[i].gl->info.index = static_cast<uint32_t>(i);
    if (devices[i].es) devices[i].es->info.index = static_cast<uint32_t>(i);
  }
  return devices;
}

}  // namespace brdfgen::backends::opengl
