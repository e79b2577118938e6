// The check kernel of a WGSL include: the include held to the kernel ABI (no binding, no entry
// point of its own), then its text followed by the kernel (WGSL has no #include), compiled by
// naga to SPIR-V for a Vulkan device (validated by SPIRV-Tools) or handed to Dawn, whose Tint
// compiles it when the backend loads it. Errors name the include's lines.
#pragma once
#include <string>

#include "conformance/backends/backend.h"
#include "conformance/kernel/abi.h"

namespace brdfgen::conformance {

backends::KernelSource buildWgslCheckKernel(const std::string& includeText, Precision prec, Api api,
                                            const std::string& label, const std::string& shown);

// An error of the module (include text, then the kernel) at module line `line`, worded for the
// user: on the include's lines "SHOWN:LINE:COL: message", else the kernel's.
std::string wordWgslError(const backends::KernelSource& k, int line, int column, const std::string& message);

}  // namespace brdfgen::conformance
