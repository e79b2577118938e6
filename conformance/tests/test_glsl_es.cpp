// GLSL ES 3.10: the templates spelled with GLSL's words, `#version 310 es` kernels, compiled by
// glslang (ES profile, for the include contract and the Vulkan path) and by Mesa's GLSL compiler
// on the GL backend's OpenGL ES 3.2 context, as compute and as a `300 es` fragment stage. fp32
// only: ES has no 16-bit type, and llvmpipe evaluates mediump at 32 bits.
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

// The opengl backend, or a skip with the reason when it has no ES 3.2 context.
#define BRDFGEN_OPEN_GL_ES(gl)                         \
  std::unique_ptr<backends::Backend> gl;               \
  try {                                                \
    gl = backends::openBackend("opengl", "");          \
  } catch (const UserError& e) {                       \
    GTEST_SKIP() << "no OpenGL backend: " << e.what(); \
  }                                                    \
  if (gl->device().esContext.empty()) GTEST_SKIP() << gl->device().name << " gives no OpenGL ES 3.2 context"

conformance::CheckResult checkEs(backends::Backend& gl, std::string_view preset, Stage stage,
                                 const std::string& include = "", uint64_t vectors = 10000) {
  conformance::CheckRequest req;
  req.key = presetKey(preset);
  req.label = std::string(preset);
  req.lang = Language::glsl_es;
  req.api = conformance::Api::opengl;
  req.stage = stage;
  req.includeText = include;
  req.selection.randomCount = vectors;
  return conformance::runCheck(req, gl);
}

// Every preset passes on the ES context, and the check names that context, not the GL 4.5 one.
TEST(GlslEs, EveryPresetPassesOnTheEsContext) {
  BRDFGEN_OPEN_GL_ES(gl);
  EXPECT_TRUE(gl->device().esContext.starts_with("OpenGL ES 3.2")) << gl->device().esContext;
  for (const Preset& p : presets()) {
    const auto r = checkEs(*gl, p.name, Stage::compute);
    EXPECT_TRUE(r.passed()) << p.name << ": " << r.total.fail << " failures";
    EXPECT_GT(r.total.vectors, 10000u);
    EXPECT_TRUE(r.device.driverInfo.starts_with("OpenGL ES 3.2")) << p.name << ": " << r.device.driverInfo;
  }
}

// The 300 es fragment stage on the ES context: a few presets, as the Vulkan fragment stage runs them.
TEST(GlslEs, FragmentStagePassesOnTheEsContext) {
  BRDFGEN_OPEN_GL_ES(gl);
  for (std::string_view preset : {"lecture", "filament-2024", "unity-urp", "babylon"}) {
    conformance::CheckResult r;
    try {
      r = checkEs(*gl, preset, Stage::fragment);
    } catch (const UserError& e) {
      if (std::string(e.what()).find("GL_EXT_color_buffer_float") != std::string::npos) GTEST_SKIP() << e.what();
      throw;
    }
    EXPECT_TRUE(r.passed()) << preset << ": " << r.total.fail << " failures";
    EXPECT_GT(r.total.vectors, 10000u);
    EXPECT_TRUE(r.device.driverInfo.starts_with("OpenGL ES 3.2")) << preset << ": " << r.device.driverInfo;
  }
}

// A one-term change (the Fresnel's exponent) fails on the ES context in both stages: the ES paths
// tell formulas apart as the desktop ones do.
TEST(GlslEs, AOneTermMutantFailsOnTheEsContext) {
  BRDFGEN_OPEN_GL_ES(gl);
  std::string mutant = esInclude("lecture");
  const std::string from = "pow(1.0 - VdotH, 5.0)";
  const size_t at = mutant.find(from);
  ASSERT_NE(at, std::string::npos);
  mutant.replace(at, from.size(), "pow(1.0 - VdotH, 4.0)");
  for (Stage stage : {Stage::compute, Stage::fragment}) {
    const auto r = checkEs(*gl, "lecture", stage, mutant);
    EXPECT_FALSE(r.passed()) << conformance::name(stage);
    EXPECT_GT(r.total.fail, 100u) << conformance::name(stage);
  }
}

// GLSL ES kernels run on the ES context, which names itself; desktop GLSL stays on the GL 4.5
// context; `brdfgen devices` lists the ES context beside it.
TEST(GlslEs, TheEsContextRunsEsKernelsAndNamesItself) {
  BRDFGEN_OPEN_GL_ES(gl);
  auto program = gl->load(conformance::buildCheckKernel(esInclude("lecture"), Language::glsl_es, Precision::fp32,
                                                        conformance::Api::opengl, "lecture"));
  ASSERT_NE(program->device(), nullptr);
  EXPECT_EQ(program->device()->apiVersion, gl->device().esContext);
  EXPECT_EQ(program->device()->name, gl->device().name);  // the same device, its other context
  auto desktop = gl->load(conformance::buildCheckKernel(
      emitInclude(presetKey("lecture"), {Language::glsl, Precision::fp32, "lecture"}).text, Language::glsl,
      Precision::fp32, conformance::Api::opengl, "lecture"));
  ASSERT_NE(desktop->device(), nullptr);
  EXPECT_EQ(desktop->device()->apiVersion, gl->device().apiVersion);
  const auto devices = testing::runCli("devices");
  EXPECT_NE(devices.out.find("GLSL ES on " + gl->device().esContext), std::string::npos) << devices.out;
}

TEST(GlslEs, CheckNamesTheEsContextInBothStages) {
  BRDFGEN_OPEN_GL_ES(gl);
  for (const char* stage : {"compute", "fragment"}) {
    const auto r = testing::runCli(std::string("check --preset lecture --lang glsl-es --backend opengl --vectors 2000 "
                                               "--stage ") +
                                   stage);
    EXPECT_EQ(r.status, 0) << stage << r.out << r.err;
    EXPECT_NE(r.out.find("(opengl " + gl->device().driver + ", " + gl->device().esContext + ")"), std::string::npos)
        << stage << r.out;
  }
  const auto desktopFragment = testing::runCli("check --preset lecture --lang glsl --backend opengl --stage fragment");
  EXPECT_EQ(desktopFragment.status, 2) << desktopFragment.out << desktopFragment.err;
}

TEST(GlslEs, BackendAllHasTheEsPathAndFp16IsSkippedWithItsReason) {
  const auto all =
      testing::runCli("check --preset lecture --lang glsl-es --precision fp32 --backend all --vectors 2000");
  EXPECT_EQ(all.status, 0) << all.out << all.err;
  EXPECT_NE(all.out.find("glsl-es -> GL ES 3.2 context"), std::string::npos) << all.out;
  EXPECT_NE(all.out.find("glsl-es -> GL ES fragment"), std::string::npos) << all.out;
  const auto half = testing::runCli("check --preset lecture --lang glsl-es --precision fp16 --backend opengl");
  EXPECT_EQ(half.status, 3) << half.err;
  EXPECT_NE(half.err.find("no 16-bit arithmetic type"), std::string::npos) << half.err;
}

}  // namespace
}  // namespace brdfgen
