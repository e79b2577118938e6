// identify: every preset's own include is identified as its preset (or a
// key computing the same function: no in-contract vector fails), and an include made by
// changing one axis of a preset is identified with that axis changed.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace brdfgen
