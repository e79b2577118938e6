// A kernel's GLSL made a GL program: compiled and linked by the driver on the backend's
// context, the driver's info log turned into one line (at the user's include and line where
// the log names one), and which of the kernel ABI's uniforms survived compilation.
#pragma once
#include <string>
#include <string_view>
#include <utility>

#include "conformance/backends/backend.h"
#include "conformance/backends/opengl/egl_context.h"

namespace brdfgen::backends::opengl {

// Whether the shader is GLSL ES: its #version line ends in "es" ("#version 310 es").
bool isGlslEs(std::string_view glsl);

// The linked program; UserError with the driver's log when it does not compile or link.
// `ctx` must be current.
GLuint compileAndLink(const Context& ctx, const KernelSource& kernel);

// The same for a vertex and fragment pair: `vertex` is the backend's own shader, kernel.glsl the
// fragment shader whose errors are located.
GLuint compileAndLinkGraphics(const Context& ctx, const char* vertex, const KernelSource& kernel);

// Which of the ABI uniforms (location 0 = count, 1 = seed) survived compilation, after
// checking they are uint: a float or int there would make every glProgramUniform1ui fail.
std::pair<bool, bool> abiUniforms(const Context& ctx, GLuint program, const std::string& label);

}  // namespace brdfgen::backends::opengl
