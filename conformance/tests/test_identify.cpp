// identify: every preset's own include is identified as its preset (or a
// key computing the same function: no in-contract vector fails), and an include made by
// changing one axis of a preset is identified with that axis changed. Stopping keys early in
// the search changes nothing: the same keys examined, the same ranking, the same report.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <tuple>

#include "conformance/check/identify.h"
#include "conformance/tests/device_test.h"
#include "gen/emitter.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

class Identify : public testing::SharedVulkanDeviceTest<> {
 protected:
  static conformance::IdentifyResult run(const VariantKey& key) {
    conformance::IdentifyRequest req;
    req.includeText = emitInclude(key, {Language::glsl, Precision::fp32, ""}).text;
    req.selection.randomCount = 1000;
    return conformance::identify(req, *backend_);
  }
};

TEST_F(Identify, EveryPresetsOwnIncludeIsItsPreset) {
  for (const auto& p : presets()) {
    const auto r = run(presetKey(p.name));
    ASSERT_TRUE(r.matched()) << p.name << "\n" << conformance::formatIdentify(r);
    EXPECT_EQ(r.nearestPreset, p.name) << conformance::formatIdentify(r);
    EXPECT_TRUE(r.differsFromPreset.empty()) << conformance::formatIdentify(r);
    EXPECT_GT(r.keysExamined, 100u);
  }
}

TEST_F(Identify, OneChangedAxisIsFound) {
  const std::pair<const char*, const char*> changes[] = {{"g", "smith-separable"},
                                                         {"ndf", "beckmann"},
                                                         {"fresnel", "schlick-sg"},
                                                         {"diffuse", "burley"},
                                                         {"split", "lecture"}};
  for (const auto& [axis, value] : changes) {
    std::string text = presetKey("filament").str();
    const Axis a = *parseAxis(axis);
    const std::string from = std::string(axis) + "=" + presetKey("filament")[a].value;
    const size_t at = text.find(from);
    size_t end = text.find(',', at);
    if (end == std::string::npos) end = text.size();
    text.replace(at, end - at, std::string(axis) + "=" + value);
    const VariantKey changed = VariantKey::parse(text);
    const auto r = run(changed);
    ASSERT_TRUE(r.matched()) << text << "\n" << conformance::formatIdentify(r);
    EXPECT_EQ(r.ranked.front().key[a].value, value) << conformance::formatIdentify(r);
    EXPECT_EQ(r.nearestPreset, "filament") << conformance::formatIdentify(r);
  }
}

// A constant BRDF is no key: NO MATCH, with the best key's fail share.
TEST_F(Identify, AConstantBrdfMatchesNothing) {
  conformance::IdentifyRequest req;
  req.includeText =
      "vec3 brdf_direct(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metalness, vec3 f0)\n"
      "{\n    return vec3(0.25);\n}\n";
  req.selection.randomCount = 1000;
  const auto r = conformance::identify(req, *backend_);
  EXPECT_FALSE(r.matched()) << conformance::formatIdentify(r);
  EXPECT_GT(r.ranked.front().failShare(), 0.5) << conformance::formatIdentify(r);
  EXPECT_NE(conformance::formatIdentify(r).find("NO MATCH"), std::string::npos);
}

// The report without its first line (the timings; keys examined and vectors are compared apart).
std::string untimed(const conformance::IdentifyResult& r) {
  const std::string text = conformance::formatIdentify(r);
  return text.substr(text.find('\n'));
}

// The search stops a key once it can change nothing: with and without the stops, an include
// that is one axis from a preset (the descent moves) and one that matches nothing (the residue)
// give the same keys examined, the same ranked keys with the same counts and model distances.
TEST_F(Identify, StoppingKeysEarlyChangesNothing) {
  const VariantKey separable = *withAxisValue(presetKey("filament"), Axis::g, "smith-separable");
  const std::string includes[] = {
      emitInclude(separable, {Language::glsl, Precision::fp32, ""}).text,
      "vec3 brdf_direct(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metalness, vec3 f0)\n"
      "{\n    return albedo * (0.3 + 0.2 * dot(n, l));\n}\n"};
  for (const std::string& include : includes) {
    conformance::IdentifyRequest req;
    req.includeText = include;
    req.selection.randomCount = 1000;
    const auto stopped = conformance::identify(req, *backend_);
    req.stopEarly = false;
    const auto every = conformance::identify(req, *backend_);
    EXPECT_EQ(untimed(stopped), untimed(every));
    EXPECT_EQ(stopped.keysExamined, every.keysExamined);
    EXPECT_EQ(stopped.vectors, every.vectors);
    EXPECT_EQ(stopped.residue, every.residue);
    ASSERT_EQ(stopped.ranked.size(), every.ranked.size()) << untimed(stopped) << untimed(every);
    for (size_t i = 0; i < every.ranked.size(); ++i) {
      const auto &a = stopped.ranked[i], &b = every.ranked[i];
      EXPECT_EQ(a.key, b.key) << i;
      EXPECT_EQ(std::tie(a.vectors, a.admitted, a.warn, a.fail, a.unbounded),
                std::tie(b.vectors, b.admitted, b.warn, b.fail, b.unbounded))
          << a.key.str();
      EXPECT_EQ(a.modelDistance, b.modelDistance) << a.key.str();
      EXPECT_EQ(a.failsPerCategory, b.failsPerCategory) << a.key.str();
    }
    EXPECT_LE(stopped.subsetJudgements, every.subsetJudgements);
    std::printf("identify: %zu keys, %llu subset judgements stopping early, %llu without\n", every.keysExamined,
                static_cast<unsigned long long>(stopped.subsetJudgements),
                static_cast<unsigned long long>(every.subsetJudgements));
  }
}

}  // namespace
}  // namespace brdfgen
