// Compute kernels around an emitted include. The include is used byte for byte as the
// generator wrote it: `#include`d for glslang, pasted in place for the GL driver (which has
// no #include). See conformance/backends/backend.h for the buffer ABI.
#pragma once
#include <string>

#include "conformance/backends/backend.h"
#include "gen/syntax.h"

namespace brdfgen::conformance {

enum class Api { vulkan, opengl, cpu };
Api apiOf(const std::string& backendName);

constexpr uint32_t kLocalSize = 64;

// A compute shader evaluating brdf_direct once per input record (vectors::BrdfInput).
std::string checkKernelSource(Language lang, Precision prec, Api api, const std::string& includeName);

// Compiles (Vulkan: glslang + SPIRV-Tools) or assembles (OpenGL: text) the check kernel.
backends::KernelSource buildCheckKernel(const std::string& includeText, Language lang, Precision prec,
                                        Api api, const std::string& label);

}  // namespace brdfgen::conformance
