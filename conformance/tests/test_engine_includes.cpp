// Issue 11, items 3 and 4: the axis values for what engines write (ndotv=saturate-eps, dclamp,
// vclamp) and the presets of the engines reproduced from their public sources. The includes under
// conformance/tests/data/ are clean-room reproductions written for these tests (each header names
// the source file and commit it follows); none is brdfgen's own output.
// - identify names each one's preset (not a neighbour: filament-2024 differs from filament only in
//   its D cap, gltf-viewer from gltf in g and split);
// - check --include passes each against its preset (include mode: equivalent spellings, warnings
//   fail where the preset's own include has none);
// - an include made by changing one new axis value into a preset is identified with that value.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "conformance/check.h"
#include "conformance/check_report.h"
#include "conformance/explain.h"
#include "conformance/identify.h"
#include "conformance/tests/device_test.h"
#include "gen/emitter.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

std::string dataFile(const std::string& name) {
  std::ifstream in(std::string(BRDFGEN_SOURCE_DIR) + "/conformance/tests/data/" + name, std::ios::binary);
  EXPECT_TRUE(in.good()) << name;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct EngineInclude {
  const char* file;
  const char* preset;
};
constexpr EngineInclude kEngines[] = {
    {"filament_2024.glsl", "filament-2024"},
    {"filament_mobile_2024.glsl", "filament-mobile-2024"},
    {"three.glsl", "three"},
    {"gltf_viewer.glsl", "gltf-viewer"},
};

// A preset's key with one axis set to `value` (with that value's default number).
VariantKey changed(const char* preset, Axis axis, const char* value) {
  auto k = withAxisValue(presetKey(preset), axis, value);
  EXPECT_TRUE(k.has_value()) << preset << " with " << info(axis).name << "=" << value;
  return k.value_or(presetKey(preset));
}

class EngineIncludes : public testing::SharedVulkanDeviceTest<> {
 protected:
  static conformance::IdentifyResult identify(const std::string& text) {
    conformance::IdentifyRequest req;
    req.includeText = text;
    req.selection.randomCount = 1000;  // as Identify's tests; the stiff categories are what tell clamps apart
    return conformance::identify(req, *backend_);
  }
};

TEST_F(EngineIncludes, IdentifyNamesEachEnginesPreset) {
  for (const auto& e : kEngines) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = identify(dataFile(e.file));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(r.matched()) << e.file << "\n" << conformance::formatIdentify(r);
    EXPECT_EQ(r.nearestPreset, e.preset) << e.file << "\n" << conformance::formatIdentify(r);
    EXPECT_TRUE(r.differsFromPreset.empty()) << e.file << "\n" << conformance::formatIdentify(r);
    // issue 11's target is under 30 s per include on 2 cores; docs/identify.md has the measured
    // figures (not asserted here: a shared CI machine's load would make it a flaky test)
    std::printf("identify %s: %.1f s in all (%zu keys, %.1f s search)\n", e.file, s, r.keysExamined, r.searchSeconds);
  }
}

TEST_F(EngineIncludes, PassCheckAgainstTheirPreset) {
  for (const auto& e : kEngines) {
    conformance::CheckRequest req;
    req.key = presetKey(e.preset);
    req.label = e.preset;
    req.lang = Language::glsl;
    req.precision = Precision::fp32;
    req.selection = vectors::defaultSelection();
    req.selection.randomCount = 20000;
    const auto own = conformance::runCheck(req, *backend_);
    ASSERT_TRUE(own.passed()) << e.preset << "\n" << conformance::formatCheckTable(own);
    req.warnIsFail = own.total.warn == 0;
    req.includeText = dataFile(e.file);
    req.equivalentSpellings = true;
    const auto r = conformance::runCheck(req, *backend_);
    EXPECT_TRUE(r.passed()) << e.file << "\n" << conformance::formatCheckTable(r) << conformance::formatFailures(r);
  }
}

// Engines' includes against the preset they are nearest to but are not: the V, split, Fresnel or
// clamp that tells them apart must fail (so the passes above are not a judge that admits anything).
// filament_2024.glsl against filament is not among them: Filament's cap min(D, 65464.33) acts only
// at D's peak for r < 0.047, where the fp32 interval of D is some 50 % wide (the cancellation of
// n.h^2 (a2 - 1) + 1): check passes it against filament too, and identify tells the two apart by
// the model's distance from the outputs (docs/identify.md).
TEST_F(EngineIncludes, FailAgainstTheNeighbourPreset) {
  const std::pair<const char*, const char*> pairs[] = {
      {"gltf_viewer.glsl", "gltf"}, {"three.glsl", "gltf-viewer"}, {"filament_mobile_2024.glsl", "filament-2024"}};
  for (const auto& [file, preset] : pairs) {
    conformance::CheckRequest req;
    req.key = presetKey(preset);
    req.lang = Language::glsl;
    req.precision = Precision::fp32;
    req.selection = vectors::defaultSelection();
    req.selection.randomCount = 4000;
    req.includeText = dataFile(file);
    req.equivalentSpellings = true;
    const auto r = conformance::runCheck(req, *backend_);
    EXPECT_FALSE(r.passed()) << file << " against " << preset << "\n" << conformance::formatCheckTable(r);
  }
}

// One include per new axis value: a preset's key with that axis changed, emitted by brdfgen, is
// identified with the value (base presets chosen where the value acts on the stiff vectors:
// n.v = 0 or 1e-7 at grazing, D's peak at r = 1e-4). dclamp=max is not among them: wherever D
// exceeds 65504 in fp32 its interval contains the cap, so the preset without it admits every
// vector and is nearer a preset (docs/identify.md); dclamp=max is tested on an engine's include
// instead (filament_2024.glsl is identified as filament-2024, dclamp=max:65464.3273898023, above).
TEST_F(EngineIncludes, OneChangedNewAxisValueIsFound) {
  struct Change {
    const char* preset;
    Axis axis;
    const char* value;
  };
  const Change changes[] = {
      {"gltf-viewer", Axis::ndotv, "saturate-eps"},
      {"gltf", Axis::dclamp, "eps"},
      {"gltf-viewer", Axis::vclamp, "eps"},
      {"gltf-viewer", Axis::vclamp, "max"},
  };
  for (const auto& c : changes) {
    const VariantKey key = changed(c.preset, c.axis, c.value);
    const auto r = identify(emitInclude(key, {Language::glsl, Precision::fp32, ""}).text);
    ASSERT_TRUE(r.matched()) << key.str() << "\n" << conformance::formatIdentify(r);
    EXPECT_EQ(r.ranked.front().key[c.axis], key[c.axis]) << key.str() << "\n" << conformance::formatIdentify(r);
    EXPECT_EQ(r.nearestPreset, c.preset) << conformance::formatIdentify(r);
  }
}

// explain (issue 11, item 2) over the new axes: an include with a clamp its preset lacks fails the
// preset's check, and the explanation names the clamp.
TEST_F(EngineIncludes, ExplainNamesTheClamp) {
  struct Change {
    const char* preset;
    Axis axis;
    const char* value;
  };
  const Change changes[] = {{"filament", Axis::dclamp, "eps"}, {"gltf-viewer", Axis::vclamp, "eps"}};
  for (const auto& c : changes) {
    const VariantKey preset = presetKey(c.preset);
    const VariantKey key = changed(c.preset, c.axis, c.value);
    conformance::CheckRequest req;
    req.key = preset;
    req.label = c.preset;
    req.selection = vectors::defaultSelection();
    req.selection.randomCount = 4000;
    req.includeText = emitInclude(key, {Language::glsl, Precision::fp32, ""}).text;
    const auto r = conformance::runCheck(req, *backend_);
    ASSERT_FALSE(r.passed()) << key.str() << " computes the preset's function on these vectors";
    const auto e = conformance::explainFailures(r, resolvedFor(preset, Precision::fp32), Precision::fp32);
    ASSERT_FALSE(e.ranked.empty());
    const std::string expected = std::string(info(c.axis).name) + "=" + c.value;
    EXPECT_EQ(e.ranked.front().change.substr(0, expected.size()), expected) << conformance::formatExplanation(e);
    EXPECT_EQ(e.ranked.front().failuresExplained, e.failures) << conformance::formatExplanation(e);
  }
}

}  // namespace
}  // namespace brdfgen
