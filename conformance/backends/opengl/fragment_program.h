// GLSL ES's fragment check on the GL ES 3.2 context: the "#version 300 es" fragment kernel
// (conformance/kernel/abi.h's fragmentCheckSource) drawn over one full-screen triangle, one test
// vector per pixel of an RGBA32F colour target (GL_EXT_color_buffer_float), read back with
// glReadPixels. The inputs are the texels of an R32F texture, as the kernel reads them.
#pragma once
#include <memory>

#include "conformance/backends/backend.h"
#include "conformance/backends/opengl/egl_context.h"

namespace brdfgen::backends::opengl {

// Vector i is pixel (i % width, i / width) of a width-wide target, width min(count, 256) (as
// Vulkan's kFragmentCheckWidth), rows from the bottom; run() returns each pixel's first three
// channels. It cannot time: run() returns -1 and time() throws UserError. UserError when the
// context cannot render to RGBA32F or rejects the kernel.
std::unique_ptr<Program> loadFragmentCheck(std::shared_ptr<Context> es, const KernelSource& kernel);

}  // namespace brdfgen::backends::opengl
