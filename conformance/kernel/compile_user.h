// The user's include compiled inside the check kernel by glslang (every api: its errors are
// located, and the ABI is read from the SPIR-V), with glslang's messages worded for the user:
// which kernel name or signature is wrong, and HLSL fp16's known front-end limits.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "conformance/kernel/kernel.h"
#include "gen/compiler.h"
#include "model/syntax.h"

namespace brdfgen::conformance {

// The check kernel's compile request (Vulkan's text) around `includeText`, #included as includeName.
CompileRequest kernelRequest(const std::string& includeText, Language lang, Precision prec, const std::string& label,
                             const std::string& includeName);

// Compiles the include in the check kernel into `words`, its nested #include files into
// `nested` (path, text); UserError "FILE:LINE: ..." naming the include's lines.
void compileUserKernel(const std::string& includeText, Language lang, Precision prec, const std::string& label,
                       const std::string& includeName, const std::string& shown, const IncludeOrigin* origin,
                       std::vector<uint32_t>& words, std::vector<std::pair<std::string, std::string>>& nested);

}  // namespace brdfgen::conformance
