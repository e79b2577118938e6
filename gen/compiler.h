// glslang (GLSL and HLSL front ends) and SPIRV-Tools, in-process: source -> SPIR-V ->
// validated, optionally optimized and disassembled. Compilation errors are UserErrors
// carrying the front end's or the validator's message.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "gen/syntax.h"

namespace brdfgen {

enum class Stage { compute, fragment, vertex };

struct CompileRequest {
  Language lang = Language::glsl;
  Stage stage = Stage::compute;
  std::string source;            // a complete shader (wrapper + include text)
  std::string label = "shader";  // names the shader in error messages
  // Virtual files for #include "name" (GLSL) / #include "name" (HLSL).
  std::map<std::string, std::string> includes;
};

struct SpirvModule {
  std::vector<uint32_t> words;
  double compileMs = 0;   // front end + SPIR-V generation
  double validateMs = 0;
};

// Vulkan 1.1 / SPIR-V 1.3 for both languages: glslang's HLSL front end emits
// BufferBlock decorations, which SPIR-V 1.4 and later reject.
SpirvModule compile(const CompileRequest& request);

// SPIRV-Tools validation for the Vulkan 1.1 environment; throws UserError with the
// validator's first message.
void validate(const std::vector<uint32_t>& words, const std::string& label);

// spirv-opt's performance recipe (-O), then validated again.
std::vector<uint32_t> optimize(const std::vector<uint32_t>& words, const std::string& label);

std::string disassemble(const std::vector<uint32_t>& words);

// Static cost of a module: instructions by kind, counted in every function.
struct InstructionCounts {
  int total = 0;
  int arithmetic = 0;      // OpF*, OpI*, OpDot, OpVectorTimesScalar, conversions ...
  int transcendental = 0;  // GLSL.std.450 exp/log/pow/sqrt/inversesqrt/sin/cos/...
  int branch = 0;          // OpBranch*, OpSelect, OpPhi, OpSwitch
  int other = 0;
};
InstructionCounts countInstructions(const std::vector<uint32_t>& words);

}  // namespace brdfgen
