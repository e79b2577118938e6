// The EGL displays, the OpenGL 4.5 core context on each, and the current-context scope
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

ApiBinding::ApiBinding() : previous_(eglQueryAPI()) { eglBindAPI(EGL_OPENGL_API); }
ApiBinding::~ApiBinding() { eglBindAPI(previous_); }
bool ApiBinding::ok() const { return eglQueryAPI() == EGL_OPENGL_API; }

Context::~Context() {
  if (abandoned) return;
  if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
  if (display != EGL_NO_DISPLAY) releaseDisplay(display);
}

Current::Current(const Context& ctx) {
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

}  // namespace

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

}  // namespace brdfgen::backends::opengl
