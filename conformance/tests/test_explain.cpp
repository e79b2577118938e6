// explainFailures: an include that differs from the preset in one axis
// fails the preset's check, and the explanation names that axis and value, one test per
// axis family (D, G/V, F, diffuse, split, clamp).
#include <gtest/gtest.h>

#include "conformance/check/check.h"
#include "conformance/check/explain.h"
#include "conformance/report/check_report.h"
#include "conformance/tests/device_test.h"
#include "gen/emitter.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

class Explain : public testing::SharedVulkanDeviceTest<::testing::TestWithParam<std::pair<const char*, const char*>>> {
};

TEST_P(Explain, OneChangedAxisIsNamed) {
  const auto [axisName, value] = GetParam();
  const VariantKey preset = presetKey("filament");
  VariantKey changed = VariantKey::parse(preset.str());
  const Axis axis = *parseAxis(axisName);
  changed[axis] = VariantKey::parse([&] {
    std::string t = preset.str();
    const std::string from = std::string(axisName) + "=" + preset[axis].value;
    const size_t at = t.find(from);
    size_t end = t.find(',', at);
    if (end == std::string::npos) end = t.size();
    return t.replace(at, end - at, std::string(axisName) + "=" + value);
  }())[axis];
  conformance::CheckRequest req;
  req.key = preset;
  req.label = "filament";
  req.selection = vectors::defaultSelection();
  req.selection.randomCount = 4000;
  req.includeText = emitInclude(changed, {Language::glsl, Precision::fp32, ""}).text;
  const auto r = conformance::runCheck(req, *backend_);
  ASSERT_FALSE(r.passed()) << changed.str() << " computes the preset's function on these vectors";
  const auto e = conformance::explainFailures(r, resolvedFor(preset, Precision::fp32), Precision::fp32);
  ASSERT_FALSE(e.ranked.empty());
  const std::string expected = std::string(axisName) + "=" + value;
  EXPECT_EQ(e.ranked.front().change, expected) << conformance::formatExplanation(e);
  // every failure it can judge is explained; those it cannot (its interval admits anything: the
  // changed key's 0/0 at r = 0 for clamp=none) are few, and no evidence either way
  EXPECT_EQ(e.ranked.front().failuresExplained, e.ranked.front().failures) << conformance::formatExplanation(e);
  EXPECT_EQ(e.ranked.front().failures + e.ranked.front().noEvidence, e.failures);
  EXPECT_LE(e.ranked.front().noEvidence * 20, e.failures) << conformance::formatExplanation(e);
  EXPECT_NE(conformance::formatExplanation(e).find("vanish with " + expected), std::string::npos)
      << conformance::formatExplanation(e);
}

INSTANTIATE_TEST_SUITE_P(AxisFamilies, Explain,
                         ::testing::Values(std::pair{"ndf", "beckmann"}, std::pair{"g", "smith-separable"},
                                           std::pair{"fresnel", "schlick-sg"}, std::pair{"diffuse", "burley"},
                                           std::pair{"split", "lecture"}, std::pair{"clamp", "none"}),
                         [](const auto& info) { return std::string(info.param.first); });

// A change no single axis explains (two axes at once) is said so, not pinned on one.
TEST_F(Explain, TwoChangedAxesAreNotPinnedOnOne) {
  VariantKey changed = VariantKey::parse(
      "ndf=beckmann,remap=squared,clamp=perceptual:0.045,g=smith-separable,denom=visibility,ndotv=clamp-min,"
      "fresnel=schlick,f90=from-f0,diffuse=lambert,split=metalness");
  conformance::CheckRequest req;
  req.key = presetKey("filament");
  req.label = "filament";
  req.selection.randomCount = 4000;
  req.includeText = emitInclude(changed, {Language::glsl, Precision::fp32, ""}).text;
  const auto r = conformance::runCheck(req, *backend_);
  ASSERT_FALSE(r.passed());
  const auto e = conformance::explainFailures(r, resolvedFor(req.key, Precision::fp32), Precision::fp32);
  EXPECT_FALSE(e.explained) << conformance::formatExplanation(e);
  EXPECT_EQ(conformance::formatExplanation(e).find("vanish with"), std::string::npos);
}

}  // namespace
}  // namespace brdfgen
