// The EGL side of the OpenGL backend: the displays (EGL devices, else Mesa's surfaceless
// platform), the OpenGL 4.5 core context on each and, beside it on the same display, the OpenGL
// ES 3.2 context GLSL ES runs on; and making a context current for one call.
#pragma once
#include <EGL/egl.h>

#include <memory>
#include <string>
#include <vector>

#include "conformance/backends/backend.h"
#include "conformance/backends/opengl/gl_functions.h"

namespace brdfgen::backends::opengl {

// The bound client API is per-thread EGL state that other code (a GLES user, say) may
// rely on; bind the context's API (OpenGL or OpenGL ES) for our calls and put the old one back.
class ApiBinding {
 public:
  explicit ApiBinding(EGLenum api);
  ~ApiBinding();
  ApiBinding(const ApiBinding&) = delete;
  ApiBinding& operator=(const ApiBinding&) = delete;
  bool ok() const;

 private:
  EGLenum previous_, api_;
};

// One GL context on one EGL display, shared by a backend and its programs so either
// may outlive the other.
struct Context {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLenum api = EGL_OPENGL_API;  // or EGL_OPENGL_ES_API
  Gl gl;
  DeviceInfo info;
  int timerBits = 0;               // GL_QUERY_COUNTER_BITS of GL_TIMESTAMP; 0 = cannot time (ES without
                                   // GL_EXT_disjoint_timer_query)
  GLint maxGroupsX = 0;            // GL_MAX_COMPUTE_WORK_GROUP_COUNT[0]
  GLint64 maxSsboBytes = 0;        // GL_MAX_SHADER_STORAGE_BLOCK_SIZE
  bool colourBufferFloat = false;  // ES: GL_EXT_color_buffer_float (RGBA32F colour targets)

  Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  bool abandoned = false;  // a wait timed out: the driver may still run it, destroy nothing
  ~Context();
};

// Makes the context current on this thread for one call and then restores whatever was
// current before (another backend's context, the app's own, or none). A context can be
// current on one thread only, hence "one backend, one thread at a time".
class Current {
 public:
  explicit Current(const Context& ctx);
  ~Current();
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

// One display's contexts: `gl` always, `es` where the display gives an ES 3.2 context (else
// `esWhy` says why not).
struct Device {
  std::shared_ptr<Context> gl, es;
  std::string esWhy;
};

// Opens the contexts of every usable device, indexed in selector order. `why` gets the first
// failure, for the error message when nothing opens.
std::vector<Device> openAll(std::string& why);

}  // namespace brdfgen::backends::opengl
