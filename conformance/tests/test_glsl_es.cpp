// GLSL ES 3.10: the templates spelled with GLSL's words, `#version 310 es` kernels, compiled by
// glslang (ES profile, for the include contract and the Vulkan path) and by Mesa's GLSL compiler
// in its ES mode on the GL backend. fp32 only: ES has no 16-bit type, and llvmpipe evaluates
// mediump at 32 bits, so a mediump check would prove nothing about half precision.
#include <gtest/gtest.h>

#include <algorithm>

#include "conformance/backends/select.h"
#include "conformance/check/check.h"
#include "conformance/kernel/kernel.h"
#include "conformance/tests/cli_runner.h"
#include "gen/emitter.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

std::string esInclude(std::string_view preset) {
  return emitInclude(presetKey(preset), {Language::glsl_es, Precision::fp32, std::string(preset)}).text;
}

TEST(GlslEs, IncludesAreGlslsWordsWithAnEsHeaderAndNoFp16) {
  const std::string es = esInclude("lecture");
  const std::string glsl = emitInclude(presetKey("lecture"), {Language::glsl, Precision::fp32, "lecture"}).text;
  EXPECT_NE(es.find("#version 310 es"), std::string::npos);  // in the header comment: how to include it
  EXPECT_EQ(es.find("\n#version"), std::string::npos);       // but no #version of its own
  // the code below the header is GLSL's, byte for byte
  EXPECT_EQ(es.substr(es.find("#ifndef BRDF_DIRECT_INCLUDED")), glsl.substr(glsl.find("#ifndef BRDF_DIRECT_INCLUDED")));
  try {
    emitInclude(presetKey("lecture"), {Language::glsl_es, Precision::fp16, "lecture"});
    ADD_FAILURE() << "fp16 GLSL ES was emitted";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("mediump"), std::string::npos) << e.what();
  }
}

TEST(GlslEs, EveryPresetCompilesAsEs310) {
  for (const Preset& p : presets()) {
    const auto k = conformance::buildCheckKernel(esInclude(p.name), Language::glsl_es, Precision::fp32,
                                                 conformance::Api::vulkan, std::string(p.name));
    EXPECT_GT(k.spirv.size(), 100u) << p.name;
  }
}

// ES's rules, not GLSL 4.50's: an implicit int-to-float conversion is an error in ES, with its line.
TEST(GlslEs, AnEsOnlyErrorIsLocated) {
  std::string include = emitInclude(presetKey("lecture"), {Language::glsl, Precision::fp32, "lecture"}).text;
  const size_t at = include.find("    float NdotH = ");
  ASSERT_NE(at, std::string::npos);
  include.insert(at, "    float implicitlyConverted = 1;\n");
  const int line = 1 + static_cast<int>(std::count(include.begin(), include.begin() + static_cast<long>(at), '\n'));
  conformance::IncludeOrigin origin{"mine.glsl", {}};
  EXPECT_NO_THROW(
      conformance::buildCheckKernel(include, Language::glsl, Precision::fp32, conformance::Api::vulkan, "t", &origin));
  try {
    conformance::buildCheckKernel(include, Language::glsl_es, Precision::fp32, conformance::Api::vulkan, "t", &origin);
    ADD_FAILURE() << "GLSL ES accepted an implicit int-to-float conversion";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("mine.glsl:" + std::to_string(line)), std::string::npos) << e.what();
  }
}

// Every preset passes on the GL driver's ES front end, as on its desktop one.
TEST(GlslEs, EveryPresetPassesOnTheGlDriver) {
  std::unique_ptr<backends::Backend> gl;
  try {
    gl = backends::openBackend("opengl", "");
  } catch (const UserError& e) {
    GTEST_SKIP() << "no OpenGL backend: " << e.what();
  }
  for (const Preset& p : presets()) {
    conformance::CheckRequest req;
    req.key = presetKey(p.name);
    req.label = std::string(p.name);
    req.lang = Language::glsl_es;
    req.api = conformance::Api::opengl;
    req.selection.randomCount = 10000;
    const auto r = conformance::runCheck(req, *gl);
    EXPECT_TRUE(r.passed()) << p.name << ": " << r.total.fail << " failures";
    EXPECT_GT(r.total.vectors, 10000u);
  }
}

TEST(GlslEs, BackendAllHasTheEsPathAndFp16IsSkippedWithItsReason) {
  const auto all =
      testing::runCli("check --preset lecture --lang glsl-es --precision fp32 --backend all --vectors 2000");
  EXPECT_EQ(all.status, 0) << all.out << all.err;
  EXPECT_NE(all.out.find("glsl-es -> GL driver"), std::string::npos) << all.out;
  const auto half = testing::runCli("check --preset lecture --lang glsl-es --precision fp16 --backend opengl");
  EXPECT_EQ(half.status, 3) << half.err;
  EXPECT_NE(half.err.find("no 16-bit arithmetic type"), std::string::npos) << half.err;
}

}  // namespace
}  // namespace brdfgen
