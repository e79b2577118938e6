// The timing kernel: compute-bound, so a dispatch measures brdf_direct and not memory.
// Each invocation hashes its index (PCG) into a normal and an albedo, then evaluates the
// include kEvaluationsPerInvocation times with v, l, roughness, metalness and f0 drawn
// from an LCG step per evaluation, and writes the sum of the results: one float per
// invocation, so no evaluation can be optimized away. Nothing is read from memory.
// The include is used byte for byte, #included through glslang's virtual includes as
// conformance/kernel/kernel.cpp does for the check kernel.
#pragma once
#include <string>

#include "conformance/backends/backend.h"
#include "model/syntax.h"

namespace brdfgen::compare {

inline constexpr uint32_t kEvaluationsPerInvocation = 64;
inline constexpr uint32_t kTimingLocalSize = 64;

std::string timingKernelSource(Language lang, Precision prec, const std::string& includeName);

// Compiles the kernel around the include (glslang, validated), then runs spirv-opt's
// performance recipe on it: what an engine ships. Program::time output: one float per
// invocation.
backends::KernelSource buildTimingKernel(const std::string& includeText, Language lang, Precision prec,
                                         const std::string& label);

// A stand-in include whose brdf_direct reads every input and only adds and multiplies:
// timing it gives the kernel's own cost (input generation, the fold) to subtract.
std::string nullInclude(Language lang, Precision prec);

}  // namespace brdfgen::compare
