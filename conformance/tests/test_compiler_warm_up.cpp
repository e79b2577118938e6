// CompilerWarmUp (gen/compiler.h): glslang's built-in tables built on a thread of their own while
// the process compiles. CTest runs this suite in a process of its own, so the tables are not built
// yet when it starts: the compiles below race the warm-up thread for them.
#include <gtest/gtest.h>

#include <vector>

#include "conformance/kernel/kernel.h"
#include "gen/compiler.h"
#include "gen/emitter.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

std::vector<uint32_t> lectureKernel(Language lang, Precision p) {
  const std::string include = emitInclude(presetKey("lecture"), {lang, p, "lecture"}).text;
  return conformance::buildCheckKernel(include, lang, p, conformance::Api::vulkan, "lecture").spirv;
}

struct Target {
  Language lang;
  Precision precision;
};
constexpr Target kTargets[] = {
    {Language::glsl, Precision::fp32}, {Language::hlsl, Precision::fp16}, {Language::glsl_es, Precision::fp32}};

TEST(CompilerWarmUp, ACompileWhileItRunsGivesTheSpirvOfOneAfterIt) {
  std::vector<std::vector<uint32_t>> during;
  {
    // WGSL is in the list to show it is passed over (glslang does not read it), not refused.
    const CompilerWarmUp warmUp({Language::glsl, Language::hlsl, Language::wgsl, Language::glsl_es});
    for (const Target& t : kTargets) during.push_back(lectureKernel(t.lang, t.precision));
  }
  ASSERT_EQ(during.size(), std::size(kTargets));
  for (size_t i = 0; i < std::size(kTargets); ++i) {
    EXPECT_GT(during[i].size(), 100u) << name(kTargets[i].lang);
    EXPECT_EQ(during[i], lectureKernel(kTargets[i].lang, kTargets[i].precision)) << name(kTargets[i].lang);
  }
}

TEST(CompilerWarmUp, ABadKernelAfterItIsStillReportedWithItsLine) {
  { const CompilerWarmUp warmUp({Language::glsl}); }
  CompileRequest req;
  req.label = "broken.comp";
  req.source = "#version 450\nlayout(local_size_x = 1) in;\nvoid main() { undeclared = 1.0; }\n";
  try {
    compile(req);
    FAIL() << "an undeclared name compiled";
  } catch (const CompileError& e) {
    EXPECT_EQ(e.line, 3) << e.what();
    EXPECT_NE(std::string(e.what()).find("undeclared"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace brdfgen
