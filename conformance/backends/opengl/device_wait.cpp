// Waiting for a GL context's work, with the watchdog, and its errors
// (conformance/backends/opengl/device_wait.h).
#include "conformance/backends/opengl/device_wait.h"

#include <fmt/format.h>

#include "model/error.h"

namespace brdfgen::backends::opengl {

void waitForDevice(Context& ctx, const std::string& label) {
  const Gl& gl = ctx.gl;
  if (ctx.abandoned)
    throw DeviceFailure(
        fmt::format("OpenGL '{}' did not finish an earlier kernel in time; the run of kernel '{}' "
                    "failed",
                    ctx.info.name, label));
  GLsync sync = gl.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  if (!sync) return;  // no fence: the read that follows waits
  const double seconds = deviceTimeout();
  const GLenum r = gl.ClientWaitSync(sync, GL_SYNC_FLUSH_COMMANDS_BIT, static_cast<GLuint64>(seconds * 1e9));
  if (r == GL_TIMEOUT_EXPIRED) {
    ctx.abandoned = true;
    throw DeviceFailure(
        fmt::format("device did not finish in {:g} s running kernel '{}' on OpenGL '{}'; the run "
                    "failed (a kernel that does not end? raise --timeout for a slow device)",
                    seconds, label, ctx.info.name));
  }
  gl.DeleteSync(sync);
  if (r == GL_WAIT_FAILED) checkGlError(ctx, label, "waiting for");
}

void checkGlError(const Context& ctx, const std::string& label, const char* doing) {
  const GLenum e = ctx.gl.GetError();
  if (e == GL_NO_ERROR) return;
  while (ctx.gl.GetError() != GL_NO_ERROR) {}
  throw UserError(fmt::format(
      "{} ({:#06x}) while {} kernel '{}' on OpenGL '{}'; {}", glErrorName(e), e, doing, label, ctx.info.name,
      e == GL_OUT_OF_MEMORY ? "run fewer invocations per call" : "this is a backend or driver bug, please report it"));
}

}  // namespace brdfgen::backends::opengl
