#include "gen/compiler.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/SPIRV/spirv.hpp>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include <chrono>
#include <memory>
#include <mutex>

#include "gen/error.h"

namespace brdfgen {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// glslang keeps process-wide tables; initialize once and never finalize (threads may
// still be compiling while statics are destroyed otherwise).
void ensureGlslangInitialized() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// Only the first error matters to a reader; glslang cascades.
std::string firstError(const std::string& log) {
  size_t at = log.find("ERROR:");
  if (at == std::string::npos) return oneLine(log);
  size_t end = log.find('\n', at);
  return oneLine(log.substr(at, end == std::string::npos ? std::string::npos : end - at));
}

class VirtualIncluder : public glslang::TShader::Includer {
 public:
  explicit VirtualIncluder(const std::map<std::string, std::string>& files) : files_(files) {}
  IncludeResult* includeLocal(const char* name, const char*, size_t) override { return find(name); }
  IncludeResult* includeSystem(const char* name, const char*, size_t) override { return find(name); }
  void releaseInclude(IncludeResult* r) override { delete r; }

 private:
  IncludeResult* find(const char* name) {
    auto it = files_.find(name);
    if (it == files_.end()) return nullptr;
    return new IncludeResult(it->first, it->second.data(), it->second.size(), nullptr);
  }
  const std::map<std::string, std::string>& files_;
};

std::string fmt_compile_error(const std::string& label, const std::string& message) {
  return label + ": glslang: " + message;
}

const spv_target_env kTargetEnv = SPV_ENV_VULKAN_1_1;

}  // namespace

SpirvModule compile(const CompileRequest& req) {
  ensureGlslangInitialized();
  auto t0 = Clock::now();
  const EShLanguage stage = req.stage == Stage::compute    ? EShLangCompute
                            : req.stage == Stage::fragment ? EShLangFragment
                                                           : EShLangVertex;
  glslang::TShader shader(stage);
  const char* text = req.source.c_str();
  const char* name = req.label.c_str();
  shader.setStringsWithLengthsAndNames(&text, nullptr, &name, 1);
  const bool hlsl = req.lang == Language::hlsl;
  shader.setEnvInput(hlsl ? glslang::EShSourceHlsl : glslang::EShSourceGlsl, stage,
                     glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
  shader.setEntryPoint("main");
  int messages = EShMsgSpvRules | EShMsgVulkanRules;
  if (hlsl) messages |= EShMsgReadHlsl | EShMsgHlslEnable16BitTypes | EShMsgHlslLegalization;
  VirtualIncluder includer(req.includes);
  if (!shader.parse(GetDefaultResources(), hlsl ? 500 : 450, ENoProfile, false, false,
                    static_cast<EShMessages>(messages), includer)) {
    throw UserError(fmt_compile_error(req.label, firstError(shader.getInfoLog())));
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(static_cast<EShMessages>(messages)))
    throw UserError(fmt_compile_error(req.label, firstError(program.getInfoLog())));
  SpirvModule out;
  spv::SpvBuildLogger logger;
  glslang::SpvOptions options;
  options.validate = false;  // we run SPIRV-Tools ourselves, with its message
  glslang::GlslangToSpv(*program.getIntermediate(stage), out.words, &logger, &options);
  out.compileMs = msSince(t0);
  auto t1 = Clock::now();
  validate(out.words, req.label);
  out.validateMs = msSince(t1);
  return out;
}

void validate(const std::vector<uint32_t>& words, const std::string& label) {
  spvtools::SpirvTools tools(kTargetEnv);
  std::string first;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t&,
                               const char* message) {
    if (first.empty()) first = message;
  });
  if (!tools.Validate(words))
    throw UserError(label + ": SPIRV-Tools validation failed: " + oneLine(first));
}

std::vector<uint32_t> optimize(const std::vector<uint32_t>& words, const std::string& label) {
  spvtools::Optimizer opt(kTargetEnv);
  std::string first;
  opt.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&,
                             const char* message) {
    if (level <= SPV_MSG_ERROR && first.empty()) first = message;
  });
  opt.RegisterPerformancePasses();
  std::vector<uint32_t> out;
  if (!opt.Run(words.data(), words.size(), &out))
    throw UserError(label + ": spirv-opt failed: " + oneLine(first));
  validate(out, label + " (optimized)");
  return out;
}

std::string disassemble(const std::vector<uint32_t>& words) {
  spvtools::SpirvTools tools(kTargetEnv);
  std::string text;
  tools.Disassemble(words, &text,
                    SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT);
  return text;
}

namespace {

// GLSL.std.450 instruction numbers of the functions a GPU evaluates with its
// transcendental unit (or a polynomial): everything from Round.. is cheap except these.
bool isTranscendental(uint32_t glslInst) {
  switch (glslInst) {
    case 13: case 14: case 15: case 16: case 17: case 18:  // Sin Cos Tan Asin Acos Atan
    case 25: case 26: case 27: case 28: case 29: case 30:  // Atan2 Pow Exp Log Exp2 Log2
    case 31: case 32:                                      // Sqrt InverseSqrt
    case 66: case 69:                                      // Length Normalize
      return true;
    default:
      return false;
  }
}

struct CountState {
  InstructionCounts counts;
  bool inFunction = false;
  uint32_t glslSet = 0;
};

spv_result_t countOne(void* user, const spv_parsed_instruction_t* inst) {
  auto* st = static_cast<CountState*>(user);
  const auto op = static_cast<spv::Op>(inst->opcode);
  if (op == spv::OpExtInstImport) {
    std::string name(reinterpret_cast<const char*>(inst->words + 2));
    if (name == "GLSL.std.450") st->glslSet = inst->result_id;
    return SPV_SUCCESS;
  }
  if (op == spv::OpFunction) st->inFunction = true;
  if (op == spv::OpFunctionEnd) st->inFunction = false;
  if (!st->inFunction || op == spv::OpFunction || op == spv::OpLabel || op == spv::OpFunctionParameter)
    return SPV_SUCCESS;
  InstructionCounts& c = st->counts;
  ++c.total;
  if (op == spv::OpExtInst && inst->words[3] == st->glslSet) {
    (isTranscendental(inst->words[4]) ? c.transcendental : c.arithmetic)++;
  } else if (op == spv::OpBranch || op == spv::OpBranchConditional || op == spv::OpSwitch ||
             op == spv::OpSelect || op == spv::OpPhi) {
    ++c.branch;
  } else if ((op >= spv::OpConvertFToU && op <= spv::OpBitcast) ||
             (op >= spv::OpSNegate && op <= spv::OpFMod) ||
             (op >= spv::OpVectorTimesScalar && op <= spv::OpDot) ||
             (op >= spv::OpAny && op <= spv::OpFUnordGreaterThanEqual)) {
    ++c.arithmetic;
  } else {
    ++c.other;
  }
  return SPV_SUCCESS;
}

}  // namespace

InstructionCounts countInstructions(const std::vector<uint32_t>& words) {
  CountState st;
  spv_context ctx = spvContextCreate(kTargetEnv);
  spvBinaryParse(ctx, &st, words.data(), words.size(), nullptr, countOne, nullptr);
  spvContextDestroy(ctx);
  return st.counts;
}

}  // namespace brdfgen
