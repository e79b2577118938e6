// `brdfgen recommend` (conformance/recommend/): the budget's parser and its misses, the scene's
// domain, the device's veto on an unstable key, and the command line's contract.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "conformance/recommend/budget.h"
#include "conformance/recommend/domain.h"
#include "conformance/recommend/recommend.h"
#include "conformance/tests/cli_runner.h"
#include "conformance/tests/device_test.h"
#include "gen/scene.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

using recommend::Bound;
using recommend::Budget;
using recommend::Lobe;
using recommend::Metric;
using recommend::parseBound;
using testing::lineCount;
using testing::runCli;

std::string example(const std::string& name) { return std::string(BRDFGEN_SOURCE_DIR) + "/docs/examples/" + name; }

TEST(RecommendBudget, ParsesEachMetricAndLobe) {
  const Bound a = parseBound("p99-rel:0.05");
  EXPECT_EQ(a.metric, Metric::p99Rel);
  EXPECT_EQ(a.lobe, Lobe::total);
  EXPECT_EQ(a.limit, 0.05);
  const Bound b = parseBound("mean-rel:1e-3:specular");
  EXPECT_EQ(b.metric, Metric::meanRel);
  EXPECT_EQ(b.lobe, Lobe::specular);
  EXPECT_EQ(b.limit, 1e-3);
  EXPECT_EQ(parseBound("max-abs:0:total").metric, Metric::maxAbs);
  EXPECT_EQ(parseBound("max-abs:0.5:specular").str(), "max-abs:0.5:specular");
}

TEST(RecommendBudget, MalformedSpecsAreUserErrorsNamingTheFix) {
  for (const char* spec : {"p99-rel:abc", "p99:0.1", "p99-rel:-0.1", "p99-rel", "p99-rel:0.1:diffuse", "p99-rel:inf",
                           "p99-rel:0.1:total:x", "p99-rel:0.1x", "mean-rel:"}) {
    try {
      parseBound(spec);
      ADD_FAILURE() << "accepted " << spec;
    } catch (const UserError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::string("'") + spec + "'"), std::string::npos) << what;
      EXPECT_NE(what.find("METRIC:BOUND"), std::string::npos) << what;
    }
  }
}

compare::ErrorStats row(const std::string& category, double p99, double mean, double maxAbs) {
  compare::ErrorStats s;
  s.category = category;
  s.vectors = s.measured = 100;
  s.p99 = p99;
  s.mean = mean;
  s.maxAbs = maxAbs;
  return s;
}

TEST(RecommendBudget, MissesNameTheBudgetedCategoryAndHowFarWorstFirst) {
  compare::ModelError e;
  e.total = {row("random", 0.2, 0.001, 0.02), row("workflow", 0.15, 0.01, 0.01), row("mirror", 9, 9, 9),
             row("all", 9, 9, 9)};
  e.specular = {row("random", 0.5, 0.5, 0.5), row("all", 0.5, 0.5, 0.5)};
  Budget budget;
  budget.bounds = {parseBound("p99-rel:0.1"), parseBound("mean-rel:0.05")};
  const auto m = recommend::misses(budget, e);
  ASSERT_EQ(m.size(), 2u);  // the stiff mirror and "all" are not held to it; mean-rel holds on the draws
  EXPECT_EQ(m[0].category, "random");
  EXPECT_NEAR(m[0].ratio(), 2.0, 1e-12);
  EXPECT_EQ(m[1].category, "workflow");
  EXPECT_EQ(m[0].str(), "p99-rel:0.1 on random: 0.2 (2x the bound)");
  budget.bounds = {parseBound("mean-rel:0.4:specular"), parseBound("max-abs:0"), parseBound("p99-rel:0.19")};
  const auto n = recommend::misses(budget, e);
  ASSERT_EQ(n.size(), 4u);
  EXPECT_EQ(n[0].bound, "max-abs:0");  // a bound of 0 is missed by any error: the worst
  EXPECT_EQ(n[1].bound, "max-abs:0");
  EXPECT_EQ(n[2].bound, "mean-rel:0.4:specular");  // 1.25x
  EXPECT_EQ(n[3].bound, "p99-rel:0.19");           // 1.05x
  EXPECT_EQ(recommend::drawsMeanError(e), 0.001);
  EXPECT_TRUE(recommend::budgeted("random"));
  EXPECT_FALSE(recommend::budgeted("grazing"));
  EXPECT_FALSE(recommend::budgeted("all"));
}

TEST(RecommendDomain, TheSunOnlySceneGivesItsLightAndMaterialOnly) {
  const Scene scene = loadScene(example("sun-dielectrics.toml"));
  const recommend::Domain d = recommend::sceneDomain(scene, Precision::fp32, 500, 1);
  const size_t random = vectors::categoryIndex("random");
  const auto& dir = scene.lights[0].direction;
  size_t drawn = 0;
  ASSERT_GT(d.records.size(), 500u);
  for (size_t i = 0; i < d.records.size(); ++i) {
    const auto& r = d.records[i];
    EXPECT_EQ(r.metalness, 0.0f);
    EXPECT_EQ(r.f0[1], 0.04f);
    EXPECT_GE(r.roughness, 0.2f);
    EXPECT_LE(r.roughness, 1.0f);
    if (d.category[i] != random) continue;
    ++drawn;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.l[c], -dir[c], 1e-6);
    EXPECT_GT(r.n[0] * r.l[0] + r.n[1] * r.l[1] + r.n[2] * r.l[2], 0.0f);
  }
  EXPECT_EQ(drawn, 500u);
  EXPECT_EQ(std::count(d.categories.begin(), d.categories.end(), vectors::categoryIndex("huge")), 0);
  EXPECT_EQ(std::count(d.categories.begin(), d.categories.end(), vectors::categoryIndex("workflow")), 0);
  EXPECT_EQ(std::count(d.categories.begin(), d.categories.end(), vectors::categoryIndex("mirror")), 1);
}

using RecommendOnDevice = testing::SharedVulkanDeviceTest<>;

// A scene whose roughness reaches 0.1.
Scene smoothScene() {
  return parseScene(
      "preset = \"ue4\"\nprecision = \"fp16\"\n[material]\nmetalness = 0.0\nroughness = { min = 0.1, max = "
      "1.0 }\nf0 = 0.04\n[[lights]]\ntype = \"directional\"\ndirection = [0.0, -1.0, 0.0]\ncolor = [1.0, 1.0, 1.0]\n"
      "intensity = 1.0\n",
      "smooth.toml");
}

TEST_F(RecommendOnDevice, PassesOverTheCheapestKeyWhenItIsUnstableInFp16) {
  recommend::RecommendRequest req;
  req.scene = smoothScene();
  req.lang = Language::glsl;
  req.precision = Precision::fp16;
  req.budget.bounds = {parseBound("p99-rel:1")};
  req.vectors = 400;
  req.rounds = 0;
  // D's peak: the mirror category puts n.h at 1 for every roughness.
  req.stiff = std::vector<size_t>{vectors::categoryIndex("mirror")};
  // filament-mobile costs less than ue4 and is as near the ground truth, but its D through |n x h|^2
  // (ggx-lagrange) divides a2 by (1 - n.h^2) + (n.h a2)^2, which at n.h = 1 is (a2)^2 >= 1e-8 for
  // r >= 0.1 (its clamp is 0.089): below fp16's smallest normal (6.1e-5), flushed to 0. ue4's D
  // (the plain GGX form) stays finite there.
  req.candidates = {presetKey("filament-mobile"), presetKey("ue4")};
  const auto r = recommend::recommend(req, *backend_);
  ASSERT_TRUE(r.winner) << r.closest;
  EXPECT_EQ(r.candidates[*r.winner].key, presetKey("ue4"));
  const auto it = std::find_if(r.candidates.begin(), r.candidates.end(),
                               [&](const recommend::Candidate& c) { return c.key == presetKey("filament-mobile"); });
  ASSERT_NE(it, r.candidates.end());
  EXPECT_LT(it->cost, r.candidates[*r.winner].cost) << "filament-mobile must be the cheaper one to pass over";
  EXPECT_TRUE(it->misses.empty()) << it->reason;
  EXPECT_EQ(it->status, recommend::Status::unstable) << it->reason;
  EXPECT_GT(it->unstable, 0u);
  EXPECT_NE(it->reason.find("unstable in fp16"), std::string::npos) << it->reason;
  EXPECT_NE(it->reason.find("mirror"), std::string::npos) << it->reason;
}

TEST_F(RecommendOnDevice, PresetsSearchOnTheSunSceneIsNoCostlierThanItsPresetAndWithinBudget) {
  recommend::RecommendRequest req;
  req.scene = loadScene(example("sun-dielectrics.toml"));
  req.budget.bounds = {parseBound("p99-rel:0.5"), parseBound("mean-rel:0.1")};
  req.search = recommend::Search::presets;
  req.vectors = 400;
  req.rounds = 0;
  const auto r = recommend::recommend(req, *backend_);
  ASSERT_TRUE(r.winner) << r.closest;
  const auto& w = r.candidates[*r.winner];
  EXPECT_TRUE(w.misses.empty());
  EXPECT_TRUE(w.wholeDomain);
  EXPECT_EQ(w.unstable, 0u);
  EXPECT_EQ(w.fail, 0u);
  EXPECT_EQ(w.sceneFail, 0u);
  EXPECT_GT(w.sceneVectors, 0u);
  const auto& base = r.candidates[r.baselineIndex];
  EXPECT_EQ(r.baseline, "lecture");
  ASSERT_TRUE(base.counts);
  EXPECT_LE(w.cost, base.cost);
  // Every other preset was examined, with a reason.
  EXPECT_GE(r.keysExamined, presets().size());
  for (const auto& c : r.candidates) {
    if (&c != &w) EXPECT_FALSE(c.reason.empty()) << c.name();
  }
}

// ---- The command line ------------------------------------------------------------------------

void expectBadInput(const std::string& args, const std::string& mentions) {
  const auto r = runCli("recommend " + args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.out << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(mentions), std::string::npos) << args << "\n" << r.err;
  EXPECT_EQ(r.out.find("recommend for"), std::string::npos) << "device work began: " << r.out;
}

TEST(RecommendCli, BadInputIsOneLineAndExit2BeforeAnyDeviceWork) {
  const std::string sun = "--scene " + example("sun-dielectrics.toml");
  expectBadInput(sun + " --budget p99-rel:abc", "'p99-rel:abc': the bound 'abc' is not a number");
  expectBadInput(sun + " --budget p42-rel:0.1", "unknown metric 'p42-rel'");
  expectBadInput(sun + " --budget p99-rel:-1", "must be finite and >= 0");
  expectBadInput(sun + " --budget p99-rel:0.1 --keep shiny", "--keep 'shiny': unknown property");
  // The lecture computes no radiometric radiance (no 1/pi on its diffuse): a max-abs bound is refused
  // at the scene's preset line.
  expectBadInput(sun + " --budget max-abs:0.01", "sun-dielectrics.toml:5: preset 'lecture': a max-abs budget");
  expectBadInput("--budget p99-rel:0.1", "exactly one of --scene FILE");
  expectBadInput("--preset nope --budget p99-rel:0.1", "presets are: lecture");
  expectBadInput("--scene /nonexistent.toml --budget p99-rel:0.1", "/nonexistent.toml");
  expectBadInput(sun + " --budget p99-rel:0.1 --search everything", "unknown --search 'everything'");
}

TEST(RecommendCli, AZeroBudgetExits1NamingTheClosest) {
  const auto dir = std::filesystem::temp_directory_path() / ("brdfgen_recommend_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string json = (dir / "r.json").string(), include = (dir / "sun.glsl").string();
  const auto r =
      runCli("recommend --scene " + example("sun-dielectrics.toml") +
             " --budget p99-rel:0 --search presets --vectors 200 --rounds 0 --json " + json + " --emit " + include);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("NO CANDIDATE meets the budget; closest: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("p99-rel:0 on random: "), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(include));  // nothing to emit
  const auto j = nlohmann::json::parse(testing::slurp(json));
  EXPECT_TRUE(j["key"].is_null());
  EXPECT_FALSE(j["closest"].get<std::string>().empty());
  EXPECT_GE(j["candidates"].size(), presets().size());
  std::filesystem::remove_all(dir);
}

TEST(RecommendCli, EmitsTheWinnersSpecializedIncludeAndItsManifest) {
  const auto dir = std::filesystem::temp_directory_path() / ("brdfgen_recommend_emit_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string json = (dir / "r.json").string(), include = (dir / "sun.glsl").string();
  const auto r = runCli("recommend --scene " + example("sun-dielectrics.toml") +
                        " --budget p99-rel:0.5 --budget mean-rel:0.1 --search presets --vectors 200 --rounds 0 "
                        "--json " +
                        json + " --emit " + include);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("RECOMMENDED: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ranked by: static cost"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(testing::slurp(json));
  const std::string key = j["key"];
  EXPECT_EQ(j["measurements"]["key"], key);
  const auto manifest = nlohmann::json::parse(testing::slurp(include + ".manifest.json"));
  EXPECT_EQ(manifest["variant"], key);
  EXPECT_TRUE(manifest["specialized"].get<bool>());
  EXPECT_FALSE(manifest["removed"].empty());
  EXPECT_NE(testing::slurp(include).find("brdf_shade"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// The axes search on every example scene in fp32, and the sun-only one in fp16 (some 10 s each:
// label full, RecommendAxesExamples). The metals-only scene's own preset, the lecture, costs 2 % less
// than the winner but misses the budget (its 4 max(n.v, n.l) denominator), so there the cost is not
// compared.
TEST(RecommendAxes, DISABLED_EveryExampleSceneGetsAStableVariantWithinTheBudget) {
  for (const auto& [scene, precision] :
       std::vector<std::pair<std::string, std::string>>{{"sun-dielectrics.toml", "fp32"},
                                                        {"sun-dielectrics.toml", "fp16"},
                                                        {"indoor.toml", "fp32"},
                                                        {"metals-product.toml", "fp32"}}) {
    const auto dir = std::filesystem::temp_directory_path() / ("brdfgen_recommend_axes_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string json = (dir / "r.json").string();
    const auto r = runCli("recommend --scene " + example(scene) + " --precision " + precision +
                          " --budget mean-rel:0.1 --budget p99-rel:0.5 --rounds 0 --json " + json);
    ASSERT_EQ(r.status, 0) << scene << " " << precision << "\n" << r.out << r.err;
    const auto j = nlohmann::json::parse(testing::slurp(json));
    double winner = 0, baseline = 0;
    for (const auto& c : j["candidates"]) {
      if (c["status"] == "recommended") {
        winner = c["static_cost"]["weighted"];
        EXPECT_EQ(c["device"]["unstable"], 0) << scene;
        EXPECT_EQ(c["device"]["fail"], 0) << scene;
        EXPECT_EQ(c["device"]["scene_fail"], 0) << scene;
        EXPECT_TRUE(c["misses"].empty()) << scene;
      }
      if (c["key"] == presetKey(j["baseline"].get<std::string>()).str()) baseline = c["static_cost"]["weighted"];
    }
    EXPECT_GT(winner, 0) << scene;
    EXPECT_GT(j["keys_examined"].get<int>(), 300) << scene;
    if (scene != "metals-product.toml") EXPECT_LE(winner, baseline) << scene << " " << precision;
    std::filesystem::remove_all(dir);
  }
}

}  // namespace
}  // namespace brdfgen
