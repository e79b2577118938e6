// glslang's crashes and misleading errors on an include brdfgen did not write: the crash is
// located by bisecting the include's prefixes in child processes (gen/crash_location.h,
// cli/options.cpp), and fp16 HLSL's (Struct)0 gets a hint that fits it.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "conformance/kernel/kernel.h"
#include "conformance/tests/cli_runner.h"
#include "conformance/tests/test_data.h"
#include "gen/crash_location.h"
#include "model/error.h"

namespace brdfgen {
namespace {

using testing::runCli;

using testing::dataPath;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* const kInclude =
    "// a comment with a brace {\n"                  // 1
    "#ifndef GUARD\n"                                // 2
    "#define GUARD\n"                                // 3
    "#define kSpec half4(0.04, 0.04, 0.04, 0.96)\n"  // 4
    "half f(half m)\n"                               // 5
    "{\n"                                            // 6
    "    half s = kSpec.a;\n"                        // 7
    "    return s - m * s;\n"                        // 8
    "}\n"                                            // 9
    "#endif\n";                                      // 10

TEST(CrashLocation, PrefixesAreClosedWithTheIncludesOpenBracesAndConditionals) {
  EXPECT_EQ(includePrefix(kInclude, 7, false),
            std::string(kInclude).substr(0, std::string(kInclude).find("    return")));
  const std::string closed = includePrefix(kInclude, 7, true);
  EXPECT_EQ(closed.substr(closed.size() - 9), "}\n#endif\n") << closed;
  // the comment's brace opens nothing
  EXPECT_EQ(includePrefix(kInclude, 4, true), includePrefix(kInclude, 4, false) + "#endif\n");
  EXPECT_EQ(lineCount(kInclude), 10u);
}

// A fake compiler that crashes once the line using kSpec is read, and one that crashes only on
// a complete function (a crash after the function's body is parsed, as glslang's constant folding
// of a statement may be): the bisection finds line 7 with both, the second through the closed
// prefixes.
TEST(CrashLocation, BisectionNamesTheFirstLineWhoseInclusionCrashes) {
  int probes = 0;
  const auto atRead = [&](const std::string& t) { return ++probes, t.find("kSpec.a") != std::string::npos; };
  EXPECT_EQ(firstCrashingLine(kInclude, atRead), 7u);
  EXPECT_LE(probes, 2 * 6) << "a bisection, not a scan";
  const auto atFunctionEnd = [](const std::string& t) {
    return t.find("kSpec.a") != std::string::npos && t.find("}\n", t.find("kSpec.a")) != std::string::npos;
  };
  EXPECT_EQ(firstCrashingLine(kInclude, atFunctionEnd), 7u);
  EXPECT_EQ(firstCrashingLine(kInclude, [](const std::string&) { return false; }), 0u);
}

TEST(CrashLocation, TheMessageNamesTheMacroAndHintsAtDeclarationsOnlyOnDeclarations) {
  const std::string expression = crashMessage("urp.hlsl", kInclude, 7, "Segmentation fault");
  EXPECT_EQ(expression.rfind("urp.hlsl:7: glslang crashed compiling this line (a glslang bug, not an error in your "
                             "code); rewrite this expression, which uses the macro kSpec (urp.hlsl:4: ",
                             0),
            0u)
      << expression;
  EXPECT_EQ(expression.find("declaration"), std::string::npos) << expression;
  const std::string declaration = crashMessage("urp.hlsl", kInclude, 5, "Segmentation fault");
  EXPECT_NE(declaration.find("urp.hlsl:5: glslang crashed compiling this line"), std::string::npos) << declaration;
  EXPECT_NE(declaration.find("check the declaration syntax"), std::string::npos) << declaration;
  EXPECT_EQ(crashMessage("urp.hlsl", kInclude, 8, "x").find("macro"), std::string::npos);
}

// Unity URP's kDielectricSpec.a in half precision crashes glslang 12 (valid HLSL): check names the
// line and the macro, says it is glslang's bug, and does not point at declaration syntax. The
// rewrite the message asks for compiles.
TEST(IncludeFrontEndCrash, AGlslangCrashOnValidHalfCodeNamesItsLineAndMacro) {
  const std::string file = dataPath("urp_metallic_half.hlsl");
  const auto r = runCli("check --include " + file + " --preset lecture --lang hlsl --precision fp16 --vectors 10");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("urp_metallic_half.hlsl:17: glslang crashed compiling this line (a glslang bug, not an error "
                       "in your code); rewrite this expression, which uses the macro kDielectricSpec"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("declaration"), std::string::npos) << r.err;
  std::string rewritten = readFile(file);
  const std::string from = "half oneMinusDielectricSpec = kDielectricSpec.a;";
  ASSERT_NE(rewritten.find(from), std::string::npos);
  rewritten.replace(rewritten.find(from), from.size(), "half oneMinusDielectricSpec = (half)(1.0 - 0.04);");
  EXPECT_NO_THROW(
      conformance::buildCheckKernel(rewritten, Language::hlsl, Precision::fp16, conformance::Api::vulkan, "urp"));
}

// (BRDFData)0 in fp16 HLSL: glslang's "can't convert" is about the int 0 and the struct's half
// members, not about an intrinsic returning float.
TEST(HlslFp16Hints, AStructBuiltFromZeroGetsTheStructHint) {
  const std::string file = dataPath("urp_brdfdata_half.hlsl");
  const conformance::IncludeOrigin origin{file, {}};
  try {
    conformance::buildCheckKernel(readFile(file), Language::hlsl, Precision::fp16, conformance::Api::vulkan, "urp",
                                  &origin);
    ADD_FAILURE() << "compiled";
  } catch (const UserError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("urp_brdfdata_half.hlsl:18: "), std::string::npos) << m;
    EXPECT_NE(m.find("cannot build a struct with 16-bit members from the int 0 ((BRDFData)0"), std::string::npos) << m;
    EXPECT_EQ(m.find("returns float from dot"), std::string::npos) << m;
  }
  // the same line in fp32 compiles: the hint is fp16's
  EXPECT_NO_THROW(conformance::buildCheckKernel(readFile(file), Language::hlsl, Precision::fp32,
                                                conformance::Api::vulkan, "urp", &origin));
}

}  // namespace
}  // namespace brdfgen
