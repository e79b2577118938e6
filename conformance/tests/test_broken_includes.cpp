// `brdfgen check --include FILE` on a user's own include: the emitted lecture include with
// one small, realistic mistake each (a string replacement) must FAIL against the lecture
// reference on lavapipe, and the unmodified include must PASS, so the check can fail both
// ways. Each mistake names the vector category expected to catch it.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "conformance/backends/select.h"
#include "conformance/check/check.h"
#include "conformance/report/check_report.h"
#include "conformance/tests/cli_runner.h"
#include "conformance/tests/device_test.h"
#include "gen/emitter.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

struct Mistake {
  const char* name;
  const char* from;
  const char* to;
  const char* caughtBy;  // a category that must fail
};

// Text of the lecture include in the templates' neutral vocabulary (real, real3, saturate,
// PI: model/syntax.h), spelled for each target by the emitter's own spell() so the same
// mistake is made in GLSL and HLSL, fp32 and fp16.
const Mistake kMistakes[] = {
    {"wrong Fresnel exponent", "pow(1.0 - VdotH, 5.0)", "pow(1.0 - VdotH, 4.0)", "random"},
    // n.l < 0 only happens with normal maps: the diffuse lobe goes negative
    {"missing saturate on n.l", "real NdotL = saturate(dot(n, l));", "real NdotL = dot(n, l);", "backfacing"},
    // cosine-weighted Cook-Torrance is D F G n.l / (4 n.v n.l) = D F G / (4 n.v), which the
    // lecture guards as 4 max(n.v, n.l); cancelling the wrong cosine leaves 4 n.l. (Swapping
    // the arguments of the symmetric max, or the denominators of G1(v) G1(l), is harmless:
    // see SwapsThatAreIdentitiesPass.)
    {"swapped n.v / n.l in the denominator (4 n.l)", "(D * F * G) / (4.0 * max(rawNdotV, rawNdotL))",
     "(D * F * G) / (4.0 * rawNdotL)", "random"},
    {"roughness not squared (alpha = r)", "real alpha = r * r;", "real alpha = r;", "random"},
    {"pi missing in D", "return a2 / (PI * denomToSquare * denomToSquare);",
     "return a2 / (denomToSquare * denomToSquare);", "random"},
    {"k = alpha / 2 instead of (r + 1)^2 / 8", "real k = pow(roughness + 1.0, 2.0) / 8.0;",
     "real k = roughness * roughness / 2.0;", "random"},
    {"(1 - F) balance dropped", "return diffuse * (1.0 - F) * (1.0 - metalness);",
     "return real3(diffuse * (1.0 - metalness));", "random"},
    {"metalness ignored", "return diffuse * (1.0 - F) * (1.0 - metalness);", "return diffuse * (1.0 - F);", "random"},
    // v = l (retro) is the one configuration where the mistake is invisible
    {"normalize(v + l) replaced by (v + l) * 0.5", "real3 h = normalize(v + l);", "real3 h = (v + l) * 0.5;", "mirror"},
};

class BrokenIncludes : public testing::SharedVulkanDeviceTest<> {
 protected:
  static std::string lecture(Language lang = Language::glsl, Precision p = Precision::fp32) {
    return emitInclude(presetKey("lecture"), {lang, p, "lecture"}).text;
  }
  static conformance::CheckResult check(const std::string& include, Precision p = Precision::fp32,
                                        Language lang = Language::glsl) {
    conformance::CheckRequest req;
    req.key = presetKey("lecture");
    req.label = "lecture";
    req.lang = lang;
    req.precision = p;
    req.includeText = include;
    req.selection = vectors::defaultSelection();  // every category
    req.selection.randomCount = 4000;
    return conformance::runCheck(req, *backend_);
  }
  static std::vector<std::string> failing(const conformance::CheckResult& r) {
    std::vector<std::string> out;
    for (const auto& t : r.categories)
      if (t.fail) out.push_back(t.category);
    return out;
  }
};

TEST_F(BrokenIncludes, TheUnmodifiedIncludePasses) {
  for (Precision p : {Precision::fp32, Precision::fp16}) {
    if (p == Precision::fp16 && !backend_->device().shaderFloat16) continue;
    const std::string inc = emitInclude(presetKey("lecture"), {Language::glsl, p, "lecture"}).text;
    const auto r = check(inc, p);
    EXPECT_TRUE(r.passed()) << name(p) << "\n" << conformance::formatCheckTable(r) << conformance::formatFailures(r);
    EXPECT_EQ(r.total.fail, 0u);
    EXPECT_EQ(r.categories.size(), vectors::categories().size());
  }
}

TEST_F(BrokenIncludes, EachMistakeFailsInItsCategory) {
  const std::string good = lecture();
  const Syntax glsl(Language::glsl, Precision::fp32);
  for (const Mistake& m : kMistakes) {
    SCOPED_TRACE(m.name);
    std::string broken = good;
    const std::string from = spell(m.from, glsl), to = spell(m.to, glsl);
    const size_t at = broken.find(from);
    ASSERT_NE(at, std::string::npos) << "the emitted include no longer contains: " << from;
    broken.replace(at, from.size(), to);
    const auto r = check(broken);
    const auto cats = failing(r);
    std::string list;
    for (const auto& c : cats) list += (list.empty() ? "" : ", ") + c;
    std::printf("  %-45s fails in: %s\n", m.name, list.c_str());
    EXPECT_FALSE(r.passed()) << conformance::formatCheckTable(r);
    EXPECT_NE(std::find(cats.begin(), cats.end(), m.caughtBy), cats.end())
        << m.name << " should fail in " << m.caughtBy << "; fails in: " << list << "\n"
        << conformance::formatCheckTable(r);
    ASSERT_FALSE(r.failures.empty());
    EXPECT_EQ(r.failures.front().judgement.verdict, conformance::Verdict::fail);
    // the printout names the vector, its hex-float inputs, and which channel is how far out
    const std::string printed = conformance::formatFailures(r);
    EXPECT_NE(printed.find("FAIL " + r.failures.front().category + "["), std::string::npos) << printed;
    EXPECT_NE(printed.find("allowed ["), std::string::npos) << printed;
    EXPECT_NE(printed.find("<< "), std::string::npos) << printed;
  }
}

// The same mistakes in the other three targets: HLSL, and fp16 where the warn tier is one
// ULP per operation (verdict.h). Every one must fail somewhere, not only warn.
TEST_F(BrokenIncludes, EachMistakeFailsInEveryLanguageAndPrecision) {
  for (Language lang : {Language::glsl, Language::hlsl})
    for (Precision p : {Precision::fp32, Precision::fp16}) {
      if (lang == Language::glsl && p == Precision::fp32) continue;  // the test above
      if (p == Precision::fp16 && !backend_->device().shaderFloat16) continue;
      const Syntax syntax(lang, p);
      const std::string good = lecture(lang, p);
      for (const Mistake& m : kMistakes) {
        SCOPED_TRACE(std::string(m.name) + " in " + std::string(name(lang)) + " " + std::string(name(p)));
        std::string broken = good;
        const std::string from = spell(m.from, syntax), to = spell(m.to, syntax);
        const size_t at = broken.find(from);
        ASSERT_NE(at, std::string::npos) << "the emitted include no longer contains: " << from;
        broken.replace(at, from.size(), to);
        const auto r = check(broken, p, lang);
        EXPECT_GT(r.total.fail, 0u) << conformance::formatCheckTable(r);
      }
    }
}

// Two swaps of n.v and n.l that look like mistakes but are identities: the arguments of
// the lecture's symmetric 4 max(n.v, n.l), and the denominators of G1(v) G1(l) written
// out (the product has both either way). The check agrees: a mistake nothing can see is
// not one, and these must not be reported as failures.
TEST_F(BrokenIncludes, SwapsThatAreIdentitiesPass) {
  const std::pair<const char*, const char*> swaps[] = {
      {"brdf_Spec_MaxNdotVNdotL(D, F, G, dot(n, v), dot(n, l))",
       "brdf_Spec_MaxNdotVNdotL(D, F, G, dot(n, l), dot(n, v))"},
      {"float G = brdf_G_SchlickGGX(NdotV, r) * brdf_G_SchlickGGX(NdotL, r);",
       "float k_ = pow(r + 1.0, 2.0) / 8.0;\n"
       "    float G = NdotV / (NdotL * (1.0 - k_) + k_) * (NdotL / (NdotV * (1.0 - k_) + k_));"},
  };
  for (const auto& [from, to] : swaps) {
    std::string swapped = lecture();
    const size_t at = swapped.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    swapped.replace(at, std::string(from).size(), to);
    const auto r = check(swapped);
    EXPECT_TRUE(r.passed()) << to << "\n" << conformance::formatFailures(r);
  }
}

// The lecture's 0/0 at n.v = n.l = 0 is a finding about the model, not a device failure.
TEST_F(BrokenIncludes, GrazingZeroOverZeroIsAModelFinding) {
  const auto cli = testing::runCli("check --preset lecture --lang glsl --precision fp32 --category grazing");
  EXPECT_EQ(cli.status, 0) << cli.out << cli.err;
  EXPECT_NE(cli.out.find("finding: the model itself is non-finite"), std::string::npos) << cli.out;
  EXPECT_EQ(cli.out.find("FAIL"), std::string::npos) << cli.out;
  conformance::CheckRequest req;
  req.key = presetKey("lecture");
  req.label = "lecture";
  req.selection.categories = {vectors::categoryIndex("grazing")};
  const auto r = conformance::runCheck(req, *backend_);
  ASSERT_EQ(r.categories.size(), 1u);
  EXPECT_GT(r.categories[0].modelNonFinite, 0u);
  EXPECT_EQ(r.categories[0].fail, 0u);
  EXPECT_GT(r.categories[0].unbounded, 0u);
}

}  // namespace
}  // namespace brdfgen
