// The watchdog (backend.h) and the error check every program on a GL context ends its calls with.
#pragma once
#include <string>

#include "conformance/backends/opengl/egl_context.h"

namespace brdfgen::backends::opengl {

// A fence after the commands so far, waited for at most deviceTimeout() seconds; on a timeout
// the context is abandoned, never destroyed, and DeviceFailure names kernel `label`. `ctx` is
// current.
void waitForDevice(Context& ctx, const std::string& label);

// UserError for a pending GL error, "GL_... while DOING kernel 'LABEL' on OpenGL 'NAME'; fix".
void checkGlError(const Context& ctx, const std::string& label, const char* doing);

}  // namespace brdfgen::backends::opengl
