// The specializer's passes one at a time, text in and text out, no device (gen/specialize/):
// expr (parse and print), evaluator (folding and clamp removal over a domain), the material
// rules and the light rules; and the generator's small pieces with tests of their own: the
// template sections (gen/sections.cpp) and the float-literal spelling (model/syntax.cpp,
// gen/emitter.cpp).
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "gen/emitter.h"
#include "gen/scene.h"
#include "gen/sections.h"
#include "gen/specialize/evaluator.h"
#include "gen/specialize/expr.h"
#include "gen/specialize/lights.h"
#include "gen/specialize/material.h"
#include "model/error.h"
#include "model/presets.h"
#include "model/syntax.h"
#include "model/terms.h"

namespace brdfgen {
namespace {

using namespace specializer;
using ref::Format;

// ---- expr ------------------------------------------------------------------------------
TEST(SpecializeRules, EveryTermsDefRowParsesAndPrintsBackUnchanged) {
  int rows = 0;
  for (const TermRow& row : termRows()) {
    if (!row.computes) continue;
    const auto tree = parseExpr(row.expression);
    ASSERT_TRUE(tree) << "line " << row.id << ": " << row.expression;
    EXPECT_EQ(print(*tree), row.expression) << "line " << row.id;
    ++rows;
  }
  EXPECT_GT(rows, 40);
}

TEST(SpecializeRules, PrintKeepsOrderAndAssociation) {
  for (const char* text : {"a - (b - c)", "a / (b * c)", "(a + b) * c", "-(a + b)", "a * b / c", "max(a, -b) + 1e-4",
                           "f(a, g(b, c), 2.0)"}) {
    const auto tree = parseExpr(text);
    ASSERT_TRUE(tree) << text;
    EXPECT_EQ(print(*tree), text);
  }
  EXPECT_EQ(print(*parseExpr("((a) - b) - c")), "a - b - c");  // redundant parentheses go, order stays
  for (const char* bad : {"a +", "f(a,", "(a", "a b", "1 $ 2", ""}) EXPECT_FALSE(parseExpr(bad)) << bad;
}

TEST(SpecializeRules, SubstituteReplacesEveryUseOfAName) {
  auto tree = *parseExpr("max(roughness, param) * roughness");
  EXPECT_TRUE(substitute(tree, "roughness", numberExpr(0.5, Format::fp32)));
  EXPECT_EQ(print(tree), "max(0.5, param) * 0.5");
  EXPECT_FALSE(substitute(tree, "metalness", numberExpr(1.0, Format::fp32)));
}

TEST(SpecializeRules, LiteralsAreTheShortestDecimalThatReadsBack) {
  EXPECT_EQ(literal(inputValue(0.04, Format::fp32), Format::fp32), "0.04");
  EXPECT_EQ(literal(inputValue(0.04, Format::fp16), Format::fp16), "0.04");
  EXPECT_EQ(literal(10.0, Format::fp32), "10.0");  // not 1e+01
  EXPECT_EQ(literal(0.5, Format::fp16), "0.5");
  // 0.1 in fp16 is 0.0999755859375: "0.1" reads back to it, through a double or a float
  EXPECT_EQ(literal(inputValue(0.1, Format::fp16), Format::fp16), "0.1");
}

// ---- evaluator -----------------------------------------------------------------------------
template <Format F>
std::string fold(const std::string& text, double rLo, double rHi, std::vector<ClampDrop>* dropsOut = nullptr) {
  std::map<std::string, Val<F>> env;
  Val<F> r;
  r.iv = Interval<F>::exact(ref::roundDown(rLo, F), ref::roundUp(rHi, F));
  env["roughness"] = r;
  std::vector<ClampDrop> drops;
  auto tree = *parseExpr(text);
  Evaluator<F>(env, drops).eval(tree);
  if (dropsOut) *dropsOut = drops;
  return print(tree);
}

TEST(SpecializeRules, AClampGoesOnlyWhereTheIntervalKeepsItsOperandInside) {
  std::vector<ClampDrop> drops;
  EXPECT_EQ(fold<Format::fp32>("max(roughness, 0.045)", 0.5, 1.0, &drops), "roughness");
  ASSERT_EQ(drops.size(), 1u);
  EXPECT_EQ(drops[0].clamp, "max(roughness, 0.045)");
  EXPECT_EQ(fold<Format::fp32>("max(roughness, 0.045)", 0.0, 1.0), "max(roughness, 0.045)");  // acts at 0
  EXPECT_EQ(fold<Format::fp32>("max(roughness * roughness, 1e-7)", 0.1, 1.0), "roughness * roughness");
  // fp16: alpha^2 reaches 0 (and the device may flush it), so the clamp acts.
  EXPECT_EQ(fold<Format::fp16>("max(roughness * roughness, 1e-7)", 0.0, 1.0), "max(roughness * roughness, 1e-7)");
  EXPECT_EQ(fold<Format::fp32>("saturate(roughness)", 0.25, 0.75), "roughness");
  EXPECT_EQ(fold<Format::fp32>("saturate(roughness)", 0.0, 0.75), "saturate(roughness)");  // 0 is a bound
  EXPECT_EQ(fold<Format::fp32>("min(roughness, 1.0)", 0.0, 0.5), "roughness");
  // Unknown names and term functions are not evaluated, and nothing is taken out.
  EXPECT_EQ(fold<Format::fp32>("max(dot(n, v), 1e-4)", 0.5, 1.0), "max(dot(n, v), 1e-4)");
}

// ---- the material rules ------------------------------------------------------------------
Scene sceneOf(const std::string& body) {
  return parseScene("preset = \"filament\"\n" + body + "\n[[lights]]\ntype = \"directional\"\n", "rules.toml");
}

struct Folded {
  Specialization spec;
  std::vector<Removal> removed;
  std::vector<std::string> ignored;
};
Folded foldScene(const Scene& scene, Precision p = Precision::fp32) {
  Folded f;
  const VariantKey key = resolvedFor(scene.key, p);
  const TermPlan plan = planFor(key);
  if (p == Precision::fp16)
    foldMaterial<Format::fp16>(scene, key, plan, f.spec, f.removed, f.ignored);
  else
    foldMaterial<Format::fp32>(scene, key, plan, f.spec, f.removed, f.ignored);
  return f;
}

TEST(SpecializeRules, MetalnessZeroTakesTheFactorOutOfTheSplitTemplate) {
  const Folded f = foldScene(sceneOf("[material]\nmetalness = 0.0"));
  ASSERT_EQ(f.spec.templates.size(), 1u);
  const auto& [path, text] = *f.spec.templates.begin();
  EXPECT_EQ(text.find("(1.0 - metalness)"), std::string::npos) << path << ":\n" << text;
  ASSERT_FALSE(f.removed.empty());
  EXPECT_EQ(f.removed[0].field, "material.metalness");
  EXPECT_EQ(f.removed[0].line, 3);
}

TEST(SpecializeRules, MetalnessOneOrNoDiffuseDropsTheLobe) {
  for (const char* body : {"[material]\nmetalness = 1.0", "[material]\ndiffuse = false"}) {
    const Folded f = foldScene(sceneOf(body));
    EXPECT_TRUE(f.spec.dropped[static_cast<size_t>(Slot::Fd)]) << body;
    EXPECT_TRUE(f.spec.dropped[static_cast<size_t>(Slot::diffuse)]) << body;
  }
  const Folded half = foldScene(sceneOf("[material]\nmetalness = 0.5"));
  EXPECT_FALSE(half.spec.dropped[static_cast<size_t>(Slot::diffuse)]);
}

TEST(SpecializeRules, FilamentsRoughnessClampGoesAboveItsBoundAndStaysBelow) {
  // filament: r = max(roughness, 0.045)
  const Folded above = foldScene(sceneOf("[material]\nroughness = { min = 0.3, max = 1.0 }"));
  EXPECT_EQ(above.spec.expressions[static_cast<size_t>(Slot::r)], "roughness");
  const Folded below = foldScene(sceneOf("[material]\nroughness = { min = 0.0, max = 1.0 }"));
  EXPECT_FALSE(below.spec.expressions[static_cast<size_t>(Slot::r)]);
  // A constant roughness folds r, alpha and a2 to literals.
  const Folded fixed = foldScene(sceneOf("[material]\nroughness = 0.5"));
  EXPECT_EQ(fixed.spec.expressions[static_cast<size_t>(Slot::alpha)], "0.25");
}

// ---- the light rules ------------------------------------------------------------------------
TEST(SpecializeRules, OnlyTheLightTypesTheSceneHasAreEmitted) {
  const Scene scene = parseScene("preset = \"lecture\"\n[[lights]]\ntype = \"point\"\ncount = 2\n", "lights.toml");
  std::vector<Removal> removed;
  const Tail tail = buildShade(scene, Syntax(Language::glsl, Precision::fp32), true, removed);
  EXPECT_EQ(tail.text.find("brdf_Light_Directional"), std::string::npos);
  EXPECT_EQ(tail.text.find("brdf_Light_Spot"), std::string::npos);
  EXPECT_NE(tail.text.find("brdf_Light_Point"), std::string::npos);
  EXPECT_NE(tail.shade.signature.find("brdf_Light pointLights[2]"), std::string::npos) << tail.shade.signature;
  std::vector<Removal> none;
  const Tail generic = buildShade(scene, Syntax(Language::glsl, Precision::fp32), false, none);
  EXPECT_TRUE(none.empty());
  EXPECT_NE(generic.text.find("brdf_Light_Spot"), std::string::npos);
  EXPECT_TRUE(generic.shade.generic);
}

// ---- template sections --------------------------------------------------------------------
std::string expand(const std::string& text, const std::map<std::string, bool>& flags,
                   const std::map<std::string, std::string>& values = {}) {
  return expandSections(
      text, [&](std::string_view n) { return flags.at(std::string(n)); },
      [&](std::string_view n) { return values.at(std::string(n)); },
      [](std::string_view expanded, std::string_view) { return std::string(expanded); });
}

TEST(GeneratorUnits, SectionsKeepWholeLinesAndNest) {
  const std::string t = "a\n{{#x}}\nx on\n{{#y}}\nx and y\n{{/y}}\n{{/x}}\n{{^x}}\nx off\n{{/x}}\nv = {{v}};\n";
  EXPECT_EQ(expand(t, {{"x", true}, {"y", true}}, {{"v", "1"}}), "a\nx on\nx and y\nv = 1;\n");
  EXPECT_EQ(expand(t, {{"x", true}, {"y", false}}, {{"v", "2"}}), "a\nx on\nv = 2;\n");
  EXPECT_EQ(expand(t, {{"x", false}, {"y", true}}, {{"v", "3"}}), "a\nx off\nv = 3;\n");
}

TEST(GeneratorUnits, AnUnclosedSectionIsAnError) {
  EXPECT_ANY_THROW(expand("{{#x}}\nbody\n", {{"x", true}}));
  EXPECT_ANY_THROW(expand("{{#x}}\nbody\n{{/y}}\n", {{"x", true}, {"y", true}}));
}

// ---- float literals ---------------------------------------------------------------------------
TEST(GeneratorUnits, FloatLiteralsCarryThePrecisionSuffixOfTheTarget) {
  EXPECT_EQ(Syntax(Language::glsl, Precision::fp32).floatLiteral("1.0"), "1.0");
  EXPECT_EQ(Syntax(Language::glsl, Precision::fp16).floatLiteral("1.0"), "1.0hf");
  EXPECT_EQ(Syntax(Language::hlsl, Precision::fp32).floatLiteral("1e-4"), "1e-4");
  EXPECT_EQ(Syntax(Language::hlsl, Precision::fp16).floatLiteral("1e-4"), "1e-4h");
  // Integers are not floats: no suffix; identifiers with digits are words, not numbers.
  EXPECT_EQ(spell("max(x, 1.0) + real3(0.5, 2, 1e-7) * exp2(y)", Syntax(Language::glsl, Precision::fp16)),
            "max(x, 1.0hf) + f16vec3(0.5hf, 2, 1e-7hf) * exp2(y)");
  EXPECT_EQ(spell("max(x, 1.0)", Syntax(Language::hlsl, Precision::fp16)), "brdf_max(x, 1.0h)");
}

TEST(GeneratorUnits, NeutralFloatLiteralsReadBackExactly) {
  for (double v : {0.1, 0.045, 1e-7, 3.14159265358979, 65504.0, 1.0 / 3.0}) {
    const std::string s = floatLiteralNeutral(v);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
    EXPECT_NE(s.find_first_of(".e"), std::string::npos) << s << " must read as a float";
  }
}

}  // namespace
}  // namespace brdfgen
