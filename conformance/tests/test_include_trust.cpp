// Verdicts on code brdfgen did not write: legitimate rewrites of a preset's
// include must pass `check --include`, and real differences must fail. Each rewrite is a
// string replacement on the preset's emitted include, written in the templates' neutral
// vocabulary and spelled per target by the emitter's own spell(), as an engine would
// write it by hand.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "conformance/check/check.h"
#include "conformance/report/check_report.h"
#include "conformance/tests/device_test.h"
#include "conformance/tests/test_data.h"
#include "gen/emitter.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

struct Rewrite {
  const char* from;
  const char* to;
};

using testing::dataFile;

class IncludeTrust : public testing::SharedVulkanDeviceTest<> {
 protected:
  static std::string rewritten(const std::string& preset, Language lang, Precision p,
                               std::initializer_list<Rewrite> rewrites) {
    std::string text = emitInclude(presetKey(preset), {lang, p, preset}).text;
    const Syntax syntax(lang, p);
    for (const Rewrite& r : rewrites) {
      const std::string from = spell(r.from, syntax), to = spell(r.to, syntax);
      const size_t at = text.find(from);
      EXPECT_NE(at, std::string::npos) << preset << ": the emitted include no longer contains: " << from;
      if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    return text;
  }
  // include mode as `check --include` runs it: equivalent spellings admitted, and warnings
  // (and more NaN/inf than it has) fail when the preset's own include has none on these vectors
  // (unless lenient)
  static conformance::CheckResult check(const std::string& preset, const std::string& include, Language lang,
                                        Precision p, bool lenient = false, bool strictDomain = false,
                                        const std::vector<std::string>& without = {}, bool spellings = true) {
    conformance::CheckRequest req;
    req.key = presetKey(preset);
    req.label = preset;
    req.lang = lang;
    req.precision = p;
    req.selection = vectors::defaultSelection();
    req.selection.randomCount = 20000;
    req.keepFailures = 1000;  // every failure, for the tests that look at where they are
    for (const auto& name : without)
      std::erase(req.selection.categories, static_cast<size_t>(vectors::categoryIndex(name)));
    req.strictDomain = strictDomain;
    const auto own = conformance::runCheck(req, *backend_);
    conformance::holdToOwnInclude(req, own, lenient);
    req.includeText = include;
    req.equivalentSpellings = spellings;
    return conformance::runCheck(req, *backend_);
  }
  static bool fp16() { return backend_->device().shaderFloat16; }
  // filament-mobile's Lagrange D body written as the textbook GGX
  static Rewrite textbookD() {
    return {
        "real3 NxH = cross(n, h);\n    real a = NdotH * alpha;\n"
        "    real k = alpha / (dot(NxH, NxH) + a * a);\n    return k * k * (1.0 / PI);",
        "real a2x = alpha * alpha;\n    real d = NdotH * NdotH * (a2x - 1.0) + 1.0;\n"
        "    return a2x / (PI * d * d);"};
  }
  static std::string table(const conformance::CheckResult& r) {
    return conformance::formatCheckTable(r) + conformance::formatFailures(r);
  }
};

// ---- legitimate rewrites: each must pass ----------------------------------------------

// Filament evaluates Fresnel at l.h; for unit v, l the half vector bisects them, so v.h = l.h.
TEST_F(IncludeTrust, FresnelAtLdotHPasses) {
  for (const char* preset : {"filament", "lecture", "gltf"})
    for (Language lang : {Language::glsl, Language::hlsl}) {
      const auto inc = rewritten(preset, lang, Precision::fp32,
                                 {{"real VdotH = saturate(dot(v, h));", "real VdotH = saturate(dot(l, h));"}});
      const auto r = check(preset, inc, lang, Precision::fp32);
      EXPECT_TRUE(r.passed()) << preset << " " << name(lang) << "\n" << table(r);
    }
}

// UE4's own code saturates |n.v| + 1e-5; the preset writes |n.v| + 1e-5. Equal wherever
// |n.v| <= 1 - 1e-5, and within its interval above (on unit vectors, n.v <= 1).
TEST_F(IncludeTrust, Ue4SaturatedAbsNdotVPasses) {
  const auto inc =
      rewritten("ue4", Language::glsl, Precision::fp32,
                {{"real NdotV = abs(dot(n, v)) + (1e-05);", "real NdotV = saturate(abs(dot(n, v)) + (1e-05));"}});
  const auto r = check("ue4", inc, Language::glsl, Precision::fp32);
  EXPECT_TRUE(r.passed()) << table(r);
}

// n.h's sign on a vector as the device saw it (the sign of n.(v + l)).
bool nDotHNegative(const vectors::BrdfInput& in) {
  double s = 0;
  for (int c = 0; c < 3; ++c) s += double(in.n[c]) * (double(in.v[c]) + double(in.l[c]));
  return s < 0;
}

// The textbook GGX D written into filament-mobile's include (which spells D in the Lagrange
// form). In fp32 it is the same function where n.h >= 0, admitted there as the equivalent
// spelling ndf=ggx; where n.h < 0 (backfacing views: n.v < 0, n.l > 0) the two differ, so it
// fails there and only there. In fp16 it is also less stable: the textbook form overflows at the
// highlight where the Lagrange form does not (TextbookDInFp16IsLessStableThanFilamentMobilesOwn).
TEST_F(IncludeTrust, TextbookDAgainstFilamentMobileFailsOnlyWhereNdotHIsNegative) {
  const auto inc = rewritten("filament-mobile", Language::glsl, Precision::fp32, {textbookD()});
  const auto r = check("filament-mobile", inc, Language::glsl, Precision::fp32);
  EXPECT_FALSE(r.passed()) << table(r);
  EXPECT_GT(r.categories[vectors::categoryIndex("backfacing")].fail, 0u) << table(r);
  EXPECT_GT(r.total.spellings.count("ndf=ggx"), 0u) << table(r);
  EXPECT_EQ(r.failures.size(), r.total.fail);
  for (const auto& f : r.failures) EXPECT_TRUE(nDotHNegative(f.input)) << f.category << "[" << f.index << "]";
  std::printf("  textbook D against filament-mobile, glsl fp32: %llu failures, all with n.h < 0 (backfacing %llu)\n",
              static_cast<unsigned long long>(r.total.fail),
              static_cast<unsigned long long>(r.categories[vectors::categoryIndex("backfacing")].fail));
}

// The reverse: filament's key (textbook D) with an include that computes D in the Lagrange form
// (brdfgen's own emission of ndf=ggx-lagrange) fails on the backfacing vectors where n.h < 0, in
// GLSL and HLSL, and nowhere else (where n.h >= 0 the other spelling is admitted, though in fp32
// filament's own interval already holds it there).
TEST_F(IncludeTrust, LagrangeDAgainstAGgxPresetFailsOnBackfacingVectors) {
  const auto key = withAxisValue(presetKey("filament"), Axis::ndf, "ggx-lagrange");
  ASSERT_TRUE(key.has_value());
  for (Language lang : {Language::glsl, Language::hlsl}) {
    const auto inc = emitInclude(*key, {lang, Precision::fp32, "filament"}).text;
    const auto r = check("filament", inc, lang, Precision::fp32);
    EXPECT_FALSE(r.passed()) << name(lang) << "\n" << table(r);
    EXPECT_GT(r.categories[vectors::categoryIndex("backfacing")].fail, 0u) << table(r);
    EXPECT_EQ(r.failures.size(), r.total.fail);
    for (const auto& f : r.failures) EXPECT_TRUE(nDotHNegative(f.input)) << f.category << "[" << f.index << "]";
    std::printf("  Lagrange D against filament, %s fp32: %llu failures, all with n.h < 0 (backfacing %llu)\n",
                std::string(name(lang)).c_str(), static_cast<unsigned long long>(r.total.fail),
                static_cast<unsigned long long>(r.categories[vectors::categoryIndex("backfacing")].fail));
  }
}

// Filament writes Hammon's visibility as 0.5 / mix(2 n.l n.v, n.l + n.v, a); the preset's
// template expands the sum. In fp16 the driver lowers mix as x + (y - x) a, which the spec's
// x (1 - a) + y a interval does not hold (MixAlternatives): both the spelling and the
// lowering must be admitted.
TEST_F(IncludeTrust, HammonWrittenWithMixPassesInFp16) {
  for (Precision p : {Precision::fp32, Precision::fp16}) {
    if (p == Precision::fp16 && !fp16()) continue;
    const auto inc =
        rewritten("filament-mobile", Language::glsl, p,
                  {{"return 0.5 / (GGXV + GGXL);", "return 0.5 / mix(2.0 * NdotV * NdotL, NdotV + NdotL, alpha);"}});
    const auto r = check("filament-mobile", inc, Language::glsl, p);
    EXPECT_TRUE(r.passed()) << name(p) << "\n" << table(r);
  }
}

// Another multiplication order of the lecture's diffuse lobe, (1 - F) albedo n.l (1 - m) (the
// lecture's Lambert has no 1/pi: docs/lecture-model.md): the
// same function; on HDR albedo and f0 (the `huge` category, outside the contract) it may
// overflow elsewhere, which is a robustness finding, not a conformance failure.
TEST_F(IncludeTrust, AnotherMultiplicationOrderPassesOnTheContract) {
  const auto inc =
      rewritten("lecture", Language::glsl, Precision::fp32,
                {{"real3 diffuse = DiffuseEnergyConserve(Fd, F, metalness);\n    return diffuse * albedo + spec;",
                  "real3 diffuse = (1.0 - F) * albedo * NdotL * (1.0 - metalness);\n"
                  "    return diffuse + spec;"}});
  const auto r = check("lecture", inc, Language::glsl, Precision::fp32);
  EXPECT_TRUE(r.passed()) << table(r);
  EXPECT_GT(r.stressTotal.vectors, 0u);
}

// The spellings of a blend (model/blend_spellings.h): conformance/tests/data/blend_spellings_half.*,
// filament's function hand-written in fp16 GLSL and HLSL with BLEND_SPELLING picking how the
// metalness split (c (1 - m), c - c m, mix(c, 0, m)), the dielectric/metal lobe blend (mix(A, B,
// m), A + (B - A) m, A (1 - m) + B m) and the specular product ((D V) F, (D F) V, D (V F)) are
// spelled. Each passes in include mode. The control: with the hull off (the key's own spelling
// only, as --own-spelling judges), the spellings that cancel near metalness 1 (x + (y - x) a,
// written or as HLSL's lerp here) fail in fp16, so it is the hull that admits them.
TEST_F(IncludeTrust, EachBlendSpellingPassesInFp16) {
  if (!fp16()) GTEST_SKIP() << "the device has no shaderFloat16";
  const char* const what[] = {"c (1 - m)",     "c - c m",         "mix(c, 0, m)", "mix(A, B, m)",
                              "A + (B - A) m", "A (1 - m) + B m", "(D F) V",      "D (V F)"};
  for (Language lang : {Language::glsl, Language::hlsl}) {
    const std::string file =
        dataFile(lang == Language::glsl ? "blend_spellings_half.glsl" : "blend_spellings_half.hlsl");
    for (int k = 0; k < 8; ++k) {
      const std::string inc = fmt::format("#define BLEND_SPELLING {}\n", k) + file;
      const auto r = check("filament", inc, lang, Precision::fp16);
      EXPECT_TRUE(r.passed()) << what[k] << " " << name(lang) << "\n" << table(r);
      const auto blend = r.total.spellings.find("blend spellings");
      const uint64_t admitted = blend == r.total.spellings.end() ? 0 : blend->second;
      // the control, for the forms that cancel: x + (y - x) a with a near 1
      const bool cancels = k == 1 || k == 4 || (lang == Language::hlsl && (k == 2 || k == 3));
      uint64_t ownFails = 0;
      if (cancels) {
        const auto own = check("filament", inc, lang, Precision::fp16, false, false, {}, /*spellings=*/false);
        EXPECT_FALSE(own.passed()) << what[k] << " " << name(lang) << ": passes without the hull\n" << table(own);
        ownFails = own.total.fail + own.total.warnAsFail;
      }
      std::printf("  %s, %s fp16: %s on %llu vectors; admitted as a blend spelling: %llu; without the hull: %s\n",
                  what[k], std::string(name(lang)).c_str(), r.passed() ? "PASS" : "FAIL",
                  static_cast<unsigned long long>(r.total.vectors), static_cast<unsigned long long>(admitted),
                  cancels ? fmt::format("{} fail", ownFails).c_str() : "-");
    }
  }
}

// ---- real differences: each must fail --------------------------------------------------

// A pure-metal fast path that tints the specular lobe by the base colour again: wrong only
// at metalness = 1 exactly, which the random category's endpoints now reach; in fp16 too, where
// the blend spellings' hull is widest near metalness 1.
TEST_F(IncludeTrust, WrongOnlyAtMetalnessOneFails) {
  for (Precision p : {Precision::fp32, Precision::fp16}) {
    if (p == Precision::fp16 && !fp16()) continue;
    const auto inc = rewritten("filament", Language::glsl, p,
                               {{"return diffuse * albedo + spec;",
                                 "if (metalness >= 1.0) return spec * albedo;\n    return diffuse * albedo + spec;"}});
    const auto r = check("filament", inc, Language::glsl, p);
    EXPECT_FALSE(r.passed()) << name(p) << "\n" << table(r);
    EXPECT_GT(r.categories[vectors::categoryIndex("random")].fail, 0u) << name(p) << "\n" << table(r);
  }
}

// A 1 % bias in fp16: inside the fp16 warn tier, so before include mode it passed with
// warnings; the preset's own include has no warning here, so the bias must fail.
TEST_F(IncludeTrust, OnePercentBiasInFp16Fails) {
  if (!fp16()) GTEST_SKIP() << "the device has no shaderFloat16";
  for (const char* preset : {"filament", "lecture"}) {
    const auto inc = rewritten(preset, Language::glsl, Precision::fp16,
                               {{"return diffuse * albedo + spec;", "return (diffuse * albedo + spec) * 1.01;"}});
    const auto r = check(preset, inc, Language::glsl, Precision::fp16);
    EXPECT_FALSE(r.passed()) << preset << "\n" << table(r);
    EXPECT_TRUE(r.warnIsFail) << preset << ": the preset's own include warned on these vectors";
    EXPECT_GT(r.total.warnAsFail + r.total.fail, 0u);
  }
}

// Stability: lecture in fp16 overflows D at roughness 0 (conformant: the fp16 interval
// admits the overflow), reported as its own finding and failed with --require-stable.
TEST_F(IncludeTrust, Fp16OverflowIsAStabilityFindingAndFailsWhenRequired) {
  if (!fp16()) GTEST_SKIP() << "the device has no shaderFloat16";
  conformance::CheckRequest req;
  req.key = presetKey("lecture");
  req.label = "lecture";
  req.lang = Language::glsl;
  req.precision = Precision::fp16;
  req.selection.categories = {vectors::categoryIndex("roughness-zero")};
  auto r = conformance::runCheck(req, *backend_);
  EXPECT_TRUE(r.passed()) << table(r);
  EXPECT_GT(r.total.unstable, 0u) << table(r);
  bool namesD = false;
  for (const auto& [term, count] : r.total.unstableTerms) namesD = namesD || term.rfind("D ", 0) == 0;
  EXPECT_TRUE(namesD) << table(r);
  EXPECT_NE(conformance::formatCheckTable(r).find("stability:"), std::string::npos);
  req.requireStable = true;
  r = conformance::runCheck(req, *backend_);
  EXPECT_FALSE(r.passed()) << table(r);
}

// Stability counts in include mode: the textbook D in filament-mobile's fp16 include overflows at
// the highlight (1 / (pi a2) and the squared denominator leave fp16's range) where the preset's
// own Lagrange form stays finite. Each vector alone is conformant (ndf=ggx's interval admits the
// overflow), but the include is unstable on far more vectors than filament-mobile's own: a
// failure naming the category and the term, and a finding with --lenient. Backfacing vectors
// are left out: there the two D are different functions (above).
TEST_F(IncludeTrust, TextbookDInFp16IsLessStableThanFilamentMobilesOwn) {
  if (!fp16()) GTEST_SKIP() << "the device has no shaderFloat16";
  const auto inc = rewritten("filament-mobile", Language::glsl, Precision::fp16, {textbookD()});
  const auto r = check("filament-mobile", inc, Language::glsl, Precision::fp16, false, false, {"backfacing"});
  EXPECT_FALSE(r.passed()) << table(r);
  EXPECT_EQ(r.total.fail, 0u) << "every vector alone is conformant\n" << table(r);
  const conformance::StabilityRegression* zero = nullptr;
  for (const auto& g : r.stabilityRegressions)
    if (g.category == "roughness-zero") zero = &g;
  ASSERT_NE(zero, nullptr) << table(r);
  EXPECT_EQ(zero->term.rfind("D ", 0), 0u) << zero->term;
  EXPECT_GT(zero->vectors, zero->own + conformance::kStabilityAllowance);
  const std::string line = fmt::format(
      "stability: D overflows in fp16: {} vectors in roughness-zero where "
      "filament-mobile's own include has {}: a failure",
      zero->vectors, zero->own);
  EXPECT_NE(table(r).find(line), std::string::npos) << table(r);
  std::printf("  %s\n", conformance::describeStabilityRegression(r, *zero).c_str());
  const auto lenient = check("filament-mobile", inc, Language::glsl, Precision::fp16, true, false, {"backfacing"});
  EXPECT_TRUE(lenient.passed()) << table(lenient);
  EXPECT_FALSE(lenient.stabilityRegressions.empty()) << "--lenient keeps it a finding\n" << table(lenient);
  EXPECT_NE(table(lenient).find("a finding (--lenient)"), std::string::npos) << table(lenient);
}

// Margin <= 1 on every vector that passed; the stress rows hold the unnormalized vectors.
TEST_F(IncludeTrust, MarginIsWithinOneWhenEverythingPassesAndStressRowsAreSeparate) {
  conformance::CheckRequest req;
  req.key = presetKey("gltf");
  req.label = "gltf";
  req.selection.randomCount = 5000;
  const auto r = conformance::runCheck(req, *backend_);
  ASSERT_TRUE(r.passed()) << table(r);
  EXPECT_GT(r.total.marginVectors, 0u);
  EXPECT_LE(r.total.maxMargin, 1.0) << table(r);
  const auto& un = r.stressCategories[vectors::categoryIndex("unnormalized")];
  EXPECT_GT(un.vectors, 0u);
  EXPECT_EQ(un.vectors + r.categories[vectors::categoryIndex("unnormalized")].vectors,
            vectors::findCategory("unnormalized").fixedCount);
  const double med = r.total.resolution.quantile(0.5);
  EXPECT_GT(med, 0.0);
  EXPECT_LT(med, 1e-3) << "fp32 intervals on random vectors are a few ULPs wide";
}

// --strict-domain judges stress vectors for conformance: the huge category's vectors then
// count, and the check reports them in the verdict.
TEST_F(IncludeTrust, StrictDomainCountsStressVectors) {
  conformance::CheckRequest req;
  req.key = presetKey("lecture");
  req.label = "lecture";
  req.selection.categories = {vectors::categoryIndex("huge"), vectors::categoryIndex("unnormalized")};
  auto r = conformance::runCheck(req, *backend_);
  EXPECT_EQ(r.total.vectors + r.stressTotal.vectors,
            vectors::findCategory("huge").fixedCount + vectors::findCategory("unnormalized").fixedCount);
  EXPECT_GT(r.stressTotal.vectors, 0u);
  EXPECT_TRUE(r.passed());
  req.strictDomain = true;
  r = conformance::runCheck(req, *backend_);
  EXPECT_TRUE(r.strictDomain);
  EXPECT_EQ(r.passed(), r.total.fail == 0 && r.stressTotal.fail == 0);
}

}  // namespace
}  // namespace brdfgen
