// The end-to-end slice: the lecture preset emits a usable include, compiles,
// passes on lavapipe, and a wrong shader is caught.
#include <gtest/gtest.h>

#include "conformance/tests/device_test.h"

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

#include "conformance/backends/select.h"
#include "conformance/check/check.h"
#include "conformance/kernel/kernel.h"
#include "conformance/report/check_report.h"
#include "gen/compiler.h"
#include "gen/emitter.h"
#include "model/brdf_direct.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

std::string lectureInclude(Language lang = Language::glsl, Precision p = Precision::fp32) {
  return emitInclude(presetKey("lecture"), {lang, p, "lecture"}).text;
}

TEST(LectureInclude, HasTheEntryPointAndGuardAndNothingEngineSpecific) {
  const std::string inc = lectureInclude();
  EXPECT_NE(
      inc.find("vec3 brdf_direct(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metalness, vec3 f0)"),
      std::string::npos);
  EXPECT_NE(inc.find("#ifndef BRDF_DIRECT_INCLUDED"), std::string::npos);
  EXPECT_EQ(inc.find("#version"), std::string::npos);
  EXPECT_EQ(inc.find("binding"), std::string::npos);
  EXPECT_EQ(inc.find("main("), std::string::npos);
}

TEST(LectureInclude, EveryGlobalIdentifierIsPrefixed) {
  for (Language lang : {Language::glsl, Language::hlsl})
    for (Precision p : {Precision::fp32, Precision::fp16}) {
      const std::string inc = lectureInclude(lang, p);
      // Globals start at column 0: function definitions, constants, macros.
      const std::regex global(R"(^(?:static )?(?:const )?\w+ (\w+)\s*(?:\(|=))");
      const std::regex macro(R"(^#(?:define|ifndef) (\w+))");
      std::istringstream lines(inc);
      int globals = 0;
      for (std::string line; std::getline(lines, line);) {
        std::smatch m;
        if (std::regex_search(line, m, global) || std::regex_search(line, m, macro)) {
          ++globals;
          const std::string id = m[1];
          EXPECT_TRUE(id.rfind("brdf_", 0) == 0 || id.rfind("BRDF_", 0) == 0) << id << " in " << line;
        }
      }
      EXPECT_GE(globals, 7);  // the six lecture terms, brdf_direct, brdf_PI, the guard
    }
}

TEST(LectureInclude, IsDeterministic) { EXPECT_EQ(lectureInclude(), lectureInclude()); }

TEST(LectureInclude, CompilesAndValidatesInEveryTarget) {
  for (Language lang : {Language::glsl, Language::hlsl})
    for (Precision p : {Precision::fp32, Precision::fp16}) {
      const auto k =
          conformance::buildCheckKernel(lectureInclude(lang, p), lang, p, conformance::Api::vulkan, "lecture");
      EXPECT_GT(k.spirv.size(), 100u) << name(lang) << " " << name(p);
    }
}

TEST(LectureInclude, CompilesIntoAFragmentShader) {
  // An engine includes it in a fragment shader, not only in our compute kernel.
  CompileRequest glsl;
  glsl.lang = Language::glsl;
  glsl.stage = Stage::fragment;
  glsl.label = "engine.frag";
  glsl.includes["brdf.glsl"] = lectureInclude();
  glsl.source =
      "#version 450\n#extension GL_GOOGLE_include_directive : require\n#include \"brdf.glsl\"\n"
      "layout(location = 0) in vec3 N; layout(location = 1) in vec3 V;\n"
      "layout(location = 0) out vec4 color;\n"
      "void main() { color = vec4(brdf_direct(normalize(N), normalize(V), vec3(0, 0, 1), vec3(0.5), 0.5, 0.0, vec3(0.04)), 1.0); }\n";
  EXPECT_NO_THROW(compile(glsl));
  CompileRequest hlsl = glsl;
  hlsl.lang = Language::hlsl;
  hlsl.includes = {{"brdf.hlsl", lectureInclude(Language::hlsl)}};
  hlsl.source =
      "#include \"brdf.hlsl\"\n"
      "float4 main(float3 N : NORMAL, float3 V : TEXCOORD0) : SV_Target {\n"
      "  return float4(brdf_direct(normalize(N), normalize(V), float3(0, 0, 1), float3(0.5, 0.5, 0.5), 0.5, 0.0,\n"
      "                            float3(0.04, 0.04, 0.04)), 1.0); }\n";
  EXPECT_NO_THROW(compile(hlsl));
}

// The reference is checked against the lecture's code transcribed by hand, so a slip in
// terms.def or a reference function cannot hide behind the device agreeing with it.
TEST(LectureReference, MatchesTheLectureLineByLine) {
  const double n[3] = {0, 0, 1}, v[3] = {0.6, 0, 0.8}, l[3] = {-0.28, 0.48, 0.83};
  const double albedo[3] = {0.8, 0.5, 0.2}, f0[3] = {0.04, 0.5, 0.95}, roughness = 0.35, metalness = 0.25;
  auto dot = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  double h[3] = {v[0] + l[0], v[1] + l[1], v[2] + l[2]};
  const double hl = std::sqrt(dot(h, h));
  for (double& c : h) c /= hl;
  auto sat = [](double x) { return std::clamp(x, 0.0, 1.0); };
  // D_GGX
  const double NdotH = sat(dot(n, h)), a = roughness * roughness, a2 = std::max(a * a, 1e-7);
  const double dts = NdotH * NdotH * (a2 - 1) + 1, D = a2 / (3.14159265358979 * dts * dts);
  // G_SchlickGGX(n, v) * G_SchlickGGX(n, l)
  const double k = std::pow(roughness + 1, 2) / 8.0;
  auto G1 = [&](const double* x) {
    const double d = sat(dot(n, x));
    return d / (d * (1 - k) + k);
  };
  const double G = G1(v) * G1(l);
  const double VdotH = sat(dot(v, h));
  ref::Inputs<double> in;
  in.n = {n[0], n[1], n[2]};
  in.v = {v[0], v[1], v[2]};
  in.l = {l[0], l[1], l[2]};
  in.albedo = {albedo[0], albedo[1], albedo[2]};
  in.f0 = {f0[0], f0[1], f0[2]};
  in.roughness = roughness;
  in.metalness = metalness;
  const VariantKey key = presetKey("lecture");
  const auto out = ref::brdf_direct(planFor(key), key, in);
  const double got[3] = {out.x, out.y, out.z};
  for (int c = 0; c < 3; ++c) {
    const double F = f0[c] + (1 - f0[c]) * std::pow(1 - VdotH, 5);
    const double spec = D * F * G / (4 * std::max(dot(n, v), dot(n, l)));
    const double diffuse = sat(dot(n, l)) * (1 - F) * (1 - metalness);
    EXPECT_NEAR(got[c], diffuse * albedo[c] + spec, 1e-12) << "channel " << c;
  }
}

class LectureOnDevice : public testing::VulkanDeviceTest {
 protected:
  conformance::CheckResult check(const std::string& include, uint64_t vectors) {
    conformance::CheckRequest req;
    req.key = presetKey("lecture");
    req.label = "lecture";
    req.includeText = include;
    req.selection.categories = {vectors::categoryIndex("random")};
    req.selection.randomCount = vectors;
    return conformance::runCheck(req, *backend_);
  }
};

TEST_F(LectureOnDevice, PassesCheckOnLavapipe) {
  const auto r = check("", 100000);
  EXPECT_EQ(r.total.vectors, 100000u);
  EXPECT_TRUE(r.passed()) << conformance::formatFailures(r);
  EXPECT_EQ(r.total.fail, 0u);
}

TEST_F(LectureOnDevice, AWrongFresnelExponentFails) {
  std::string broken = lectureInclude();
  const std::string right = "pow(1.0 - VdotH, 5.0)";
  ASSERT_NE(broken.find(right), std::string::npos);
  broken.replace(broken.find(right), right.size(), "pow(1.0 - VdotH, 4.0)");
  const auto r = check(broken, 20000);
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.total.fail, 100u);
  ASSERT_FALSE(r.failures.empty());
}

}  // namespace
}  // namespace brdfgen
