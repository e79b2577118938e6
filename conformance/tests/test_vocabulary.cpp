// The vocabulary table (model/vocabulary.def): the documentation lists exactly its words, each
// target's helpers are templates in dependency order, and the specializer folds every
// function of reals it holds. (That every scalar type defines every word is checked at
// compile time: model/vocabulary_check.h.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "gen/emitter.h"
#include "gen/specialize/evaluator.h"
#include "gen/template_store.h"
#include "model/syntax.h"
#include "model/vocabulary.h"

namespace brdfgen {
namespace {

// A row of docs/architecture.md's vocabulary table, as the table spells it.
std::string docRow(const VocabularyWord& w) {
  auto code = [](std::string_view s) { return s.empty() ? std::string() : "`" + std::string(s) + "`"; };
  std::string row = "| " + code(w.word) + " | " + std::string(name(w.kind)) + " | " +
                    (w.signature == "NONE" ? std::string() : code(w.signature)) + " |";
  for (std::string_view s : w.spelling) row += " " + code(s) + " |";
  row += " " + std::string(w.reason) + " |";
  return row;
}

TEST(VocabularyTable, DocsListEveryWord) {
  std::ifstream in(std::string(BRDFGEN_SOURCE_DIR) + "/docs/architecture.md");
  ASSERT_TRUE(in) << "docs/architecture.md";
  std::vector<std::string> documented;
  bool inSection = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) inSection = line == "## Template vocabulary";
    if (inSection && line.rfind("| `", 0) == 0) documented.push_back(line);
  }
  std::vector<std::string> expected;
  std::string table;
  for (const VocabularyWord& w : vocabulary()) {
    expected.push_back(docRow(w));
    table += expected.back() + "\n";
  }
  EXPECT_EQ(documented, expected) << "docs/architecture.md's \"Template vocabulary\" table should read, row for row "
                                     "(model/vocabulary.def):\n"
                                  << table;
}

TEST(VocabularyTable, WordsAreUniqueAndEveryFunctionHasASignature) {
  std::set<std::string_view> words;
  for (const VocabularyWord& w : vocabulary()) {
    EXPECT_TRUE(words.insert(w.word).second) << w.word << " has two rows";
    if (w.kind == WordKind::function || w.kind == WordKind::clamp) {
      EXPECT_NE(w.signature.find('('), w.signature.npos) << w.word;
    }
    for (size_t t = 0; t < w.spelling.size(); ++t) {
      // a brdf_ spelling that is no helper is the include's own global (brdf_PI)
      if (w.spelling[t].starts_with("brdf_") && !w.helperIn(t)) {
        EXPECT_EQ(w.kind, WordKind::constant) << w.word;
      }
    }
  }
  EXPECT_GE(words.size(), 22u);
}

// Every helper a target calls is a template; a helper calls only the helpers listed before it
// (the emitter's pull-in relies on it); every helper template is some target's.
TEST(VocabularyTable, HelpersAreTemplatesInDependencyOrder) {
  std::set<std::string> used;
  for (Language lang : {Language::glsl, Language::hlsl})
    for (Precision prec : {Precision::fp32, Precision::fp16}) {
      const Syntax syntax(lang, prec);
      const std::vector<std::string_view> helpers = syntax.helpers();
      for (size_t i = 0; i < helpers.size(); ++i) {
        const std::string path = "helpers/" + std::string(name(lang)) + "/" + std::string(helpers[i]) + ".tmpl";
        used.insert(path);
        std::string_view text;
        ASSERT_NO_THROW(text = helperText(lang, helpers[i])) << path;
        EXPECT_EQ(text, templateText(path));
        EXPECT_NE(text.find(" " + std::string(helpers[i]) + "("), text.npos) << path << " does not define it";
        for (size_t later = i + 1; later < helpers.size(); ++later)
          EXPECT_EQ(text.find(std::string(helpers[later]) + "("), text.npos)
              << path << " calls " << helpers[later] << ", listed after it in vocabulary.def";
      }
    }
  for (std::string_view n : templateNames()) {
    if (n.starts_with("helpers/")) {
      EXPECT_TRUE(used.count(std::string(n))) << n << " is no target's helper";
    }
  }
  EXPECT_EQ(used.size(), 18u);  // GLSL's saturate, HLSL fp16's 17
}

// The evaluator folds every function of reals in the table (a constant call comes out
// constant, with the round-to-nearest value inside the interval), and nothing else.
TEST(VocabularyTable, TheSpecializerFoldsEveryFunctionOfReals) {
  using F32 = specializer::Val<ref::Format::fp32>;
  size_t folded = 0;
  for (const VocabularyWord& w : vocabulary()) {
    if (w.kind != WordKind::function && w.kind != WordKind::clamp) continue;
    const bool ofReals = w.signature.find("real3") == w.signature.npos;
    const size_t arity = std::count(w.signature.begin(), w.signature.end(), ',') + 1;
    std::string text = std::string(w.word) + "(";
    for (size_t i = 0; i < arity; ++i) text += i ? ", 0.5" : "0.5";
    text += ")";
    auto tree = *specializer::parseExpr(text);
    std::map<std::string, F32> env;
    std::vector<specializer::ClampDrop> drops;
    const auto v = specializer::Evaluator<ref::Format::fp32>(env, drops).eval(tree);
    EXPECT_EQ(v.has_value(), ofReals) << text;
    if (!v) continue;
    ++folded;
    EXPECT_TRUE(v->constant) << text;
    EXPECT_TRUE(v->iv.contains(v->step)) << text << " = " << v->step;
    EXPECT_TRUE(drops.empty()) << text;  // constant operands: no clamp is taken out
  }
  EXPECT_EQ(folded, 13u);  // max min clamp saturate abs mix pow sqrt rsqrt exp exp2 log log2
}

}  // namespace
}  // namespace brdfgen
