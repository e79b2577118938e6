// The fragment stage as a conformance target: the emitted include #included in
// a fragment shader of a real graphics pipeline (backends/vulkan_graphics.h), one vector per
// pixel, judged with the same tolerance model as the compute stage. Skips with the reason
// when there is no Vulkan device.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "conformance/backends/vulkan_graphics.h"
#include "conformance/check/check.h"
#include "conformance/kernel/kernel.h"
#include "conformance/report/check_report.h"
#include "conformance/tests/cli_runner.h"
#include "conformance/tests/device_test.h"
#include "gen/emitter.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

class FragmentStage : public testing::SharedVulkanDeviceTest<> {
 protected:
  static conformance::CheckRequest request(const std::string& preset, Language lang, Precision p, Stage stage) {
    conformance::CheckRequest req;
    req.key = presetKey(preset);
    req.label = preset;
    req.lang = lang;
    req.precision = p;
    req.stage = stage;
    req.selection = vectors::defaultSelection();  // every category
    req.selection.randomCount = 3000;
    return req;
  }
};

// Every preset in glsl/hlsl x fp32/fp16 passes through the fragment shader.
TEST_F(FragmentStage, EveryPresetPassesInEveryTarget) {
  int ran = 0;
  for (const auto& preset : presets())
    for (Language lang : {Language::glsl, Language::hlsl})
      for (Precision p : {Precision::fp32, Precision::fp16}) {
        if (p == Precision::fp16 && !backend_->device().shaderFloat16) continue;
        SCOPED_TRACE(std::string(preset.name) + " " + std::string(name(lang)) + " " + std::string(name(p)));
        const auto r = conformance::runCheck(request(std::string(preset.name), lang, p, Stage::fragment), *backend_);
        EXPECT_TRUE(r.passed()) << conformance::formatCheckTable(r) << conformance::formatFailures(r);
        EXPECT_EQ(r.categories.size(), vectors::categories().size());
        EXPECT_GT(r.total.vectors, 3000u);
        ++ran;
      }
  EXPECT_GT(ran, 0);
}

// The fragment path really evaluates the include per pixel: its outputs are the compute
// stage's within the tolerance, vector by vector, on the same stream (and on lavapipe the
// two stages agree bit for bit except where one flushes subnormals: see docs/pictures.md).
TEST_F(FragmentStage, AgreesWithComputeOnTheSameVectors) {
  const auto req = request("lecture", Language::glsl, Precision::fp32, Stage::compute);
  auto frag = req;
  frag.stage = Stage::fragment;
  const auto cross = conformance::runCross({req, frag}, {backend_, backend_});
  ASSERT_EQ(cross.paths.size(), 2u);
  EXPECT_TRUE(cross.paths[0].passed());
  EXPECT_TRUE(cross.paths[1].passed());
  EXPECT_EQ(cross.paths[0].total.vectors, cross.paths[1].total.vectors);
  for (const auto& [category, ulps] : cross.maxDisagreementUlps) {
    if (category == "random") {
      EXPECT_EQ(ulps, 0.0) << "compute and fragment differ on random vectors";
    }
  }
}

// Where the stages differ (filament's subnormal vectors on lavapipe), say how: one stage's
// result is zero or subnormal where the other's is not, i.e. subnormals flushed, which the
// Vulkan precision rules allow (both stay inside the tolerance).
TEST_F(FragmentStage, DisagreementsAreFlushedSubnormals) {
  auto req = request("filament", Language::glsl, Precision::fp32, Stage::compute);
  req.selection.categories = {vectors::categoryIndex("subnormal")};
  auto frag = req;
  frag.stage = Stage::fragment;
  conformance::PathRun compute(req, *backend_), fragment(frag, *backend_);
  vectors::VectorStream stream(req.selection);
  std::vector<vectors::BrdfInput> in(4096);
  std::vector<uint8_t> cat(in.size());
  const size_t n = stream.next(in, cat);
  ASSERT_GT(n, 0u);
  std::vector<float> a(n * 3), b(n * 3);
  compute.process({in.data(), n}, {cat.data(), n}, a);
  fragment.process({in.data(), n}, {cat.data(), n}, b);
  size_t differ = 0, flushed = 0, flushedInFragment = 0;
  for (size_t i = 0; i < n * 3; ++i) {
    if (a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))) continue;
    ++differ;
    const auto tiny = [](float x) { return x == 0 || std::fpclassify(x) == FP_SUBNORMAL; };
    if (tiny(a[i]) || tiny(b[i])) ++flushed;
    if (tiny(b[i]) && !tiny(a[i])) ++flushedInFragment;
  }
  std::printf(
      "  subnormal category, filament glsl fp32: %zu of %zu channels differ between the stages; %zu of them "
      "with one side zero/subnormal (%zu smaller in the fragment stage)\n",
      differ, n * 3, flushed, flushedInFragment);
  EXPECT_EQ(flushed, differ) << "the stages differ by more than flushed subnormals";
  EXPECT_TRUE(compute.finish().passed());
  EXPECT_TRUE(fragment.finish().passed());
}

// A broken include fails in the fragment stage too (the Fresnel exponent 5 -> 4).
TEST_F(FragmentStage, BrokenIncludeFails) {
  for (Precision p : {Precision::fp32, Precision::fp16}) {
    if (p == Precision::fp16 && !backend_->device().shaderFloat16) continue;
    const Syntax syntax(Language::glsl, p);
    std::string include = emitInclude(presetKey("lecture"), {Language::glsl, p, "lecture"}).text;
    const std::string from = spell("pow(1.0 - VdotH, 5.0)", syntax), to = spell("pow(1.0 - VdotH, 4.0)", syntax);
    const size_t at = include.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    include.replace(at, from.size(), to);
    auto req = request("lecture", Language::glsl, p, Stage::fragment);
    req.includeText = include;
    const auto r = conformance::runCheck(req, *backend_);
    EXPECT_FALSE(r.passed()) << name(p) << "\n" << conformance::formatCheckTable(r);
    EXPECT_GT(r.total.fail, 0u);
  }
}

// The pixel <-> vector mapping: more vectors than one row, a count that leaves the last row
// partly empty, and the inputs of vector i come back as the output of vector i.
TEST_F(FragmentStage, EveryVectorLandsOnItsOwnPixel) {
  auto program = backends::fragmentCheckProgram(
      *backend_, conformance::buildFragmentCheckKernel(
                     emitInclude(presetKey("lecture"), {Language::glsl, Precision::fp32, "lecture"}).text,
                     Language::glsl, Precision::fp32, "mapping"));
  const uint32_t count = backends::kFragmentCheckWidth * 3 + 17;
  std::vector<float> in(size_t(count) * vectors::kInputFloats), out(size_t(count) * 3, -1.0f);
  for (uint32_t i = 0; i < count; ++i) {
    vectors::BrdfInput v{};
    v.n[2] = v.v[2] = v.l[2] = 1;  // v = l = n: diffuse albedo * (1 - F) / pi-ish, monotonic in albedo
    v.albedo[0] = v.albedo[1] = v.albedo[2] = float(i) / count;
    v.roughness = 0.5f;
    v.f0[0] = v.f0[1] = v.f0[2] = 0.04f;
    std::memcpy(&in[size_t(i) * vectors::kInputFloats], &v, sizeof v);
  }
  program->run(in, out, count);
  for (uint32_t i = 1; i < count; ++i) ASSERT_GT(out[i * 3], out[(i - 1) * 3]) << "vector " << i;
}

TEST_F(FragmentStage, OnlyOnVulkan) {
  auto cpu = backends::openBackend("cpu", "");
  EXPECT_THROW(backends::fragmentCheckProgram(*cpu, {}), UserError);
  auto req = request("lecture", Language::glsl, Precision::fp32, Stage::fragment);
  req.api = conformance::Api::cpu;
  EXPECT_THROW(conformance::runCheck(req, *cpu), UserError);
}

TEST(FragmentStageCli, StageAllReportsBothStagesAndBadStageIsExit2) {
  const auto bad = testing::runCli("check --preset lecture --stage vertex");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("unknown stage 'vertex'"), std::string::npos) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  const auto gl = testing::runCli("check --preset lecture --stage fragment --backend cpu");
  EXPECT_EQ(gl.status, 2) << gl.err;
  const auto all = testing::runCli("check --preset lecture --lang glsl --precision fp32 --stage all --vectors 2000");
  if (all.err.find("no Vulkan") != std::string::npos || all.err.find("Vulkan loader") != std::string::npos)
    GTEST_SKIP() << "no Vulkan device: " << all.err;
  EXPECT_EQ(all.status, 0) << all.out << all.err;
  EXPECT_NE(all.out.find("compute vs fragment stage"), std::string::npos) << all.out;
  EXPECT_NE(all.out.find("fragment shader"), std::string::npos) << all.out;
  EXPECT_NE(all.out.find("PASS on every path"), std::string::npos) << all.out;
  const std::string json =
      (std::filesystem::temp_directory_path() / ("brdfgen_stage_" + std::to_string(::getpid()) + ".json")).string();
  const auto frag = testing::runCli(
      "check --preset gltf --lang hlsl --precision fp32 --stage fragment --vectors 1000 --json " + json);
  EXPECT_EQ(frag.status, 0) << frag.out << frag.err;
  EXPECT_NE(frag.out.find("stage: fragment"), std::string::npos) << frag.out;
  EXPECT_NE(testing::slurp(json).find("\"stage\": \"fragment\""), std::string::npos) << testing::slurp(json);
  std::filesystem::remove(json);
}

}  // namespace
}  // namespace brdfgen
