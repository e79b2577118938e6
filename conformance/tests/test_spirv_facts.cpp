// gen/spirv_facts.h, text in, facts out (in the manner of SPIRV-Tools' pass tests): each case
// is a SPIR-V assembly module, assembled here, and the facts the Vulkan backend checks at load
// time (the local size, whether the push block has `base`) read back from it. No device.
#include <gtest/gtest.h>
#include <spirv-tools/libspirv.hpp>

#include <string>
#include <vector>

#include "gen/spirv_facts.h"
#include "model/error.h"

namespace brdfgen {
namespace {

std::vector<uint32_t> assemble(const std::string& body) {
  const std::string text = R"(OpCapability Shader
OpMemoryModel Logical GLSL450
OpEntryPoint GLCompute %main "main"
)" + body + R"(
%void = OpTypeVoid
%fn = OpTypeFunction %void
%main = OpFunction %void None %fn
%entry = OpLabel
OpReturn
OpFunctionEnd
)";
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_1);
  std::vector<uint32_t> words;
  EXPECT_TRUE(tools.Assemble(text, &words)) << text;
  return words;
}

TEST(SpirvFacts, LocalSizeModeGivesTheSize) {
  const auto f = computeKernelFacts(assemble("OpExecutionMode %main LocalSize 64 1 1"), "k");
  ASSERT_TRUE(f.localSizeX);
  EXPECT_EQ(*f.localSizeX, 64u);
  EXPECT_FALSE(f.pushBase);
}

TEST(SpirvFacts, AWorkgroupSizeBuiltinOverridesTheMode) {
  const auto f = computeKernelFacts(assemble(R"(OpExecutionMode %main LocalSize 64 1 1
OpDecorate %wg BuiltIn WorkgroupSize
%uint = OpTypeInt 32 0
%v3 = OpTypeVector %uint 3
%x = OpConstant %uint 128
%one = OpConstant %uint 1
%wg = OpConstantComposite %v3 %x %one %one)"),
                                    "k");
  ASSERT_TRUE(f.localSizeX);
  EXPECT_EQ(*f.localSizeX, 128u);
}

TEST(SpirvFacts, ASpecialisationConstantCountsWithItsDefault) {
  const auto f = computeKernelFacts(assemble(R"(OpExecutionMode %main LocalSize 1 1 1
OpDecorate %x SpecId 0
OpDecorate %wg BuiltIn WorkgroupSize
%uint = OpTypeInt 32 0
%v3 = OpTypeVector %uint 3
%x = OpSpecConstant %uint 32
%one = OpConstant %uint 1
%wg = OpSpecConstantComposite %v3 %x %one %one)"),
                                    "k");
  ASSERT_TRUE(f.localSizeX);
  EXPECT_EQ(*f.localSizeX, 32u);
}

TEST(SpirvFacts, LocalSizeIdReadsItsConstant) {
  const auto f = computeKernelFacts(assemble(R"(OpExecutionModeId %main LocalSizeId %x %one %one
%uint = OpTypeInt 32 0
%x = OpConstant %uint 16
%one = OpConstant %uint 1)"),
                                    "k");
  ASSERT_TRUE(f.localSizeX);
  EXPECT_EQ(*f.localSizeX, 16u);
}

TEST(SpirvFacts, NoLocalSizeIsUnknownNotZero) { EXPECT_FALSE(computeKernelFacts(assemble(""), "k").localSizeX); }

std::string pushBlock(int members) {
  std::string m;
  for (int i = 0; i < members; ++i) m += " %uint";
  return "OpExecutionMode %main LocalSize 64 1 1\n%uint = OpTypeInt 32 0\n%push = OpTypeStruct" + m +
         "\n%ptr = OpTypePointer PushConstant %push\n%pc = OpVariable %ptr PushConstant";
}

TEST(SpirvFacts, APushBlockOfThreeMembersHasBase) {
  EXPECT_TRUE(computeKernelFacts(assemble(pushBlock(3)), "k").pushBase);
  EXPECT_FALSE(computeKernelFacts(assemble(pushBlock(2)), "k").pushBase);
}

TEST(SpirvFacts, AThreeMemberStructThatIsNotPushedIsNotBase) {
  const auto f = computeKernelFacts(assemble(R"(%uint = OpTypeInt 32 0
%s = OpTypeStruct %uint %uint %uint
%ptr = OpTypePointer Private %s
%v = OpVariable %ptr Private)"),
                                    "k");
  EXPECT_FALSE(f.pushBase);
}

TEST(SpirvFacts, AnInvalidModuleIsAnErrorNamingTheKernel) {
  for (std::vector<uint32_t> words : {std::vector<uint32_t>{1, 2, 3, 4, 5, 6}, std::vector<uint32_t>{}, [] {
                                        auto w = assemble("OpExecutionMode %main LocalSize 64 1 1");
                                        w.back() = (3u << 16) | w.back();  // OpFunctionEnd runs past the end
                                        return w;
                                      }()}) {
    try {
      computeKernelFacts(words, "my-kernel");
      ADD_FAILURE() << "accepted " << words.size() << " words";
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find("kernel 'my-kernel' is not a valid SPIR-V module"), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace brdfgen
