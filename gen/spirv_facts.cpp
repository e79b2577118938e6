#include "gen/spirv_facts.h"

#include <spirv-tools/libspirv.h>
#include <glslang/SPIRV/spirv.hpp>

#include <fmt/format.h>

#include <unordered_map>

#include "model/error.h"

namespace brdfgen {
namespace {

// What the parse collects; resolved into facts once the whole module is read, since a
// decoration comes before the constant it names.
struct Scan {
  std::optional<uint32_t> localSize, localSizeId, workgroupSizeId;
  std::unordered_map<uint32_t, uint32_t> constants;      // id -> 32-bit value
  std::unordered_map<uint32_t, uint32_t> firstElement;   // composite id -> its x component
  std::unordered_map<uint32_t, uint32_t> structMembers;  // struct type -> member count
  std::unordered_map<uint32_t, uint32_t> pushPointee;    // push-constant pointer type -> pointee
  std::vector<uint32_t> pushVariableTypes;
};

spv_result_t scanOne(void* user, const spv_parsed_instruction_t* inst) {
  auto* s = static_cast<Scan*>(user);
  const uint32_t* w = inst->words;
  const uint16_t n = inst->num_words;
  switch (static_cast<spv::Op>(inst->opcode)) {
    case spv::OpExecutionMode:
      if (n >= 4 && w[2] == spv::ExecutionModeLocalSize) s->localSize = w[3];
      break;
    case spv::OpExecutionModeId:
      if (n >= 4 && w[2] == spv::ExecutionModeLocalSizeId) s->localSizeId = w[3];
      break;
    case spv::OpDecorate:
      if (n >= 4 && w[2] == spv::DecorationBuiltIn && w[3] == spv::BuiltInWorkgroupSize) s->workgroupSizeId = w[1];
      break;
    case spv::OpConstant:
    case spv::OpSpecConstant:
      if (n == 4) s->constants[w[2]] = w[3];  // 32-bit constants only
      break;
    case spv::OpConstantComposite:
    case spv::OpSpecConstantComposite:
      if (n >= 4) s->firstElement[w[2]] = w[3];
      break;
    case spv::OpTypeStruct: s->structMembers[w[1]] = n - 2u; break;
    case spv::OpTypePointer:
      if (n >= 4 && w[2] == spv::StorageClassPushConstant) s->pushPointee[w[1]] = w[3];
      break;
    case spv::OpVariable:
      if (n >= 4 && w[3] == spv::StorageClassPushConstant) s->pushVariableTypes.push_back(w[1]);
      break;
    default: break;
  }
  return SPV_SUCCESS;
}

}  // namespace

ComputeKernelFacts computeKernelFacts(const std::vector<uint32_t>& words, const std::string& label) {
  Scan s;
  spv_context ctx = spvContextCreate(SPV_ENV_VULKAN_1_1);
  spv_diagnostic diagnostic = nullptr;
  const spv_result_t parsed = spvBinaryParse(ctx, &s, words.data(), words.size(), nullptr, scanOne, &diagnostic);
  spvDiagnosticDestroy(diagnostic);
  spvContextDestroy(ctx);
  if (parsed != SPV_SUCCESS)
    throw UserError(fmt::format("kernel '{}' is not a valid SPIR-V module; regenerate it", label));

  const auto constant = [&](std::optional<uint32_t> id) -> std::optional<uint32_t> {
    if (!id) return std::nullopt;
    auto c = s.constants.find(*id);
    return c == s.constants.end() ? std::nullopt : std::optional(c->second);
  };
  ComputeKernelFacts facts;
  if (s.workgroupSizeId) {
    auto x = s.firstElement.find(*s.workgroupSizeId);
    facts.localSizeX = x == s.firstElement.end() ? std::nullopt : constant(x->second);
  } else if (s.localSizeId) {
    facts.localSizeX = constant(s.localSizeId);
  } else {
    facts.localSizeX = s.localSize;
  }
  for (uint32_t type : s.pushVariableTypes)
    if (auto p = s.pushPointee.find(type); p != s.pushPointee.end())
      if (auto m = s.structMembers.find(p->second); m != s.structMembers.end() && m->second >= 3) facts.pushBase = true;
  return facts;
}

}  // namespace brdfgen
