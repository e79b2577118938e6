// Compute kernels around an emitted include. The include is used byte for byte as the
// generator wrote it: `#include`d for glslang, pasted in place for the GL driver (which has
// no #include). See conformance/backends/backend.h for the buffer ABI.
#pragma once
#include <string>
#include <vector>

#include "conformance/backends/backend.h"
#include "conformance/backends/vulkan_graphics.h"
#include "conformance/kernel/abi.h"
#include "conformance/variant_under_test.h"
#include "gen/compiler.h"
#include "model/syntax.h"

namespace brdfgen::conformance {

// The api a backend's kernels are built for ("dawn" -> Api::dawn; "vulkan" and "naga" -> Api::vulkan).
Api apiOf(const std::string& backendName);

// Compiles (Vulkan: glslang + SPIRV-Tools) or assembles (OpenGL: text) the check kernel.
// The include (from `origin`, or the generator when null) is compiled by glslang for
// every api and held to the kernel ABI: it must define brdf_direct with the entry point's
// signature and declare no resource, push constant, input, output, entry point or main
// of its own. Errors are UserErrors "FILE:LINE: ..." naming the include's lines.
// OpenGL: the include (its nested includes expanded) is pasted between #line directives,
// so the GL driver's errors name the include's lines too.
backends::KernelSource buildCheckKernel(const std::string& includeText, Language lang, Precision prec, Api api,
                                        const std::string& label, const IncludeOrigin* origin = nullptr);

// The full-screen triangle every graphics program draws: gl_VertexIndex 0, 1, 2 ->
// clip (-1,-1), (3,-1), (-1,3); validated SPIR-V, compiled once.
const std::vector<uint32_t>& fullScreenVertexSpirv();

// The fragment check kernel compiled with glslang as a fragment stage, the include
// #included byte for byte as in the compute kernel.
backends::GraphicsSource buildFragmentCheckKernel(const std::string& includeText, Language lang, Precision prec,
                                                  const std::string& label);

// GLSL ES's fragment check kernel for the GL ES context (a "#version 300 es" fragment shader,
// KernelSource::fragment), the include pasted as in buildCheckKernel's GL kernel, whose glslang
// compile checks the include first.
backends::KernelSource buildGlFragmentCheckKernel(const std::string& includeText, Language lang, Precision prec,
                                                  const std::string& label, const IncludeOrigin* origin = nullptr);

const char* name(Stage stage);  // "compute", "fragment", "vertex"

}  // namespace brdfgen::conformance
