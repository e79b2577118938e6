// The OpenGL 4.5 core compute backend: headless through EGL (no window, no X), with
// the GLSL compiled by the driver's own compiler rather than glslang, so it checks
// the generated GLSL along a path independent of the Vulkan/SPIR-V one.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "conformance/backends/backend.h"

namespace brdfgen::backends {

// Devices are the EGL devices (EGL_EXT_device_enumeration + EGL_EXT_platform_device),
// hardware before software, or, when none of those gives a context, the one display of
// Mesa's surfaceless platform (EGL_MESA_platform_surfaceless). On a GPU-less Debian box
// that is Mesa llvmpipe, with no environment variables needed.
//
// A Backend and its Programs share one GL context; each call makes it current on the
// calling thread and puts back whatever was current before, so backends (GL or Vulkan)
// can coexist in one process. One backend must not be used from two threads at once.

// The GL devices that give an OpenGL 4.5 core context, in selector order; empty when
// there is no EGL/GL driver (never throws for that).
std::vector<DeviceInfo> listOpenGLDevices();

// selector: "" for the default (the first listed device), a device index ("0", "1"),
// or a case-insensitive part of its name ("llvmpipe"). Throws brdfgen::UserError when
// no OpenGL 4.5 context can be made or nothing matches the selector.
std::unique_ptr<Backend> openOpenGL(const std::string& selector);

}  // namespace brdfgen::backends
