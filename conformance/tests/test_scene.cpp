// Scene files (gen/scene.h): the examples load, and every kind of bad input is rejected with
// "file:line: field: what is wrong", exit status 2 and nothing written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "conformance/tests/cli_runner.h"
#include "gen/scene.h"
#include "gen/specialize.h"
#include "model/error.h"

namespace brdfgen {
namespace {

std::string example(const std::string& name) { return std::string(BRDFGEN_SOURCE_DIR) + "/docs/examples/" + name; }

TEST(SceneFile, TheExamplesLoad) {
  const Scene sun = loadScene(example("sun-dielectrics.toml"));
  EXPECT_EQ(sun.presetName, "lecture");
  EXPECT_EQ(sun.count(LightType::directional), 1);
  EXPECT_EQ(sun.totalLights(), 1);
  ASSERT_TRUE(sun.material.metalness);
  EXPECT_EQ(*sun.material.metalness, 0.0);
  EXPECT_EQ(sun.material.roughness.min, 0.2);
  ASSERT_TRUE(sun.material.f0);
  EXPECT_TRUE(sun.lights[0].fixed);
  // Directions are normalized on load (and stored as 32-bit floats).
  const auto& d = sun.lights[0].direction;
  EXPECT_NEAR(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], 1.0, 1e-6);

  const Scene indoor = loadScene(example("indoor.toml"));
  EXPECT_EQ(indoor.count(LightType::point), 3);
  EXPECT_EQ(indoor.runtimeCount(LightType::point), 3);
  EXPECT_EQ(indoor.count(LightType::spot), 1);
  EXPECT_EQ(indoor.runtimeCount(LightType::spot), 0);
  EXPECT_FALSE(indoor.material.metalness);
  EXPECT_FALSE(indoor.material.f0);

  const Scene metals = loadScene(example("metals-product.toml"));
  ASSERT_TRUE(metals.material.metalness);
  EXPECT_EQ(*metals.material.metalness, 1.0);
  EXPECT_TRUE(metals.material.roughness.constant());
  EXPECT_EQ(metals.runtimeCount(LightType::spot) + metals.runtimeCount(LightType::directional), 0);
}

TEST(SceneFile, CanonicalLightOrderIsByTypeFixedFirst) {
  const Scene s = parseScene(R"(preset = "lecture"
[[lights]]
type = "spot"
count = 2
[[lights]]
type = "directional"
count = 1
[[lights]]
type = "spot"
position = [0, 1, 0]
direction = [0, -1, 0]
color = [1, 1, 1]
intensity = 1
range = 2
cos_inner = 0.9
cos_outer = 0.8
)",
                             "order.toml");
  const auto order = orderedLights(s);
  ASSERT_EQ(order.size(), 4u);
  EXPECT_EQ(order[0].type, LightType::directional);
  EXPECT_EQ(order[1].type, LightType::spot);
  EXPECT_TRUE(order[1].source->fixed);
  EXPECT_FALSE(order[2].source->fixed);
  EXPECT_EQ(order[3].instance, 1);
}

// ---- bad input: one case per kind, each located -----------------------------------------
struct Bad {
  const char* what;
  const char* text;
  const char* located;  // expected "file:line: field:" prefix after the file name
  const char* mentions;
};

const Bad kBad[] = {
    {"unknown top-level key", "preset = \"lecture\"\nshininess = 3\n[[lights]]\ntype = \"directional\"\n",
     ":2: shininess: unknown key", "keys are: description, preset"},
    {"unknown material key",
     "preset = \"lecture\"\n[material]\nmetalness = 0.0\nsheen = 0.5\n[[lights]]\ntype = \"point\"\n",
     ":4: material.sheen: unknown key", "metalness, roughness, f0, diffuse"},
    {"unknown light key", "preset = \"lecture\"\n[[lights]]\ntype = \"directional\"\nrange = 3.0\n",
     ":4: lights[0].range: unknown key for a directional light", "direction, color, intensity"},
    {"wrong type: metalness", "preset = \"lecture\"\n[material]\nmetalness = \"zero\"\n[[lights]]\ntype = \"point\"\n",
     ":3: material.metalness: expected a number in [0, 1] or \"varies\", got a string", ""},
    {"wrong type: intensity",
     "preset = \"lecture\"\n[[lights]]\ntype = \"directional\"\ndirection = [0, -1, 0]\ncolor = [1, 1, 1]\n"
     "intensity = \"bright\"\n",
     ":6: lights[0].intensity: expected a number, got a string", ""},
    {"wrong type: count", "preset = \"lecture\"\n[[lights]]\ntype = \"point\"\ncount = 2.5\n",
     ":4: lights[0].count: expected an integer, got a float", ""},
    {"wrong type: direction",
     "preset = \"lecture\"\n[[lights]]\ntype = \"directional\"\ndirection = [0, -1]\n"
     "color = [1, 1, 1]\nintensity = 1\n",
     ":4: lights[0].direction: expected an array of 3 numbers, got 2", ""},
    {"roughness min > max",
     "preset = \"lecture\"\n[material]\nroughness = { min = 0.8, max = 0.2 }\n[[lights]]\ntype = \"point\"\n",
     ":3: material.roughness: min 0.8 is greater than max 0.2", ""},
    {"roughness out of range", "preset = \"lecture\"\n[material]\nroughness = 1.5\n[[lights]]\ntype = \"point\"\n",
     ":3: material.roughness: 1.5 is outside [0, 1]", ""},
    {"inner cone wider than outer",
     "preset = \"lecture\"\n[[lights]]\ntype = \"spot\"\nposition = [0, 2, 0]\ndirection = [0, -1, 0]\n"
     "color = [1, 1, 1]\nintensity = 5\nrange = 4\ncos_inner = 0.7\ncos_outer = 0.9\n",
     ":9: lights[0].cos_inner: the inner cone is wider than the outer cone", "cos_inner must be >= cos_outer"},
    {"negative intensity",
     "preset = \"lecture\"\n[[lights]]\ntype = \"point\"\nposition = [0, 2, 0]\ncolor = [1, 1, 1]\n"
     "intensity = -1.0\nrange = 4\n",
     ":6: lights[0].intensity: must be >= 0, got -1", ""},
    {"zero range",
     "preset = \"lecture\"\n[[lights]]\ntype = \"point\"\nposition = [0, 2, 0]\ncolor = [1, 1, 1]\n"
     "intensity = 1.0\nrange = 0\n",
     ":7: lights[0].range: must be > 0, got 0", ""},
    {"zero lights: none", "preset = \"lecture\"\n[material]\nmetalness = 0.0\n", ":1: lights: the scene has no lights",
     "[[lights]]"},
    {"zero lights: empty", "preset = \"lecture\"\nlights = []\n", ":2: lights: the scene has no lights", ""},
    {"zero lights: count 0", "preset = \"lecture\"\n[[lights]]\ntype = \"point\"\ncount = 0\n",
     ":4: lights[0].count: 0 is outside [1, 64]", ""},
    {"partial parameters", "preset = \"lecture\"\n[[lights]]\ntype = \"point\"\nposition = [0, 1, 0]\n",
     ":4: lights[0].color: missing", "or none to pass it at run time"},
    {"unknown light type", "preset = \"lecture\"\n[[lights]]\ntype = \"area\"\n",
     ":3: lights[0].type: unknown light type 'area'", ""},
    {"no BRDF", "[[lights]]\ntype = \"point\"\n", ":1: preset: the scene names no BRDF", ""},
    {"unknown preset", "preset = \"unreal\"\n[[lights]]\ntype = \"point\"\n", ":1: preset: unknown preset 'unreal'",
     "presets are:"},
    {"invalid variant", "variant = \"ndf=ggx\"\n[[lights]]\ntype = \"point\"\n", ":1: variant: variant key lacks axis",
     ""},
    {"bad language", "preset = \"lecture\"\nlang = \"wgsl\"\n[[lights]]\ntype = \"point\"\n",
     ":2: lang: unknown language 'wgsl'", ""},
    {"TOML syntax", "preset = \"lecture\"\n[material\nmetalness = 0\n", ":2: syntax:", ""},
    {"zero direction",
     "preset = \"lecture\"\n[[lights]]\ntype = \"directional\"\ndirection = [0, 0, 0]\n"
     "color = [1, 1, 1]\nintensity = 1\n",
     ":4: lights[0].direction: must not be the zero vector", ""},
};

TEST(SceneFile, BadInputIsLocated) {
  for (const Bad& b : kBad) {
    try {
      parseScene(b.text, "bad.toml");
      ADD_FAILURE() << b.what << ": accepted";
    } catch (const UserError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(std::string("bad.toml") + b.located, 0), 0u) << b.what << ": " << msg;
      EXPECT_NE(msg.find(b.mentions), std::string::npos) << b.what << ": " << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << b.what << ": " << msg;
    }
  }
}

TEST(SceneFile, AMissingFileIsAUserError) { EXPECT_THROW(loadScene("/nonexistent/scene.toml"), UserError); }

// ---- the CLI -----------------------------------------------------------------------------
class SceneCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("brdfgen-scene-" + std::to_string(::getpid()) + "-" +
                                                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  int files() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++n;
    return n;
  }
  std::filesystem::path dir_;
};

TEST_F(SceneCli, EveryBadSceneExitsTwoWithOneLocatedLineAndWritesNothing) {
  for (const Bad& b : kBad) {
    const std::string scene = write("bad.toml", b.text);
    const auto r = testing::runCli("emit --scene " + scene + " -o " + (dir_ / "out.glsl").string() + " --manifest " +
                                   (dir_ / "out.json").string());
    EXPECT_EQ(r.status, 2) << b.what << "\n" << r.err;
    EXPECT_EQ(testing::lineCount(r.err), 1) << b.what << "\n" << r.err;
    EXPECT_NE(r.err.find(scene + b.located), std::string::npos) << b.what << "\n" << r.err;
    EXPECT_EQ(files(), 1) << b.what << ": something was written";
  }
}

TEST_F(SceneCli, EmitsTheIncludeAndTheManifest) {
  const std::string out = (dir_ / "sun.glsl").string(), manifest = (dir_ / "sun.json").string();
  const auto r = testing::runCli("emit --scene " + example("sun-dielectrics.toml") +
                                 " --lang hlsl --precision fp16 -o " + out + " --manifest " + manifest);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string inc = testing::slurp(out);
  EXPECT_NE(inc.find("half3 brdf_shade("), std::string::npos);
  EXPECT_NE(inc.find("--scene " + example("sun-dielectrics.toml")), std::string::npos);
  const auto j = nlohmann::json::parse(testing::slurp(manifest));
  EXPECT_EQ(j["lang"], "hlsl");
  EXPECT_EQ(j["precision"], "fp16");
  EXPECT_TRUE(j["specialized"].get<bool>());
  EXPECT_EQ(j["output"], out);
  ASSERT_FALSE(j["removed"].empty());
  bool noPoint = false;
  for (const auto& e : j["removed"]) {
    EXPECT_FALSE(e["part"].get<std::string>().empty());
    EXPECT_FALSE(e["reason"].get<std::string>().empty());
    EXPECT_FALSE(e["field"].get<std::string>().empty());
    noPoint = noPoint || e["reason"] == "the scene has no point or spot lights";
  }
  EXPECT_TRUE(noPoint);
  EXPECT_EQ(files(), 2);  // no temporaries left
}

TEST_F(SceneCli, ManifestIntoAMissingDirectoryWritesNothing) {
  const std::string out = (dir_ / "sun.glsl").string();
  const auto r = testing::runCli("emit --scene " + example("sun-dielectrics.toml") + " -o " + out + " --manifest " +
                                 (dir_ / "no-such-dir" / "m.json").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(testing::lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_EQ(files(), 0);
}

TEST_F(SceneCli, SceneAndPresetTogetherIsAnError) {
  const auto r = testing::runCli("emit --scene " + example("indoor.toml") + " --preset lecture");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("drop --preset"), std::string::npos) << r.err;
  const auto m = testing::runCli("emit --preset lecture --manifest " + (dir_ / "m.json").string());
  EXPECT_EQ(m.status, 2) << m.err;
  EXPECT_NE(m.err.find("--scene"), std::string::npos) << m.err;
  EXPECT_EQ(files(), 0);
}

}  // namespace
}  // namespace brdfgen
