#include "gen/compiler.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GLSL.std.450.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/SPIRV/spirv.hpp>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "gen/include_file.h"
#include "model/error.h"

namespace brdfgen {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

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

// The kernel's virtual includes (from the kernel source only, at depth 1), and the user's
// nested includes through an IncludeResolver (from the user's file and below).
class KernelIncluder : public glslang::TShader::Includer {
 public:
  explicit KernelIncluder(const CompileRequest& req) : req_(req) {
    if (req.userFile) resolver_.emplace(req.userFile->path, req.userFile->dirs);
  }
  IncludeResult* includeLocal(const char* name, const char*, size_t depth) override { return find(name, depth); }
  IncludeResult* includeSystem(const char* name, const char*, size_t depth) override { return find(name, depth); }
  void releaseInclude(IncludeResult* r) override {
    if (r) delete static_cast<std::string*>(r->userData);
    delete r;
  }
  std::string lastError;                                    // the reason of the last include that failed
  std::vector<std::pair<std::string, std::string>> nested;  // (shown path, text) read
  // glslang writes the name into a `#line N "name"` of its own: a name it cannot quote (a `"`,
  // a backslash, a control character) would end that directive's string, so glslang is given
  // a stand-in, and its messages are mapped back to the file's real name (compileError).
  std::map<std::string, std::string> aliases;  // stand-in -> the real name
  std::string nameFor(const std::string& path) {
    const bool quotable = std::none_of(path.begin(), path.end(), [](char c) {
      return c == '"' || c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    });
    if (quotable) return path;
    for (const auto& [alias, real] : aliases)
      if (real == path) return alias;
    const std::string alias = "brdfgen-include-" + std::to_string(aliases.size() + 1);
    aliases.emplace(alias, path);
    return alias;
  }

 private:
  IncludeResult* find(const char* name, size_t depth) {
    if (depth <= 1) {
      auto it = req_.includes.find(name);
      if (it != req_.includes.end()) {
        const bool user = req_.userFile && req_.userFile->name == it->first;
        return new IncludeResult(nameFor(user ? req_.userFile->path : it->first), it->second.data(), it->second.size(),
                                 nullptr);
      }
    }
    if (!resolver_ || depth <= 1)
      return fail(
          "#include "
          " + std::string(name) + "
          ": no such file");
    auto r = resolver_->resolve(name, static_cast<int>(depth) - 1);
    if (!r.error.empty()) return fail(r.error);
    nested.emplace_back(r.path, r.text);
    auto* text = new std::string(std::move(r.text));
    return new IncludeResult(nameFor(r.path), text->data(), text->size(), text);
  }
  IncludeResult* fail(std::string why) {
    lastError = why;
    auto* text = new std::string(std::move(why));
    return new IncludeResult("", text->data(), text->size(), text);
  }
  const CompileRequest& req_;
  std::optional<IncludeResolver> resolver_;
};

// "ERROR: NAME:LINE: message" -> (NAME, LINE, message).
CompileError compileError(const std::string& label, const std::string& first, const std::string& includeError,
                          const std::map<std::string, std::string>& aliases = {}) {
  std::string body = first;
  if (body.rfind("ERROR: ", 0) == 0) body.erase(0, 7);
  std::string file;
  int line = 0;
  for (size_t at = body.find(':'); at != std::string::npos; at = body.find(':', at + 1)) {
    size_t d = at + 1;
    while (d < body.size() && std::isdigit(static_cast<unsigned char>(body[d]))) ++d;
    if (d > at + 1 && d < body.size() && body[d] == ':') {
      file = body.substr(0, at);
      line = std::stoi(body.substr(at + 1, d - at - 1));
      body.erase(0, d + 1);
      while (!body.empty() && body.front() == ' ') body.erase(0, 1);
      break;
    }
  }
  if (const auto it = aliases.find(file); it != aliases.end()) file = it->second;
  // An include that failed: our reason, not glslang's "Could not process include directive".
  if (!includeError.empty() && body.find("#include") != std::string::npos) body = includeError;
  const std::string where = file.empty() ? label : (line ? file + ":" + std::to_string(line) : file);
  return CompileError(where + ": " + body, file, line, body);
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
  KernelIncluder includer(req);
  const char* text = req.source.c_str();
  // The label names the kernel in glslang's `#line` directives too (a scene's path: quoted as any name).
  const std::string sourceName = includer.nameFor(req.label);
  const char* name = sourceName.c_str();
  shader.setStringsWithLengthsAndNames(&text, nullptr, &name, 1);
  const bool hlsl = req.lang == Language::hlsl;
  shader.setEnvInput(hlsl ? glslang::EShSourceHlsl : glslang::EShSourceGlsl, stage, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
  shader.setEntryPoint("main");
  int messages = EShMsgSpvRules | EShMsgVulkanRules;
  if (hlsl) messages |= EShMsgReadHlsl | EShMsgHlslLegalization;
  if (hlsl && req.hlsl16BitTypes) messages |= EShMsgHlslEnable16BitTypes;
  if (!shader.parse(GetDefaultResources(), hlsl ? 500 : 450, ENoProfile, false, false,
                    static_cast<EShMessages>(messages), includer)) {
    throw compileError(req.label, firstError(shader.getInfoLog()), includer.lastError, includer.aliases);
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(static_cast<EShMessages>(messages)))
    throw compileError(req.label, firstError(program.getInfoLog()), "", includer.aliases);
  SpirvModule out;
  spv::SpvBuildLogger logger;
  glslang::SpvOptions options;
  options.validate = false;  // we run SPIRV-Tools ourselves, with its message
  glslang::GlslangToSpv(*program.getIntermediate(stage), out.words, &logger, &options);
  out.nestedFiles = std::move(includer.nested);
  out.compileMs = msSince(t0);
  auto t1 = Clock::now();
  validate(out.words, req.label);
  out.validateMs = msSince(t1);
  return out;
}

namespace {

// The smallest compute shader of each language, compiled as compile() compiles every kernel (the
// same version, client and target, so glslang files its tables under the same index).
std::optional<CompileRequest> warmUpRequest(Language lang) {
  CompileRequest req;
  req.lang = lang;
  req.label = "warm-up";
  switch (lang) {
    case Language::glsl: req.source = "#version 450\nlayout(local_size_x = 1) in;\nvoid main() {}\n"; return req;
    case Language::glsl_es: req.source = "#version 310 es\nlayout(local_size_x = 1) in;\nvoid main() {}\n"; return req;
    case Language::hlsl: req.source = "[numthreads(1, 1, 1)] void main() {}\n"; return req;
    case Language::wgsl: return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

CompilerWarmUp::CompilerWarmUp(std::vector<Language> languages) {
  std::vector<CompileRequest> requests;
  for (Language lang : languages)
    if (auto req = warmUpRequest(lang);
        req && std::none_of(requests.begin(), requests.end(), [&](const auto& r) { return r.lang == lang; }))
      requests.push_back(std::move(*req));
  if (requests.empty()) return;
  ensureGlslangInitialized();  // before the thread: InitializeProcess is not for two threads at once
  thread_ = std::thread([requests = std::move(requests)] {
    for (const CompileRequest& req : requests) {
      try {
        compile(req);
      } catch (...) {
        // the caller's own compile reports what went wrong
      }
    }
  });
}

CompilerWarmUp::~CompilerWarmUp() {
  if (thread_.joinable()) thread_.join();
}

void validate(const std::vector<uint32_t>& words, const std::string& label) {
  spvtools::SpirvTools tools(kTargetEnv);
  std::string first;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t&, const char* message) {
    if (first.empty()) first = message;
  });
  if (!tools.Validate(words)) throw UserError(label + ": SPIRV-Tools validation failed: " + oneLine(first));
}

std::vector<uint32_t> optimize(const std::vector<uint32_t>& words, const std::string& label) {
  spvtools::Optimizer opt(kTargetEnv);
  std::string first;
  opt.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&, const char* message) {
    if (level <= SPV_MSG_ERROR && first.empty()) first = message;
  });
  opt.RegisterPerformancePasses();
  std::vector<uint32_t> out;
  if (!opt.Run(words.data(), words.size(), &out)) throw UserError(label + ": spirv-opt failed: " + oneLine(first));
  validate(out, label + " (optimized)");
  return out;
}

namespace {

const char* storageClassName(spv::StorageClass c) {
  switch (c) {
    case spv::StorageClassUniformConstant: return "UniformConstant";
    case spv::StorageClassInput: return "Input";
    case spv::StorageClassUniform: return "Uniform";
    case spv::StorageClassOutput: return "Output";
    case spv::StorageClassWorkgroup: return "Workgroup";
    case spv::StorageClassCrossWorkgroup: return "CrossWorkgroup";
    case spv::StorageClassPrivate: return "Private";
    case spv::StorageClassFunction: return "Function";
    case spv::StorageClassGeneric: return "Generic";
    case spv::StorageClassPushConstant: return "PushConstant";
    case spv::StorageClassAtomicCounter: return "AtomicCounter";
    case spv::StorageClassImage: return "Image";
    case spv::StorageClassStorageBuffer: return "StorageBuffer";
    default: return "other";
  }
}

struct InterfaceState {
  std::map<uint32_t, std::string> names;
  std::map<uint32_t, std::vector<std::string>> members;
  std::map<uint32_t, uint32_t> pointee;                           // pointer type -> pointed-to type
  std::vector<std::pair<uint32_t, spv::StorageClass>> variables;  // (variable id, pointer type id) order kept
  std::vector<uint32_t> variableTypes;
  ModuleInterface out;
  bool inFunction = false;
};

std::string literalString(const spv_parsed_instruction_t* inst, uint16_t operand) {
  return reinterpret_cast<const char*>(inst->words + inst->operands[operand].offset);
}

spv_result_t interfaceOne(void* user, const spv_parsed_instruction_t* inst) {
  auto* st = static_cast<InterfaceState*>(user);
  switch (static_cast<spv::Op>(inst->opcode)) {
    case spv::OpName: st->names[inst->words[1]] = literalString(inst, 1); break;
    case spv::OpMemberName: {
      auto& m = st->members[inst->words[1]];
      const uint32_t index = inst->words[2];
      if (m.size() <= index) m.resize(index + 1);
      m[index] = literalString(inst, 2);
      break;
    }
    case spv::OpEntryPoint: st->out.entryPoints.push_back(literalString(inst, 2)); break;
    case spv::OpTypePointer: st->pointee[inst->result_id] = inst->words[3]; break;
    case spv::OpFunction: st->inFunction = true; break;
    case spv::OpFunctionEnd: st->inFunction = false; break;
    case spv::OpVariable: {
      const auto sc = static_cast<spv::StorageClass>(inst->words[3]);
      if (st->inFunction || sc == spv::StorageClassFunction || sc == spv::StorageClassPrivate) break;
      st->variables.emplace_back(inst->result_id, sc);
      st->variableTypes.push_back(inst->type_id);
      break;
    }
    default: break;
  }
  return SPV_SUCCESS;
}

}  // namespace

ModuleInterface moduleInterface(const std::vector<uint32_t>& words) {
  InterfaceState st;
  spv_context ctx = spvContextCreate(kTargetEnv);
  spvBinaryParse(ctx, &st, words.data(), words.size(), nullptr, interfaceOne, nullptr);
  spvContextDestroy(ctx);
  for (size_t i = 0; i < st.variables.size(); ++i) {
    InterfaceVariable v;
    v.storageClass = storageClassName(st.variables[i].second);
    uint32_t type = st.variableTypes[i];
    if (auto p = st.pointee.find(type); p != st.pointee.end()) type = p->second;
    if (auto m = st.members.find(type); m != st.members.end()) v.memberNames = m->second;
    v.name = st.names[st.variables[i].first];
    if (v.name.empty()) v.name = st.names[type];
    st.out.variables.push_back(std::move(v));
  }
  return st.out;
}

std::string disassemble(const std::vector<uint32_t>& words) {
  spvtools::SpirvTools tools(kTargetEnv);
  std::string text;
  tools.Disassemble(words, &text, SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT);
  return text;
}

namespace {

// The GLSL.std.450 functions a GPU evaluates with its transcendental unit (or a
// polynomial); every other extended instruction is cheap.
bool isTranscendental(uint32_t glslInst) {
  switch (static_cast<GLSLstd450>(glslInst)) {
    case GLSLstd450Sin:
    case GLSLstd450Cos:
    case GLSLstd450Tan:
    case GLSLstd450Asin:
    case GLSLstd450Acos:
    case GLSLstd450Atan:
    case GLSLstd450Atan2:
    case GLSLstd450Pow:
    case GLSLstd450Exp:
    case GLSLstd450Log:
    case GLSLstd450Exp2:
    case GLSLstd450Log2:
    case GLSLstd450Sqrt:
    case GLSLstd450InverseSqrt:
    case GLSLstd450Length:
    case GLSLstd450Normalize: return true;
    default: return false;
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
    const uint32_t ext = inst->words[4];
    if (ext == GLSLstd450Sqrt || ext == GLSLstd450InverseSqrt || ext == GLSLstd450Length || ext == GLSLstd450Normalize)
      ++c.sqrt;
  } else if (op == spv::OpBranch || op == spv::OpBranchConditional || op == spv::OpSwitch || op == spv::OpSelect ||
             op == spv::OpPhi) {
    ++c.branch;
  } else if ((op >= spv::OpConvertFToU && op <= spv::OpBitcast) || (op >= spv::OpSNegate && op <= spv::OpFMod) ||
             (op >= spv::OpVectorTimesScalar && op <= spv::OpDot) ||
             (op >= spv::OpAny && op <= spv::OpFUnordGreaterThanEqual)) {
    ++c.arithmetic;
    if (op == spv::OpFDiv || op == spv::OpFRem || op == spv::OpFMod || op == spv::OpSDiv || op == spv::OpUDiv ||
        op == spv::OpSRem || op == spv::OpSMod || op == spv::OpUMod)
      ++c.division;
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
