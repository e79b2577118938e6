// The axis values for what engines write (ndotv=saturate-eps, dclamp,
// vclamp) and the presets of the engines reproduced from their public sources. The includes under
// conformance/tests/data/ are clean-room reproductions written for these tests (each header names
// the source file and commit it follows); none is brdfgen's own output.
// - identify names each one's preset (not a neighbour: filament-2024 differs from filament only in
//   its D cap, gltf-viewer from gltf in g and split);
// - check --include passes each against its preset (include mode: equivalent spellings, warnings
//   fail where the preset's own include has none);
// - an include made by changing one new axis value into a preset is identified with that value.
#include <gtest/gtest.h>

#include <cmath>

#include <chrono>
#include <fstream>
#include <sstream>

#include "conformance/check/check.h"
#include "conformance/check/explain.h"
#include "conformance/check/identify.h"
#include "conformance/report/check_report.h"
#include "conformance/tests/device_test.h"
#include "conformance/tests/test_data.h"
#include "gen/emitter.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

using testing::dataFile;

struct EngineInclude {
  const char* file;
  const char* preset;
  Language lang = Language::glsl;
  Precision precision = Precision::fp32;
  bool workflow = false;  // the include derives F0 from albedo and metalness (ignores f0)
  // Bevy's Fd_Burley takes pow(1 - NoV, 5) with NoV = max(n.v, 1e-4), not clamped to 1: where
  // the rounded n.v of unit vectors exceeds 1, pow of a negative base is NaN on lavapipe (GLSL
  // leaves it undefined). A true finding about the engine's code, not the judge's.
  bool nanWhereNdotVExceedsOne = false;
};
constexpr EngineInclude kEngines[] = {
    {"filament_2024.glsl", "filament-2024"},
    {"filament_mobile_2024.glsl", "filament-mobile-2024"},
    {"three.glsl", "three"},
    {"gltf_viewer.glsl", "gltf-viewer"},
    {"learnopengl.glsl", "learnopengl", Language::glsl, Precision::fp32, true},
    {"unity_urp.hlsl", "unity-urp", Language::hlsl, Precision::fp32, true},
    {"unity_urp_mobile.hlsl", "unity-urp-mobile", Language::hlsl, Precision::fp16, true},
    {"godot.glsl", "godot", Language::glsl, Precision::fp32, true},
    {"bevy.glsl", "bevy", Language::glsl, Precision::fp32, true, true},
    {"babylon.glsl", "babylon", Language::glsl, Precision::fp32, true},
};

// A preset's key with one axis set to `value` (with that value's default number).
VariantKey changed(const char* preset, Axis axis, const char* value) {
  auto k = withAxisValue(presetKey(preset), axis, value);
  EXPECT_TRUE(k.has_value()) << preset << " with " << info(axis).name << "=" << value;
  return k.value_or(presetKey(preset));
}

class EngineIncludes : public testing::SharedVulkanDeviceTest<> {
 protected:
  static conformance::IdentifyResult identify(const std::string& text, Language lang = Language::glsl,
                                              Precision precision = Precision::fp32) {
    conformance::IdentifyRequest req;
    req.includeText = text;
    req.lang = lang;
    req.precision = precision;
    req.selection.randomCount = 1000;  // as Identify's tests; the stiff categories are what tell clamps apart
    return conformance::identify(req, *backend_);
  }
};

TEST_F(EngineIncludes, IdentifyNamesEachEnginesPreset) {
  for (const auto& e : kEngines) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = identify(dataFile(e.file), e.lang, e.precision);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (e.nanWhereNdotVExceedsOne) {
      // NO MATCH by the NaN vectors alone, the preset the best key, the residue naming n.v
      ASSERT_FALSE(r.matched()) << e.file << "\n" << conformance::formatIdentify(r);
      EXPECT_EQ(r.ranked.front().key, presetKey(e.preset)) << conformance::formatIdentify(r);
      EXPECT_LE(r.ranked.front().fail, 5u) << conformance::formatIdentify(r);
      EXPECT_NE(r.residue.find("n.v >= 1"), std::string::npos) << conformance::formatIdentify(r);
    } else {
      ASSERT_TRUE(r.matched()) << e.file << "\n" << conformance::formatIdentify(r);
    }
    // an include that ignores f0 is judged with workflow inputs, and identify says so
    EXPECT_EQ(r.workflowInputs, e.workflow) << e.file << "\n" << conformance::formatIdentify(r);
    EXPECT_EQ(!r.inputsNote.empty(), e.workflow) << e.file;
    // unity_urp_mobile.hlsl in fp16 is named unity-urp: its guard acts only where unity-urp's fp16
    // model overflows (where that key admits anything), and the guard's clamp of a possibly-NaN
    // D V admits NaN on more vectors, so the unguarded key explains more (docs/identify.md).
    const std::string expected = std::string(e.preset) == "unity-urp-mobile" ? "unity-urp" : e.preset;
    EXPECT_EQ(r.nearestPreset, expected) << e.file << "\n" << conformance::formatIdentify(r);
    EXPECT_TRUE(r.differsFromPreset.empty()) << e.file << "\n" << conformance::formatIdentify(r);
    // the target is under 30 s per include on 2 cores; docs/identify.md has the measured
    // figures (not asserted here: a shared CI machine's load would make it a flaky test)
    std::printf("identify %s: %.1f s in all (%zu keys, %.1f s search)\n", e.file, s, r.keysExamined, r.searchSeconds);
  }
}

TEST_F(EngineIncludes, PassCheckAgainstTheirPreset) {
  for (const auto& e : kEngines) {
    conformance::CheckRequest req;
    req.key = presetKey(e.preset);
    req.label = e.preset;
    req.lang = e.lang;
    req.precision = e.precision;
    req.workflowInputs = e.workflow;
    req.selection = vectors::defaultSelection();
    req.selection.randomCount = 20000;
    const auto own = conformance::runCheck(req, *backend_);
    ASSERT_TRUE(own.passed()) << e.preset << "\n" << conformance::formatCheckTable(own);
    req.warnIsFail = own.total.warn == 0;
    req.includeText = dataFile(e.file);
    req.equivalentSpellings = true;
    req.keepFailures = 1000;
    const auto r = conformance::runCheck(req, *backend_);
    if (!e.nanWhereNdotVExceedsOne) {
      EXPECT_TRUE(r.passed()) << e.file << "\n" << conformance::formatCheckTable(r) << conformance::formatFailures(r);
      continue;
    }
    // It fails, and only there: every failure a NaN on a vector whose float n.v exceeds 1.
    EXPECT_FALSE(r.passed()) << e.file << "\n" << conformance::formatCheckTable(r);
    EXPECT_EQ(r.failures.size(), r.total.fail) << e.file;
    for (const auto& f : r.failures) {
      const auto& x = f.input;
      const float nv = x.n[0] * x.v[0] + x.n[1] * x.v[1] + x.n[2] * x.v[2];
      EXPECT_TRUE(std::isnan(f.judgement.device[0]) || std::isnan(f.judgement.device[1]) ||
                  std::isnan(f.judgement.device[2]))
          << e.file << " " << f.category << "[" << f.index << "]\n"
          << conformance::formatFailures(r);
      EXPECT_GT(nv, 1.0f) << e.file << " " << f.category << "[" << f.index << "]\n" << conformance::formatFailures(r);
    }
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

// explain over the new axes: an include with a clamp its preset lacks fails the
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

// Each new engine's include against its preset's one-axis neighbours on the axes that make the
// engine: the neighbour fails, and explain names the axis back (so the passes above are not a
// judge that admits anything, and each value is what tells the engine apart).
TEST_F(EngineIncludes, NewEnginesFailTheirOneAxisNeighboursWithTheAxisNamed) {
  struct Neighbour {
    const char* file;
    const char* preset;
    Language lang;
    Axis axis;
    const char* value;
  };
  const Neighbour neighbours[] = {
      {"learnopengl.glsl", "learnopengl", Language::glsl, Axis::denom, "clamped"},
      {"learnopengl.glsl", "learnopengl", Language::glsl, Axis::split, "metalness"},
      {"unity_urp.hlsl", "unity-urp", Language::hlsl, Axis::split, "metalness"},
      {"unity_urp.hlsl", "unity-urp", Language::hlsl, Axis::diffuse, "lambert"},
      {"godot.glsl", "godot", Language::glsl, Axis::f90, "from-f0"},
      {"godot.glsl", "godot", Language::glsl, Axis::diffuse, "lambert"},
      {"bevy.glsl", "bevy", Language::glsl, Axis::multiscatter, "none"},
      {"bevy.glsl", "bevy", Language::glsl, Axis::diffuse, "burley"},
      {"babylon.glsl", "babylon", Language::glsl, Axis::ndotl, "saturate"},
      {"babylon.glsl", "babylon", Language::glsl, Axis::remap, "squared"},
  };
  for (const auto& n : neighbours) {
    const VariantKey key = changed(n.preset, n.axis, n.value);
    conformance::CheckRequest req;
    req.key = resolvedFor(key, Precision::fp32);
    req.lang = n.lang;
    req.precision = Precision::fp32;
    req.workflowInputs = true;
    req.equivalentSpellings = true;
    req.selection = vectors::defaultSelection();
    req.selection.randomCount = 4000;
    req.includeText = dataFile(n.file);
    const auto r = conformance::runCheck(req, *backend_);
    ASSERT_FALSE(r.passed()) << n.file << " against " << key.str() << "\n" << conformance::formatCheckTable(r);
    const auto e = conformance::explainFailures(r, req.key, Precision::fp32);
    ASSERT_FALSE(e.ranked.empty());
    const std::string back = std::string(info(n.axis).name) + "=" + presetKey(n.preset)[n.axis].value;
    EXPECT_EQ(e.ranked.front().change.substr(0, back.size()), back) << n.file << " against " << key.str() << "\n"
                                                                    << conformance::formatExplanation(e);
  }
}

// Without --inputs, identify measures on the device whether the include reads f0: a workflow
// include is judged with workflow inputs (and says so); an include that reads f0 keeps it.
TEST_F(EngineIncludes, IdentifySwitchesToWorkflowInputsOnlyWhereTheIncludeIgnoresF0) {
  const auto workflow = identify(dataFile("learnopengl.glsl"));
  EXPECT_TRUE(workflow.workflowInputs) << conformance::formatIdentify(workflow);
  EXPECT_NE(conformance::formatIdentify(workflow).find("do not depend on f0"), std::string::npos);
  const auto given = identify(emitInclude(presetKey("learnopengl"), {Language::glsl, Precision::fp32, ""}).text);
  EXPECT_FALSE(given.workflowInputs) << conformance::formatIdentify(given);
  EXPECT_TRUE(given.matched()) << conformance::formatIdentify(given);
  EXPECT_EQ(given.nearestPreset, "learnopengl");
  // given on purpose: every key then fails the workflow include (F0 is not the vectors' f0)
  conformance::IdentifyRequest req;
  req.includeText = dataFile("learnopengl.glsl");
  req.selection.randomCount = 1000;
  req.inputs = conformance::F0Inputs::given;
  EXPECT_FALSE(conformance::identify(req, *backend_).matched());
}

// One quirk outside the key space (Bevy's include with its roughness floor at 0.15 instead of
// 0.089 and no other change: no clamp value's default is 0.15): NO MATCH, a best key whose model is
// bounded on most vectors (no NaN key wins), the engine's preset as the nearest, and the residue
// described by the roughness.
TEST_F(EngineIncludes, AQuirkOutsideTheKeySpaceIsNoMatchNearTheEngine) {
  std::string text = dataFile("bevy.glsl");
  const std::string floor = "clamp(roughness, 0.089, 1.0)";
  ASSERT_NE(text.find(floor), std::string::npos);
  text.replace(text.find(floor), floor.size(), "clamp(roughness, 0.15, 1.0)");
  const auto r = identify(text);
  ASSERT_FALSE(r.matched()) << conformance::formatIdentify(r);
  EXPECT_LT(r.ranked.front().unboundedShare(), 0.05) << conformance::formatIdentify(r);
  EXPECT_EQ(r.nearestPreset, "bevy") << conformance::formatIdentify(r);
  EXPECT_NE(r.residue.find("roughness <= "), std::string::npos) << conformance::formatIdentify(r);
}

// LearnOpenGL's NdotH = max(n.h, 0) is a spelling of saturate(n.h) (n.h <= 1 for unit vectors):
// held to the preset's own spelling it fails where the rounded dot exceeds 1 at D's peak (mirror
// vectors), and include mode admits it there and nowhere else.
TEST_F(EngineIncludes, AnNdotHClampedFromBelowOnlyIsASpelling) {
  conformance::CheckRequest req;
  req.key = presetKey("learnopengl");
  req.lang = Language::glsl;
  req.precision = Precision::fp32;
  req.workflowInputs = true;
  req.selection = vectors::defaultSelection();
  req.selection.randomCount = 20000;
  req.includeText = dataFile("learnopengl.glsl");
  req.keepFailures = 1000;
  req.warnIsFail = true;  // as check --include does where the preset's own include has no warning
  req.equivalentSpellings = false;
  const auto own = conformance::runCheck(req, *backend_);
  ASSERT_FALSE(own.passed()) << conformance::formatCheckTable(own);
  for (const auto& f : own.failures) EXPECT_EQ(f.category, "mirror") << conformance::formatFailures(own);
  req.equivalentSpellings = true;
  const auto hull = conformance::runCheck(req, *backend_);
  EXPECT_TRUE(hull.passed()) << conformance::formatCheckTable(hull) << conformance::formatFailures(hull);
}

// A key whose own model is NaN on every vector cannot win: its vectors are no evidence.
TEST_F(EngineIncludes, AKeyWhoseModelIsNonFiniteIsNoEvidence) {
  const auto r = identify(dataFile("godot.glsl"));
  for (const auto& s : r.ranked) EXPECT_LE(s.admitted + s.fail + s.unbounded, s.vectors);
  ASSERT_FALSE(r.ranked.empty());
  EXPECT_LT(r.ranked.front().unboundedShare(), conformance::IdentifyResult::kMostlyUnbounded);
}

}  // namespace
}  // namespace brdfgen
