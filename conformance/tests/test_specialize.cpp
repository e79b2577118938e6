// Specializing to a scene (gen/specialize.h), proved on the example scenes in both languages
// and precisions: the specialized include leaves out what the scene never uses, its kernel
// costs fewer SPIR-V instructions (after spirv-opt -O), and on lavapipe it gives the results
// of the unspecialized include on vectors from the scene's domain (bit for bit in fp32 where
// every removal is exact, else within the interval model).
#include <gtest/gtest.h>

#include "conformance/tests/device_test.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "conformance/backends/select.h"
#include "conformance/kernel/scene_kernel.h"
#include "gen/compiler.h"
#include "gen/emitter.h"
#include "gen/scene.h"
#include "gen/specialize.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

const char* kExamples[] = {"sun-dielectrics.toml", "indoor.toml", "metals-product.toml"};

Scene example(const std::string& name) { return loadScene(std::string(BRDFGEN_SOURCE_DIR) + "/docs/examples/" + name); }

struct Target {
  Language lang;
  Precision precision;
  std::string str() const { return std::string(name(lang)) + " " + std::string(name(precision)); }
};
const Target kTargets[] = {{Language::glsl, Precision::fp32},
                           {Language::glsl, Precision::fp16},
                           {Language::hlsl, Precision::fp32},
                           {Language::hlsl, Precision::fp16}};

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

// The include without its comments (the header names what was left out).
std::string code(const std::string& text) {
  std::string out;
  for (size_t at = 0; at < text.size();) {
    size_t end = text.find('\n', at);
    end = end == std::string::npos ? text.size() : end + 1;
    std::string line = text.substr(at, end - at);
    if (size_t c = line.find("//"); c != std::string::npos) line = line.substr(0, c) + "\n";
    out += line;
    at = end;
  }
  return out;
}

// The factor (1.0 - metalness) as any target spells it (1.0, 1.0hf, 1.0h).
bool hasMetalnessFactor(const std::string& text) {
  return std::regex_search(code(text), std::regex(R"(\(1\.0h?f? - metalness\))"));
}

bool removedFor(const SceneInclude& inc, const std::string& reasonPart) {
  for (const auto& r : inc.removed)
    if (has(r.reason, reasonPart) || has(r.part, reasonPart)) return true;
  return false;
}

TEST(Specialize, WithoutASceneTheIncludeIsTheVariantsOwn) {
  // EmitOptions without a Specialization: the text golden files pin, untouched by scenes.
  for (const Target& t : kTargets) {
    EmitOptions plain{t.lang, t.precision, "lecture"};
    const std::string text = emitInclude(presetKey("lecture"), plain).text;
    EXPECT_FALSE(has(text, "brdf_shade")) << t.str();
    EXPECT_FALSE(has(text, "scene")) << t.str();
    EXPECT_TRUE(has(text, "// Entry point: brdf_direct(")) << t.str();
  }
}

TEST(Specialize, SunDielectricsLeavesOutPointSpotAndTheMetalnessFactor) {
  const Scene scene = example("sun-dielectrics.toml");
  for (const Target& t : kTargets) {
    const auto inc = emitScene(scene, t.lang, t.precision, true);
    const std::string text = code(inc.emitted.text);
    EXPECT_FALSE(has(text, "Light_Point")) << t.str();
    EXPECT_FALSE(has(text, "Light_Spot")) << t.str();
    EXPECT_FALSE(has(text, "Falloff_")) << t.str();
    EXPECT_TRUE(has(text, "brdf_Light_Directional(")) << t.str();
    EXPECT_FALSE(hasMetalnessFactor(text)) << t.str();
    EXPECT_FALSE(has(text, "struct brdf_Light")) << t.str() << ": the sun is fixed, brdf_shade takes no lights";
    EXPECT_TRUE(has(text, "a2 = alpha * alpha;")) << t.str() << ": roughness >= 0.2 never reaches the a2 clamp";
    EXPECT_TRUE(has(text, "0.04")) << t.str() << ": f0 folded";
    EXPECT_TRUE(removedFor(inc, "the scene has no point or spot lights")) << t.str();
    EXPECT_TRUE(removedFor(inc, "material.metalness = 0")) << t.str();
    EXPECT_TRUE(removedFor(inc, "never acts")) << t.str();
    EXPECT_TRUE(has(inc.emitted.text, "//   - point lights: lights/Light_Point.tmpl"))
        << t.str() << ": listed in the header";
  }
}

TEST(Specialize, IndoorLeavesOutDirectionalAndTheTypeSortedArray) {
  const Scene scene = example("indoor.toml");
  for (const Target& t : kTargets) {
    const auto inc = emitScene(scene, t.lang, t.precision, true);
    const std::string text = code(inc.emitted.text);
    EXPECT_FALSE(has(text, "Light_Directional")) << t.str();
    EXPECT_TRUE(has(text, "brdf_Light_Point(")) << t.str();
    EXPECT_TRUE(has(text, "brdf_Light_Spot(")) << t.str();
    EXPECT_TRUE(has(text, "brdf_Light pointLights[3]")) << t.str();
    EXPECT_FALSE(has(text, "BRDF_MAX_LIGHTS")) << t.str();
    EXPECT_FALSE(has(text, "spotLights")) << t.str() << ": the spot is fixed";
    EXPECT_TRUE(hasMetalnessFactor(text)) << t.str() << ": metalness varies";
    EXPECT_FALSE(inc.shade.generic);
    EXPECT_EQ(inc.shade.arrays[static_cast<size_t>(LightType::point)], 3);
  }
}

TEST(Specialize, MetalsProductHasNoDiffuseAndFoldsRoughness) {
  const Scene scene = example("metals-product.toml");
  for (const Target& t : kTargets) {
    const auto inc = emitScene(scene, t.lang, t.precision, true);
    const std::string text = code(inc.emitted.text);
    EXPECT_FALSE(has(text, "Fd_LambertLecture")) << t.str();
    EXPECT_FALSE(has(text, "DiffuseEnergyConserve")) << t.str();
    EXPECT_TRUE(has(text, "    return spec;\n")) << t.str();
    EXPECT_TRUE(has(text, " r = 0.35")) << t.str();
    EXPECT_FALSE(has(text, "struct brdf_Light")) << t.str();
    EXPECT_TRUE(removedFor(inc, "material.metalness = 1")) << t.str();
    EXPECT_TRUE(removedFor(inc, "material.roughness = 0.35")) << t.str();
  }
}

TEST(Specialize, TheUnspecializedSceneIncludeHasEveryLightType) {
  const Scene scene = example("sun-dielectrics.toml");
  for (const Target& t : kTargets) {
    const auto inc = emitScene(scene, t.lang, t.precision, false);
    const std::string text = code(inc.emitted.text);
    for (const char* f :
         {"brdf_Light_Directional(", "brdf_Light_Point(", "brdf_Light_Spot(", "struct brdf_Light", "BRDF_MAX_LIGHTS"})
      EXPECT_TRUE(has(text, f)) << t.str() << ": " << f;
    EXPECT_TRUE(hasMetalnessFactor(text)) << t.str();
    EXPECT_TRUE(inc.removed.empty());
    EXPECT_TRUE(inc.shade.generic);
  }
}

TEST(Specialize, TheManifestListsWhatWasLeftOutAndWhy) {
  for (const char* file : kExamples) {
    const Scene scene = example(file);
    const auto inc = emitScene(scene, Language::glsl, Precision::fp32, true);
    const auto j = nlohmann::json::parse(manifestJson(scene, inc, "out.glsl"));
    ASSERT_EQ(j["removed"].size(), inc.removed.size()) << file;
    EXPECT_GE(inc.removed.size(), 3u) << file;
    for (size_t i = 0; i < inc.removed.size(); ++i) {
      EXPECT_EQ(j["removed"][i]["part"], inc.removed[i].part);
      EXPECT_EQ(j["removed"][i]["reason"], inc.removed[i].reason);
      EXPECT_EQ(j["removed"][i]["exact"], inc.removed[i].exact);
      // Every removal is in the header comment too.
      EXPECT_TRUE(has(inc.emitted.text, "//   - " + inc.removed[i].part + ": " + inc.removed[i].reason)) << file;
    }
    EXPECT_EQ(j["scene"], scene.path);
    EXPECT_EQ(j["entry_point"], inc.shade.signature);
    EXPECT_FALSE(j["templates"].empty());
  }
}

TEST(Specialize, IsDeterministic) {
  for (const char* file : kExamples) {
    const Scene scene = example(file);
    EXPECT_EQ(emitScene(scene, Language::hlsl, Precision::fp16, true).emitted.text,
              emitScene(scene, Language::hlsl, Precision::fp16, true).emitted.text);
  }
}

std::string sceneWith(const std::string& brdf, const std::string& material) {
  return brdf + "\n[material]\n" + material +
         "\n[[lights]]\ntype = \"point\"\ncount = 2\n[[lights]]\ntype = \"directional\"\n";
}
const std::string kLecture = "preset = \"lecture\"";
std::string variant(const std::string& clamp, const std::string& split,
                    const std::string& diffuse = "lambert-lecture") {
  return "variant = \"ndf=ggx,remap=squared,clamp=" + clamp +
         ",g=schlick-ggx-direct,denom=max-ndotv-ndotl,ndotv=saturate,fresnel=schlick,f90=one,diffuse=" + diffuse +
         ",split=" + split + "\"";
}

bool clampDropped(const std::string& brdf, double min, Precision p) {
  const Scene s = parseScene(sceneWith(brdf, "roughness = { min = " + formatNumber(min) + ", max = 1.0 }"), "c.toml");
  return removedFor(emitScene(s, Language::glsl, p, true), "never acts");
}

TEST(Specialize, AClampGoesOnlyWhereTheIntervalModelProvesItIdle) {
  // The lecture's a2 = max(alpha * alpha, 1e-7): r^4 >= 1e-7 from r = 0.0178 in fp32; in fp16
  // alpha * alpha may flush to 0 below the smallest normal (6.1e-5), so only from r = 0.089.
  EXPECT_FALSE(clampDropped(kLecture, 0.0177, Precision::fp32));
  EXPECT_TRUE(clampDropped(kLecture, 0.0178, Precision::fp32));
  EXPECT_FALSE(clampDropped(kLecture, 0.0885, Precision::fp16));
  EXPECT_TRUE(clampDropped(kLecture, 0.089, Precision::fp16));
  EXPECT_FALSE(clampDropped(kLecture, 0.0, Precision::fp32));  // the default range [0, 1]
  // clamp=perceptual:0.045, r = max(roughness, 0.045): a minimum of exactly 0.045 may round
  // below the bound; just above it may not.
  EXPECT_FALSE(clampDropped(variant("perceptual", "lecture"), 0.045, Precision::fp32));
  EXPECT_TRUE(clampDropped(variant("perceptual", "lecture"), 0.0451, Precision::fp32));
  EXPECT_TRUE(clampDropped(variant("perceptual", "lecture"), 0.0451, Precision::fp16));
}

TEST(Specialize, MetalnessFoldsInEverySplitThatScalesByOneMinusMetalness) {
  for (const char* split : {"lecture", "gltf", "metalness"}) {
    const Scene zero = parseScene(sceneWith(variant("lecture", split), "metalness = 0.0"), "m0.toml");
    const Scene one = parseScene(sceneWith(variant("lecture", split), "metalness = 1"), "m1.toml");
    for (const Target& t : kTargets) {
      const auto z = emitScene(zero, t.lang, t.precision, true);
      EXPECT_FALSE(hasMetalnessFactor(z.emitted.text)) << split << " " << t.str();
      EXPECT_TRUE(removedFor(z, "material.metalness = 0")) << split;
      EXPECT_TRUE(z.exact()) << split;
      const auto o = emitScene(one, t.lang, t.precision, true);
      EXPECT_TRUE(has(code(o.emitted.text), "    return spec;\n")) << split << " " << t.str();
      EXPECT_FALSE(has(code(o.emitted.text), "Fd_LambertLecture")) << split << " " << t.str();
      EXPECT_TRUE(o.exact()) << split;
    }
  }
}

TEST(Specialize, DiffuseOffDropsTheLobeAndOtherMetalnessIsALiteral) {
  const Scene off = parseScene(sceneWith(kLecture, "diffuse = false"), "d.toml");
  const auto d = emitScene(off, Language::hlsl, Precision::fp32, true);
  EXPECT_TRUE(removedFor(d, "material.diffuse = false"));
  EXPECT_TRUE(has(code(d.emitted.text), "    return spec;\n"));
  const Scene half = parseScene(sceneWith(kLecture, "metalness = 0.5"), "h.toml");
  const auto h = emitScene(half, Language::glsl, Precision::fp32, true);
  EXPECT_TRUE(has(code(h.emitted.text), "brdf_DiffuseEnergyConserve(Fd, F, 0.5)"));
  EXPECT_TRUE(removedFor(h, "input metalness"));
  EXPECT_FALSE(h.exact());
}

TEST(Specialize, EveryGlobalIdentifierIsPrefixed) {
  for (const char* file : kExamples)
    for (bool specialize : {false, true})
      for (const Target& t : kTargets) {
        const std::string inc = emitScene(example(file), t.lang, t.precision, specialize).emitted.text;
        const std::regex global(R"(^(?:static )?(?:const )?(?:struct )?\w+ (\w+)\s*(?:\(|=|$))");
        const std::regex macro(R"(^#(?:define|ifndef) (\w+))");
        std::istringstream lines(inc);
        for (std::string line; std::getline(lines, line);) {
          std::smatch m;
          if (std::regex_search(line, m, global) || std::regex_search(line, m, macro)) {
            const std::string id = m[1];
            EXPECT_TRUE(id.rfind("brdf_", 0) == 0 || id.rfind("BRDF_", 0) == 0) << id << " in " << line;
          }
        }
      }
}

// The engine side of docs/scenes.md: the lights in a uniform buffer, brdf_shade in a
// fragment shader.
TEST(Specialize, TheDocumentedInterfaceCompilesInAFragmentShader) {
  const Scene scene = example("indoor.toml");
  for (Precision p : {Precision::fp32, Precision::fp16}) {
    CompileRequest glsl;
    glsl.lang = Language::glsl;
    glsl.stage = Stage::fragment;
    glsl.label = "indoor.frag";
    glsl.includes["brdf.glsl"] = emitScene(scene, Language::glsl, p, true).emitted.text;
    const std::string r = p == Precision::fp16 ? "float16_t" : "float", r3 = p == Precision::fp16 ? "f16vec3" : "vec3";
    glsl.source =
        "#version 450\n#extension GL_GOOGLE_include_directive : require\n#include \"brdf.glsl\"\n"
        "layout(std140, binding = 0) uniform Lights { brdf_Light pointLights[3]; } lights;\n"
        "layout(location = 0) in vec3 N; layout(location = 1) in vec3 V; layout(location = 2) in vec3 P;\n"
        "layout(location = 0) out vec4 color;\n"
        "void main() { color = vec4(vec3(brdf_shade(" +
        r3 + "(normalize(N)), " + r3 + "(normalize(V)), P, " + r3 + "(0.5), " + r + "(0.5), " + r + "(0.0), " + r3 +
        "(0.04), lights.pointLights)), 1.0); }\n";
    EXPECT_NO_THROW(compile(glsl)) << name(p);
    CompileRequest hlsl;
    hlsl.lang = Language::hlsl;
    hlsl.stage = Stage::fragment;
    hlsl.label = "indoor.hlsl";
    hlsl.includes["brdf.hlsl"] = emitScene(scene, Language::hlsl, p, true).emitted.text;
    const std::string h = p == Precision::fp16 ? "half" : "float";
    hlsl.source =
        "#include \"brdf.hlsl\"\ncbuffer Lights : register(b0) { brdf_Light pointLights[3]; };\n"
        "float4 main(float3 N : NORMAL, float3 V : TEXCOORD0, float3 P : TEXCOORD1) : SV_Target {\n"
        "  return float4((float3)brdf_shade((" +
        h + "3)normalize(N), (" + h + "3)normalize(V), P, (" + h + "3)0.5, (" + h + ")0.5, (" + h + ")0.0, (" + h +
        "3)0.04, pointLights), 1.0);\n}\n";
    EXPECT_NO_THROW(compile(hlsl)) << name(p);
  }
}

// Compiles and validates every example in every target, and compares the static cost.
TEST(Specialize, FewerInstructionsInEveryTarget) {
  for (const char* file : kExamples) {
    const Scene scene = example(file);
    for (const Target& t : kTargets) {
      const auto generic = conformance::sceneKernelCost(scene, emitScene(scene, t.lang, t.precision, false));
      const auto special = conformance::sceneKernelCost(scene, emitScene(scene, t.lang, t.precision, true));
      std::printf(
          "[ cost     ] %-22s %s  instructions %4d -> %4d  (arithmetic %3d -> %3d, transcendental %2d -> %2d, "
          "branch %2d -> %2d)\n",
          file, t.str().c_str(), generic.total, special.total, generic.arithmetic, special.arithmetic,
          generic.transcendental, special.transcendental, generic.branch, special.branch);
      EXPECT_LT(special.total, generic.total) << file << " " << t.str();
      EXPECT_LE(special.arithmetic, generic.arithmetic) << file << " " << t.str();
    }
  }
}

// ---- on lavapipe -----------------------------------------------------------------------------
class SpecializeOnDevice : public testing::VulkanDeviceTest {
 protected:
  bool runs(const Target& t) const { return t.precision == Precision::fp32 || backend_->device().shaderFloat16; }
};

TEST_F(SpecializeOnDevice, SameResultsOnTheScenesDomain) {
  constexpr uint64_t kRecords = 4096;
  for (const char* file : kExamples) {
    const Scene scene = example(file);
    for (const Target& t : kTargets) {
      if (!runs(t)) continue;
      const auto generic = emitScene(scene, t.lang, t.precision, false);
      const auto special = emitScene(scene, t.lang, t.precision, true);
      const auto records = conformance::sceneRecords(scene, t.precision, kRecords, 1);
      const auto a = conformance::runScene(*backend_, scene, generic, records);
      const auto b = conformance::runScene(*backend_, scene, special, records);
      const uint32_t S = conformance::sceneRecordFloats(scene);
      uint64_t identical = 0, genericFail = 0, specialFail = 0, warn = 0, nonFinite = 0;
      double maxRel = 0;
      for (uint64_t i = 0; i < kRecords; ++i) {
        bool same = true;
        for (int c = 0; c < 3; ++c) {
          const float x = a[i * 3 + c], y = b[i * 3 + c];
          same = same && (x == y || (std::isnan(x) && std::isnan(y)));
          nonFinite += !std::isfinite(y);
        }
        identical += same;
        const auto jg = conformance::judgeScene(scene, generic.key, t.precision, &records[i * S], &a[i * 3]);
        const auto js = conformance::judgeScene(scene, special.key, t.precision, &records[i * S], &b[i * 3]);
        genericFail += jg.verdict == conformance::Verdict::fail;
        specialFail += js.verdict == conformance::Verdict::fail;
        warn += js.verdict == conformance::Verdict::warn;
        if (std::isfinite(js.relError)) maxRel = std::max(maxRel, js.relError);
        if (js.verdict == conformance::Verdict::fail && specialFail <= 3)
          ADD_FAILURE() << file << " " << t.str() << " record " << i << ": specialized " << b[i * 3] << " "
                        << b[i * 3 + 1] << " " << b[i * 3 + 2] << ", model " << js.reference[0] << " in [" << js.lo[0]
                        << ", " << js.hi[0] << "]";
      }
      std::printf(
          "[ agree    ] %-22s %s  %llu/%llu bit-identical, specialized: %llu warn, %llu fail, max rel error "
          "%.3g; unspecialized: %llu fail%s\n",
          file, t.str().c_str(), (unsigned long long)identical, (unsigned long long)kRecords, (unsigned long long)warn,
          (unsigned long long)specialFail, maxRel, (unsigned long long)genericFail,
          special.exact() ? " (every removal exact)" : "");
      EXPECT_EQ(specialFail, 0u) << file << " " << t.str();
      EXPECT_EQ(genericFail, 0u) << file << " " << t.str();
      EXPECT_EQ(nonFinite, 0u) << file << " " << t.str();
      if (special.exact() && t.precision == Precision::fp32) {
        EXPECT_EQ(identical, kRecords) << file << " " << t.str() << ": every removal is exact";
      }
    }
  }
}

// An exact specialization (no folded constants) is bit for bit the unspecialized include.
TEST_F(SpecializeOnDevice, ExactRemovalsAreBitIdentical) {
  const Scene scene = parseScene(R"(preset = "lecture"
[material]
metalness = 0.0
roughness = { min = 0.25, max = 0.9 }
[[lights]]
type = "point"
count = 2
[[lights]]
type = "directional"
)",
                                 "exact.toml");
  for (Language lang : {Language::glsl, Language::hlsl}) {
    const auto generic = emitScene(scene, lang, Precision::fp32, false);
    const auto special = emitScene(scene, lang, Precision::fp32, true);
    ASSERT_TRUE(special.exact());
    ASSERT_FALSE(special.removed.empty());
    const auto records = conformance::sceneRecords(scene, Precision::fp32, 4096, 3);
    const auto a = conformance::runScene(*backend_, scene, generic, records);
    const auto b = conformance::runScene(*backend_, scene, special, records);
    size_t differ = 0;
    for (size_t i = 0; i < a.size(); ++i) differ += !(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])));
    EXPECT_EQ(differ, 0u) << name(lang);
  }
}

// Exactness across split terms and the diffuse drop: bit for bit on the device.
TEST_F(SpecializeOnDevice, ExactFoldsOfOtherSplitTermsAreBitIdentical) {
  const std::pair<std::string, std::string> cases[] = {
      {variant("lecture", "gltf"), "metalness = 0.0\nroughness = { min = 0.3, max = 1.0 }"},
      {variant("lecture", "metalness"), "metalness = 1.0"},
      {variant("perceptual", "lecture"), "diffuse = false\nroughness = { min = 0.05, max = 0.8 }"},
  };
  for (const auto& [brdf, material] : cases) {
    const Scene scene = parseScene(sceneWith(brdf, material), "exact.toml");
    const auto generic = emitScene(scene, Language::glsl, Precision::fp32, false);
    const auto special = emitScene(scene, Language::glsl, Precision::fp32, true);
    ASSERT_TRUE(special.exact()) << material;
    const auto records = conformance::sceneRecords(scene, Precision::fp32, 2048, 5);
    const auto a = conformance::runScene(*backend_, scene, generic, records);
    const auto b = conformance::runScene(*backend_, scene, special, records);
    size_t differ = 0;
    for (size_t i = 0; i < a.size(); ++i) differ += !(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])));
    EXPECT_EQ(differ, 0u) << brdf << " / " << material;
  }
}

// Run time side by side (Program::time, medians of alternating rounds). Reported, not
// asserted: a shared CPU device times noisily.
TEST_F(SpecializeOnDevice, RunTimeSideBySide) {
  for (const char* file : kExamples) {
    const Scene scene = example(file);
    for (const Target& t : kTargets) {
      if (!runs(t)) continue;
      const auto timing = conformance::timeScene(*backend_, scene, emitScene(scene, t.lang, t.precision, false),
                                                 emitScene(scene, t.lang, t.precision, true), 1 << 16, 5, 5);
      if (timing.generic.empty()) GTEST_SKIP() << "the device cannot time";
      std::printf("[ time     ] %-22s %s  65536 shading points: %8.1f us -> %8.1f us (x%.2f)\n", file, t.str().c_str(),
                  timing.genericMedian / 1e3, timing.specializedMedian / 1e3,
                  timing.genericMedian / timing.specializedMedian);
      EXPECT_GT(timing.specializedMedian, 0);
    }
  }
}

}  // namespace
}  // namespace brdfgen
