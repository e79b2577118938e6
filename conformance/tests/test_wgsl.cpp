// WGSL: the templates spelled in WGSL, held to the include contract, compiled by both of the
// web's compilers (naga to SPIR-V on the Vulkan device; Tint inside Dawn, on Dawn's adapter)
// and judged as GLSL and HLSL are. Without Node.js or the npm packages each test skips with
// the reason (NodeWorker::unavailableReason names what to install), never passes.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>

#include "conformance/backends/kernel_abi.h"
#include "conformance/backends/select.h"
#include "conformance/backends/wgsl/node_worker.h"
#include "conformance/check/check.h"
#include "conformance/check/identify.h"
#include "conformance/kernel/kernel.h"
#include "conformance/tests/cli_runner.h"
#include "conformance/tests/test_data.h"
#include "conformance/vectors/vectors.h"
#include "gen/emitter.h"
#include "gen/wgsl_declarations.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

using testing::runCli;

#define BRDFGEN_NEEDS_NODE() \
  if (const std::string why = backends::wgsl::NodeWorker::unavailableReason(); !why.empty()) GTEST_SKIP() << why

std::string wgslInclude(std::string_view preset, Precision p = Precision::fp32) {
  return emitInclude(presetKey(preset), {Language::wgsl, p, std::string(preset)}).text;
}

TEST(WgslDeclarations, RewritesEachCStyleDeclaration) {
  EXPECT_EQ(wgslDeclarations("real3 F_Schlick(real VdotH, real3 f0, real f90)\n{"),
            "fn F_Schlick(VdotH: real, f0: real3, f90: real) -> real3\n{");
  EXPECT_EQ(wgslDeclarations("    real k = a * a;\n    return k;"), "    let k: real = a * a;\n    return k;");
  // assigned again: a var
  EXPECT_EQ(wgslDeclarations("    real3 s = x;\n    s = s + y;"), "    var s: real3 = x;\n    s = s + y;");
  EXPECT_EQ(wgslDeclarations("    real3 s = x;\n    s += y;"), "    var s: real3 = x;\n    s += y;");
  EXPECT_EQ(wgslDeclarations("    real3 l;"), "    var l: real3;");
  // comments and expressions pass through
  EXPECT_EQ(wgslDeclarations("// real x = 1.0;\n    return real3(a) * b;"),
            "// real x = 1.0;\n    return real3(a) * b;");
  // what WGSL cannot take this way is brdfgen's own bug: refused, never emitted half-right
  EXPECT_THROW(wgslDeclarations("real3 Light_Point(real3 c, out real3 l)"), std::logic_error);
  EXPECT_THROW(wgslDeclarations("#define X 1"), std::logic_error);
}

TEST(WgslInclude, HasNoPreprocessorAndEveryGlobalIsPrefixed) {
  for (const Preset& preset : presets())
    for (Precision p : {Precision::fp32, Precision::fp16}) {
      const std::string inc = wgslInclude(preset.name, p);
      std::istringstream lines(inc);
      int globals = 0;
      bool seenCode = false;
      for (std::string line; std::getline(lines, line);) {
        EXPECT_NE(line.rfind("#", 0), 0u) << preset.name << ": " << line;
        if (line.empty() || line.rfind("//", 0) == 0) continue;
        if (!seenCode && p == Precision::fp16) {
          EXPECT_EQ(line, "enable f16;") << preset.name;
        }
        seenCode = true;
        std::smatch m;
        if (std::regex_search(line, m, std::regex(R"(^(?:fn|const) (\w+))"))) {
          ++globals;
          EXPECT_EQ(m[1].str().rfind("brdf_", 0), 0u) << m[1] << " in " << preset.name;
        }
      }
      EXPECT_GE(globals, 5) << preset.name;
      const std::string entry = conformance::entryPointSignature(Language::wgsl, p);
      EXPECT_NE(inc.find(entry), std::string::npos) << preset.name << " lacks " << entry;
    }
}

// The kernel ABI once: the push block's fields from one list, the record's stride from
// kInputFloats, in every language and api.
TEST(KernelAbi, EveryKernelTextComesFromTheOneList) {
  using conformance::Api;
  EXPECT_EQ(sizeof(backends::PushConstants), backends::kPushFields.size() * sizeof(uint32_t));
  const std::pair<Language, Api> targets[] = {{Language::glsl, Api::vulkan},
                                              {Language::glsl, Api::opengl},
                                              {Language::hlsl, Api::vulkan},
                                              {Language::wgsl, Api::vulkan},
                                              {Language::wgsl, Api::dawn}};
  for (const auto& [lang, api] : targets) {
    const std::string k = conformance::checkKernelSource(lang, Precision::fp32, api, conformance::includeName(lang));
    const std::string block = conformance::pushBlock(lang, api);
    EXPECT_NE(k.find(block), std::string::npos) << name(lang);
    for (std::string_view f : backends::kPushFields)
      EXPECT_NE(block.find(std::string(f)), std::string::npos) << name(lang) << ": " << f;
    EXPECT_NE(k.find(conformance::push(api, "count")), std::string::npos) << name(lang);
    EXPECT_NE(k.find("i * " + std::to_string(vectors::kInputFloats)), std::string::npos) << name(lang);
  }
}

TEST(WgslInclude, EveryPresetCompilesWithNagaAndValidates) {
  BRDFGEN_NEEDS_NODE();
  for (const Preset& preset : presets())
    for (Precision p : {Precision::fp32, Precision::fp16}) {
      const auto k = conformance::buildCheckKernel(wgslInclude(preset.name, p), Language::wgsl, p,
                                                   conformance::Api::vulkan, std::string(preset.name));
      EXPECT_GT(k.spirv.size(), 100u) << preset.name << " " << name(p);
    }
}

// The include contract holds for WGSL: no binding, no entry point, located errors.
TEST(WgslInclude, BindingsEntryPointsAndErrorsAreLocated) {
  BRDFGEN_NEEDS_NODE();
  const std::string good = wgslInclude("lecture");
  conformance::IncludeOrigin origin{"mine.wgsl", {}};
  auto error = [&](const std::string& text, conformance::Api api) {
    try {
      conformance::buildCheckKernel(text, Language::wgsl, Precision::fp32, api, "t", &origin);
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error(good, conformance::Api::vulkan), "");
  const std::string bound = "// a binding\n@group(0) @binding(3) var<uniform> mine: vec4f;\n" + good;
  EXPECT_EQ(error(bound, conformance::Api::vulkan).rfind("mine.wgsl:2: the include declares a resource binding", 0), 0u)
      << error(bound, conformance::Api::vulkan);
  const std::string entry = good + "\n@compute @workgroup_size(1)\nfn brdf_other() {}\n";
  EXPECT_NE(error(entry, conformance::Api::dawn).find("declares an entry point"), std::string::npos);
  // a syntax error on the include's line 12 is reported there, not in the kernel
  std::string broken = good;
  size_t at = 0;
  for (int line = 1; line < 12; ++line) at = broken.find('\n', at) + 1;
  broken.insert(at, "let oops = ;\n");
  EXPECT_NE(error(broken, conformance::Api::vulkan).find("mine.wgsl:12:"), std::string::npos)
      << error(broken, conformance::Api::vulkan);
  // no brdf_direct: named with the signature the kernel calls
  std::string renamed = std::regex_replace(good, std::regex("fn brdf_direct\\("), "fn brdf_direct2(");
  EXPECT_NE(error(renamed, conformance::Api::vulkan).find("defines no fn brdf_direct(n: vec3f"), std::string::npos)
      << error(renamed, conformance::Api::vulkan);
}

// node-webgpu crashes when the garbage collector takes a Dawn object a live device still uses
// (the GPU instance): the worker keeps every one referenced. A collection between two programs
// (and a naga compile, whose WebAssembly allocations start one) leaves Dawn running.
TEST(WgslWorker, DawnSurvivesGarbageCollectionBetweenPrograms) {
  BRDFGEN_NEEDS_NODE();
  auto dawn = backends::openBackend("dawn", "");
  const std::string include = wgslInclude("lecture");
  std::vector<float> in(64 * vectors::kInputFloats, 0.5f), out(64 * vectors::kOutputFloats);
  for (int round = 0; round < 2; ++round) {
    auto program = dawn->load(
        conformance::buildCheckKernel(include, Language::wgsl, Precision::fp32, conformance::Api::dawn, "gc"));
    EXPECT_TRUE(backends::wgsl::NodeWorker::instance().request({{"op", "gc"}}).value("ok", false));
    program->run(in, out, 64);
    EXPECT_TRUE(std::isfinite(out[0]));
  }
}

class WgslCheck : public ::testing::Test {
 protected:
  static conformance::CheckResult check(const std::string& backend, std::string_view preset, Precision p,
                                        const std::string& include = "") {
    auto device = backends::openBackend(backend, "");
    conformance::CheckRequest req;
    req.key = presetKey(preset);
    req.label = std::string(preset);
    req.lang = Language::wgsl;
    req.precision = p;
    req.api = conformance::apiOf(backend);
    req.includeText = include;
    req.selection.randomCount = 20000;
    return conformance::runCheck(req, *device);
  }
};

// brdfgen's own WGSL includes pass on both compilers, as their GLSL and HLSL do.
TEST_F(WgslCheck, PresetsPassOnNagaAndOnDawn) {
  BRDFGEN_NEEDS_NODE();
  for (std::string_view preset : {"lecture", "filament-2024", "unity-urp", "bevy", "babylon"}) {
    for (Precision p : {Precision::fp32, Precision::fp16}) {
      const auto r = check("naga", preset, p);
      EXPECT_TRUE(r.passed()) << preset << " " << name(p) << " naga: " << r.total.fail << " failures";
      EXPECT_GT(r.total.vectors, 20000u);
    }
    const auto r = check("dawn", preset, Precision::fp32);
    EXPECT_TRUE(r.passed()) << preset << " dawn: " << r.total.fail << " failures";
    EXPECT_EQ(r.device.backend, "dawn");
  }
}

// A one-term change in each family of a WGSL include (D, G, F, the denominator, the diffuse lobe
// and its split) fails on both compilers: the WGSL paths tell formulas apart as GLSL's do.
TEST_F(WgslCheck, OneTermMutantsFailOnBoth) {
  BRDFGEN_NEEDS_NODE();
  struct Mutant {
    const char* term;
    const char* from;
    const char* to;
  };
  const Mutant mutants[] = {
      {"D", "denomToSquare * denomToSquare)", "denomToSquare)"},
      {"G", "/ 8.0;", "/ 4.0;"},
      {"F", "pow(1.0 - VdotH, 5.0)", "pow(1.0 - VdotH, 4.0)"},
      {"denominator", "(4.0 * max(", "(2.0 * max("},
      {"diffuse", "return NdotL;", "return NdotL * 0.9;"},
      {"split", "* (1.0 - metalness)", "* (1.0 - 0.5 * metalness)"},
  };
  const std::string own = wgslInclude("lecture");
  for (const Mutant& m : mutants) {
    std::string mutant = own;
    const size_t at = mutant.find(m.from);
    ASSERT_NE(at, std::string::npos) << m.term << ": " << m.from;
    mutant.replace(at, std::string_view(m.from).size(), m.to);
    for (const char* backend : {"naga", "dawn"}) {
      const auto r = check(backend, "lecture", Precision::fp32, mutant);
      EXPECT_FALSE(r.passed()) << m.term << " on " << backend;
      EXPECT_GT(r.total.fail, 100u) << m.term << " on " << backend;
    }
  }
}

// identify reads a WGSL include as it reads GLSL: Bevy's own WGSL is named bevy, with the same
// residue as its GLSL transcription (EngineIncludes.IdentifyNamesEachEnginesPreset).
TEST(WgslIdentify, NamesBevysOwnWgsl) {
  BRDFGEN_NEEDS_NODE();
  auto device = backends::openBackend("naga", "");
  conformance::IdentifyRequest req;
  req.includeText = testing::dataFile("bevy.wgsl");
  req.lang = Language::wgsl;
  req.precision = Precision::fp32;
  req.selection.randomCount = 1000;
  const auto r = conformance::identify(req, *device);
  EXPECT_EQ(r.nearestPreset, "bevy") << conformance::formatIdentify(r);
  ASSERT_FALSE(r.ranked.empty());
  EXPECT_EQ(r.ranked.front().key, presetKey("bevy")) << conformance::formatIdentify(r);
  EXPECT_LE(r.ranked.front().fail, 5u) << conformance::formatIdentify(r);
  EXPECT_TRUE(r.workflowInputs);
  EXPECT_TRUE(r.differsFromPreset.empty()) << conformance::formatIdentify(r);
}

// Bevy's BRDF as Bevy writes it, in WGSL: held to the bevy preset on both compilers, as its
// GLSL transcription is on glslang (EngineIncludes.PassCheckAgainstTheirPreset): it passes
// except where Fd_Burley's pow(1 - NoV, 5) takes a negative base (float n.v above 1 for unit
// vectors; NoV is clamped from below only), which WGSL leaves indeterminate.
TEST_F(WgslCheck, BevysOwnWgslPassesAgainstItsPresetOnBoth) {
  BRDFGEN_NEEDS_NODE();
  for (const char* backend : {"naga", "dawn"}) {
    auto device = backends::openBackend(backend, "");
    conformance::CheckRequest req;
    req.key = presetKey("bevy");
    req.label = "bevy";
    req.lang = Language::wgsl;
    req.api = conformance::apiOf(backend);
    req.workflowInputs = true;  // it derives F0 from albedo and metalness
    req.selection.randomCount = 20000;
    const auto own = conformance::runCheck(req, *device);
    ASSERT_TRUE(own.passed()) << backend;
    req.warnIsFail = own.total.warn == 0;
    req.includeText = testing::dataFile("bevy.wgsl");
    req.equivalentSpellings = true;
    req.keepFailures = 1000;
    const auto r = conformance::runCheck(req, *device);
    EXPECT_EQ(r.failures.size(), r.total.fail) << backend;
    EXPECT_LE(r.total.fail, 5u) << backend;
    for (const auto& f : r.failures) {
      const auto& x = f.input;
      const float nv = x.n[0] * x.v[0] + x.n[1] * x.v[1] + x.n[2] * x.v[2];
      EXPECT_GT(nv, 1.0f) << backend << " " << f.category << "[" << f.index << "]";
      EXPECT_FALSE(std::isfinite(f.judgement.device[0]) && std::isfinite(f.judgement.device[1]) &&
                   std::isfinite(f.judgement.device[2]))
          << backend << " " << f.category << "[" << f.index << "]";
    }
  }
}

TEST(WgslCli, DawnSkipsFp16WithItsReasonAndBackendAllComparesBoth) {
  BRDFGEN_NEEDS_NODE();
  const auto skipped = runCli("check --preset lecture --lang wgsl --precision fp16 --backend dawn --vectors 1000");
  EXPECT_EQ(skipped.status, 3) << skipped.err;
  EXPECT_NE(skipped.err.find("shader-f16"), std::string::npos) << skipped.err;
  const auto both = runCli("check --preset filament-2024 --lang wgsl --precision fp32 --backend all --vectors 2000");
  EXPECT_EQ(both.status, 0) << both.out << both.err;
  EXPECT_NE(both.out.find("wgsl -> naga -> vulkan"), std::string::npos) << both.out;
  EXPECT_NE(both.out.find("wgsl -> dawn"), std::string::npos) << both.out;
  const auto glslOnDawn = runCli("check --preset lecture --lang glsl --backend dawn --vectors 1000");
  EXPECT_EQ(glslOnDawn.status, 3) << glslOnDawn.err;
  EXPECT_NE(glslOnDawn.err.find("takes WGSL only"), std::string::npos) << glslOnDawn.err;
}

}  // namespace
}  // namespace brdfgen
