// Physical properties measured on the device from the emitted include itself:
// every property a variant claims (conformance/judge/claims.h) must hold within its
// derived tolerance, for every preset and every key of the pairwise covering set, in both
// languages; and includes broken on purpose must be caught by the property they break.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>

#include "conformance/backends/select.h"
#include "conformance/judge/claims.h"
#include "conformance/properties/properties.h"
#include "conformance/properties/term_probe.h"
#include "conformance/tests/cli_runner.h"
#include "conformance/tests/device_test.h"
#include "gen/emitter.h"
#include "gen/pairwise.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

using conformance::PropertyRow;
using conformance::PropertyRun;
using conformance::PropertyTarget;

PropertyTarget targetOf(const VariantKey& key, std::string label, Language lang = Language::glsl,
                        Precision precision = Precision::fp32) {
  PropertyTarget t;
  t.key = key;
  t.label = std::move(label);
  t.lang = lang;
  t.precision = precision;
  return t;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos)
    ADD_FAILURE() << "the include has no '" << from << "'";
  else
    text.replace(at, from.size(), to);
  return text;
}

std::string describe(const PropertyRow& r) {
  if (r.isIntegral)
    return std::string(r.property) + " at " + r.integral.at + ": device " + std::to_string(r.integral.device) +
           " expected " + std::to_string(r.integral.expected) + " tolerance " + std::to_string(r.integral.tolerance());
  return std::string(r.property) + ": " + std::to_string(r.count.violations) + " violations of " +
         std::to_string(r.count.samples) + ", model asymmetry " + std::to_string(r.count.modelAsymmetry);
}

// ---- the claims table itself (no device) ----------------------------------------------

TEST(PropertyClaims, PresetsClaimWhatTheirFormulasPromise) {
  const auto lecture = conformance::claimsOf(presetKey("lecture"));
  EXPECT_FALSE(lecture.reciprocal.claimed) << "4 max(n.v, n.l) is not symmetric";
  EXPECT_FALSE(lecture.weakFurnace.claimed) << "Schlick-GGX is not Smith's G1";
  const auto gltf = conformance::claimsOf(presetKey("gltf"));
  EXPECT_TRUE(gltf.reciprocal.claimed);
  EXPECT_TRUE(gltf.weakFurnace.claimed);
  EXPECT_TRUE(gltf.energyBounded.claimed);
  const auto filament = conformance::claimsOf(presetKey("filament"));
  EXPECT_FALSE(filament.reciprocal.claimed) << "ndotv=clamp-min guards n.v only";
  EXPECT_TRUE(filament.energyBounded.claimed);
  EXPECT_FALSE(conformance::claimsOf(presetKey("filament-mobile")).weakFurnace.claimed)
      << "smith-correlated-fast is Hammon's approximation";
}

// ---- every claim, on the device ---------------------------------------------------------

struct ClaimCase {
  std::string name;  // for the test name
  VariantKey key;
  Language lang;
  Precision precision;
  bool full;  // the standard points (presets in fp32); the others run a subset of them
};

void PrintTo(const ClaimCase& c, std::ostream* os) {
  *os << c.name << " " << name(c.lang) << " " << name(c.precision) << " " << c.key.str();
}

std::vector<ClaimCase> claimCases() {
  std::vector<ClaimCase> out;
  for (Language lang : {Language::glsl, Language::hlsl}) {
    for (const auto& p : presets())
      for (Precision prec : {Precision::fp32, Precision::fp16})
        out.push_back({std::string(p.name), presetKey(p.name), lang, prec, prec == Precision::fp32});
    // The pairwise set costs seconds of CPU to build; only a process whose filter can
    // select this suite builds it (CTest runs one process per suite).
    const std::string filter = ::testing::GTEST_FLAG(filter);
    if (filter != "*" && filter.find("ClaimedProperties") == std::string::npos) continue;
    const auto set = pairwiseKeys();
    for (size_t i = 0; i < set.keys.size(); ++i)
      out.push_back({"pairwise" + std::to_string(i), set.keys[i], lang, Precision::fp32, false});
  }
  return out;
}

std::string claimCaseName(const ::testing::TestParamInfo<ClaimCase>& info) {
  std::string n =
      info.param.name + "_" + std::string(name(info.param.lang)) + "_" + std::string(name(info.param.precision));
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

class ClaimedPropertiesOnDevice : public testing::SharedVulkanDeviceTest<::testing::TestWithParam<ClaimCase>> {};

TEST_P(ClaimedPropertiesOnDevice, Hold) {
  const ClaimCase& c = GetParam();
  if (c.precision == Precision::fp16 && !backend_->device().shaderFloat16)
    GTEST_SKIP() << backend_->device().name << " has no shaderFloat16";
  PropertyRun run(targetOf(c.key, c.name, c.lang, c.precision), *backend_);
  conformance::PropertyPoints points;
  if (!c.full) {
    points.roughness = c.precision == Precision::fp16 ? std::vector{0.5, 1.0} : std::vector{0.5};
    points.mu = {0.2, 0.9};
    points.vectors = 4000;
  }
  size_t claimed = 0;
  for (const auto& row : conformance::measureProperties(run, points)) {
    if (!row.claim.claimed) continue;
    ++claimed;
    EXPECT_FALSE(row.failsClaim()) << c.key.str() << "\n  " << describe(row) << "\n  claimed because " << row.claim.why;
    // fp32 must be able to decide every claim: an fp32 tolerance that lets a node be
    // anything would make the row pass without testing anything.
    if (c.precision == Precision::fp32) {
      EXPECT_TRUE(row.conclusive()) << describe(row);
    }
  }
  EXPECT_GT(claimed, 0u) << "every variant claims non-negativity and a normalized D";
}

INSTANTIATE_TEST_SUITE_P(Variants, ClaimedPropertiesOnDevice, ::testing::ValuesIn(claimCases()), claimCaseName);

// The same claims through the second backend: Mesa's own GLSL compiler on OpenGL (fp32 GLSL).
TEST(ClaimedPropertiesOnOpenGL, PresetsHoldTheirClaims) {
  std::unique_ptr<backends::Backend> gl;
  try {
    gl = backends::openBackend("opengl", "");
  } catch (const UserError& e) {
    GTEST_SKIP() << "no OpenGL device: " << e.what();
  }
  conformance::PropertyPoints points;
  points.roughness = {0.5, 1.0};
  points.mu = {0.2, 0.9};
  points.vectors = 4000;
  for (const auto& p : presets()) {
    PropertyTarget t = targetOf(presetKey(p.name), std::string(p.name));
    t.api = conformance::Api::opengl;
    PropertyRun run(t, *gl);
    for (const auto& row : conformance::measureProperties(run, points)) {
      EXPECT_FALSE(row.failsClaim()) << p.name << ": " << describe(row);
      if (row.claim.claimed) {
        EXPECT_TRUE(row.conclusive()) << p.name << ": " << describe(row);
      }
    }
  }
}

// ---- closed forms and includes broken on purpose ---------------------------------------

class PropertiesOnDevice : public testing::SharedVulkanDeviceTest<> {};

// At alpha = 1 (roughness 1, alpha = r^2) GGX's D is 1/pi and E(mu) has closed forms:
//   height-correlated Smith: E(mu) = 1 - mu ln(1 + 1/mu)
//   separable Smith:         E(mu) = 2 (1 - ln 2) / (1 + mu)
// Matching them within the integral's own tolerance pins down D, G and the denominator together.
TEST_F(PropertiesOnDevice, DirectionalAlbedoAtAlphaOneMatchesTheClosedForms) {
  PropertyRun correlated(targetOf(presetKey("filament"), "filament"), *backend_);
  PropertyRun separable(targetOf(presetKey("gltf"), "gltf"), *backend_);
  for (double mu : {0.2, 0.5, 0.9}) {
    const auto c = correlated.directionalAlbedo(1.0, mu), s = separable.directionalAlbedo(1.0, mu);
    EXPECT_NEAR(c.device, 1 - mu * std::log(1 + 1 / mu), c.tolerance()) << "filament, mu " << mu;
    EXPECT_NEAR(s.device, 2 * (1 - std::log(2.0)) / (1 + mu), s.tolerance()) << "gltf, mu " << mu;
    EXPECT_LT(c.tolerance(), 1e-3) << "a loose tolerance would not pin the closed form down";
  }
}

TEST_F(PropertiesOnDevice, TheLectureIsNotReciprocalAndSaysSo) {
  PropertyRun lecture(targetOf(presetKey("lecture"), "lecture"), *backend_);
  const auto r = lecture.reciprocity(2000, 1);
  EXPECT_FALSE(r.modelHolds);
  EXPECT_GT(r.modelAsymmetry, 0.1) << "f = D F G / (4 max(n.v, n.l) n.l) differs from f(l, v) by O(1)";
}

// gltf's include (or its term probe) with one line of the glsl fp32 text replaced.
enum class Which { include, probe };
PropertyTarget brokenGltf(Which which, const std::string& from, const std::string& to) {
  const VariantKey key = presetKey("gltf");
  PropertyTarget t = targetOf(key, "gltf");
  (which == Which::probe ? t.probeText : t.includeText) =
      replaced(which == Which::probe ? conformance::termProbeInclude(key, t.lang, t.precision)
                                     : emitInclude(key, {t.lang, t.precision, "gltf"}).text,
               from, to);
  return t;
}

constexpr const char* kGltfV = "float V = brdf_V_SmithGGX(NdotV, NdotL, a2);";

TEST_F(PropertiesOnDevice, PiMissingInDFailsTheNormalization) {
  PropertyRun run(brokenGltf(Which::probe, "return a2 / (brdf_PI * denomToSquare * denomToSquare);",
                             "return a2 / (denomToSquare * denomToSquare);"),
                  *backend_);
  for (double r : {0.25, 1.0}) EXPECT_FALSE(run.normalizationOfD(r).holds()) << "roughness " << r;
}

TEST_F(PropertiesOnDevice, G1FromAlphaInsteadOfAlphaSquaredFailsTheWeakFurnace) {
  PropertyRun run(brokenGltf(Which::probe, kGltfV, "float V = brdf_V_SmithGGX(NdotV, NdotL, alpha);"), *backend_);
  EXPECT_FALSE(run.weakWhiteFurnace(0.5, 0.2).holds());
}

TEST_F(PropertiesOnDevice, NdotVForNdotLBreaksReciprocity) {
  PropertyRun run(brokenGltf(Which::include, kGltfV, "float V = brdf_V_SmithGGX(NdotV, NdotV, a2);"), *backend_);
  const auto r = run.reciprocity(4000, 1);
  EXPECT_TRUE(r.modelHolds) << "the reference is gltf's, which is reciprocal";
  EXPECT_GT(r.violations, 0u);
}

TEST_F(PropertiesOnDevice, VisibilityWithoutGGainsEnergy) {
  // V = 1 / (4 n.v n.l): the microfacets never shadow, and grazing views reflect more than arrives.
  PropertyRun run(brokenGltf(Which::include, kGltfV, "float V = 0.25 / (NdotV * NdotL);"), *backend_);
  const auto e = run.directionalAlbedo(1.0, 0.1);
  EXPECT_TRUE(e.conclusive());
  EXPECT_FALSE(e.holds()) << "E = " << e.device;
}

// `brdfgen properties --include FILE`: an engine's own include against a preset's claims.
// Only what brdf_direct shows is measured (no term probe exists for someone else's file).
TEST_F(PropertiesOnDevice, CliMeasuresAnEnginesOwnInclude) {
  const std::string dir = ::testing::TempDir();
  const std::string good = emitInclude(presetKey("gltf"), {Language::glsl, Precision::fp32, "gltf"}).text;
  const std::string files[2] = {dir + "brdfgen_props_good.glsl", dir + "brdfgen_props_noG.glsl"};
  std::ofstream(files[0]) << good;
  std::ofstream(files[1]) << replaced(good, kGltfV, "float V = 0.25 / (NdotV * NdotL);");
  const std::string args = " --preset gltf --lang glsl --precision fp32 --vectors 2000";
  const auto ok = testing::runCli("properties --include " + files[0] + args);
  EXPECT_EQ(ok.status, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("not measured"), std::string::npos) << ok.out;
  EXPECT_EQ(ok.out.find("D normalization  "), std::string::npos) << "needs the term probe";
  const auto bad = testing::runCli("properties --include " + files[1] + args);
  EXPECT_EQ(bad.status, 1) << bad.out << bad.err;
  bool albedoFails = false;
  std::istringstream lines(bad.out);
  for (std::string line; std::getline(lines, line);)
    albedoFails = albedoFails ||
                  (line.find("directional albedo") != std::string::npos &&
                   line.find("roughness 1, n.v 0.1") != std::string::npos && line.find("FAILS") != std::string::npos);
  EXPECT_TRUE(albedoFails) << bad.out;
  for (const auto& f : files) std::remove(f.c_str());
}

}  // namespace
}  // namespace brdfgen
