// The forms of a term template (model/template_forms.cmake): a guarded XEps derived from X's
// floorable denominator and its `// XEps: ` paragraph, lines borrowed from a sibling with
// {{Other.x}}, and a reference-only spelling {{flag: a = b}} (Hammon's sum as mix). The shader's
// forms are the embedded store's (gen/embed_templates.cmake), the reference's model/terms.inc.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "conformance/tests/cli_runner.h"
#include "gen/template_store.h"
#include "model/brdf_direct.h"
#include "model/terms.h"

namespace brdfgen {
namespace {

namespace fs = std::filesystem;

std::string withoutHeader(const std::string& text) {
  size_t at = 0;
  while (text.compare(at, 2, "//") == 0) at = text.find('\n', at) + 1;
  return text.substr(at);
}

// Every terms.def row that calls XEps finds it derived from X.tmpl, which no hand twin beside it
// repeats; XEps is X's code with the floor, the eps parameter and the `// XEps: ` paragraph.
TEST(TemplateForms, GuardedFormsAreDerivedFromTheirTwins) {
  const fs::path root = fs::path(BRDFGEN_SOURCE_DIR) / "templates";
  int guarded = 0;
  for (const TermRow& row : termRows()) {
    const std::string name(row.templateName);
    if (!name.ends_with("Eps") || name == "Spec_AddEps") continue;  // AddEps: an added eps, no twin
    const std::string base = name.substr(0, name.size() - 3);
    const std::string family(info(row.axis).family);
    ASSERT_FALSE(fs::exists(root / family / (name + ".tmpl"))) << name << ".tmpl: a second copy of " << base;
    const std::string source = testing::slurp((root / family / (base + ".tmpl")).string());
    EXPECT_NE(source.find("floorable("), std::string::npos) << base << " marks no denominator";
    EXPECT_NE(source.find("\n// " + name + ": "), std::string::npos) << base << " has no " << name << " paragraph";
    const std::string plain(templateText(family + "/" + base + ".tmpl"));
    const std::string eps(templateText(family + "/" + name + ".tmpl"));
    EXPECT_EQ(plain.find("floorable"), std::string::npos) << base;
    EXPECT_EQ(plain.find("// " + name + ": "), std::string::npos) << base;
    EXPECT_EQ(eps.rfind("// " + name + ": ", 0), 0u) << name;
    // Undo the guard by hand: the signature's name and eps, then max(d, eps) -> (d).
    std::string code = withoutHeader(eps);
    code = std::regex_replace(code, std::regex(name + "\\((.*), real eps\\)\n"), base + "($1)\n");
    code = std::regex_replace(code, std::regex("max\\((.*), eps\\);\n"), "($1);\n");
    EXPECT_EQ(code, withoutHeader(plain)) << name;
    ++guarded;
  }
  EXPECT_EQ(guarded, 9);
}

// The k of Schlick-GGX and the correlated Smith's GGXV, GGXL are written once, in the G
// template; the V template's {{G_....x}} line is that line, so the shader's include reads as before.
TEST(TemplateForms, BorrowedLinesAreTheirSourcesLines) {
  auto line = [](const std::string& path, const std::string& local) {
    const std::string text(templateText(path));
    std::smatch m;
    EXPECT_TRUE(std::regex_search(text, m, std::regex("\n( *real " + local + " = [^\n]*)\n"))) << path << " " << local;
    return m.size() > 1 ? m[1].str() : "";
  };
  const struct {
    const char *v, *g, *local;
  } pairs[] = {{"geometry/V_SchlickGGX", "geometry/G_SchlickGGX", "k"},
               {"geometry/V_SchlickGGXEps", "geometry/G_SchlickGGX", "k"},
               {"geometry/V_SchlickGGXIBL", "geometry/G_SchlickGGXIBL", "k"},
               {"geometry/V_SmithGGXCorrelated", "geometry/G_SmithGGXCorrelated", "GGXV"},
               {"geometry/V_SmithGGXCorrelatedEps", "geometry/G_SmithGGXCorrelated", "GGXL"},
               {"geometry/V_SmithGGXCorrelatedFast", "geometry/G_SmithGGXCorrelatedFast", "GGXV"},
               {"geometry/V_SmithGGXCorrelatedFastEps", "geometry/G_SmithGGXCorrelatedFast", "GGXL"},
               {"fresnel/F90_FromF0Metallic", "fresnel/F90_FromF0", "k"}};
  for (const auto& p : pairs) {
    const std::string v = std::string(p.v) + ".tmpl", g = std::string(p.g) + ".tmpl";
    EXPECT_EQ(line(v, p.local), line(g, p.local)) << v;
    const std::string onDisk = testing::slurp(std::string(BRDFGEN_SOURCE_DIR) + "/templates/" + v);
    if (!v.ends_with("Eps.tmpl"))
      EXPECT_EQ(onDisk.find(" real " + std::string(p.local) + " = "), std::string::npos) << v;
  }
  for (std::string_view name : templateNames())
    EXPECT_EQ(templateText(name).find("{{G_"), std::string_view::npos) << name;
}

// Hammon's sum as Filament's mix() (ref::Spelling::hammonMix) is the reference's only: the
// template's {{hammonMix: ...}} line; the shader's text has neither the line nor the mix.
TEST(TemplateForms, HammonsMixIsTheTemplatesSpelling) {
  for (const char* path : {"geometry/G_SmithGGXCorrelatedFast.tmpl", "geometry/V_SmithGGXCorrelatedFast.tmpl",
                           "geometry/V_SmithGGXCorrelatedFastEps.tmpl"}) {
    const std::string text(templateText(path));
    EXPECT_EQ(text.find("hammonMix"), std::string::npos) << path;
    EXPECT_EQ(withoutHeader(text).find("mix("), std::string::npos) << path;
  }
  ref::Terms<double> t;
  const double nv = 0.3, nl = 0.7, a = 0.35, eps = 0.5;
  const double sum = nl * (nv * (1.0 - a) + a) + nv * (nl * (1.0 - a) + a), mixed = ref::mix(2.0 * nv * nl, nv + nl, a);
  ASSERT_NE(sum, mixed) << "pick operands on which the two spellings round apart";
  EXPECT_EQ(t.V_SmithGGXCorrelatedFast(nv, nl, a), 0.5 / sum);
  EXPECT_EQ(t.G_SmithGGXCorrelatedFast(nv, nl, a), 2.0 * nv * nl / sum);
  t.hammonMix = true;
  EXPECT_EQ(t.V_SmithGGXCorrelatedFast(nv, nl, a), 0.5 / mixed);
  EXPECT_EQ(t.V_SmithGGXCorrelatedFastEps(nv, nl, a, eps), 0.5 / std::max(mixed, eps));
  EXPECT_EQ(t.G_SmithGGXCorrelatedFast(nv, nl, a), 2.0 * nv * nl / mixed);
}

// The rules on templates of a temporary tree, through both build steps: a well-formed guarded
// template gives both forms to each step (its borrowed line and its spelling resolved); a
// floorable denominator without its paragraph, a borrowed local its sibling does not declare,
// and a floor that does not end its statement stop the build.
TEST(TemplateForms, TheBuildStepsDeriveTheFormsAndRefuseMalformedOnes) {
  const fs::path dir = fs::temp_directory_path() / ("brdfgen_forms_" + std::to_string(::getpid()));
  const fs::path src = BRDFGEN_SOURCE_DIR;
  auto write = [](const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
  };
  auto steps = [&](const std::string& name, const std::string& text) {
    fs::remove_all(dir);
    write(dir / "templates/ndf/D_Source.tmpl",
          "// D_Source: a sibling.\nreal D_Source(real a2)\n{\n"
          "    real d = a2 + 1.0;\n    return d;\n}\n");
    write(dir / "templates/ndf" / (name + ".tmpl"), text);
    int rc = 0;
    for (const char* step : {"reference_terms", "embed_templates"})
      rc |= std::system((std::string(BRDFGEN_CMAKE) + " -DDIR=" + (dir / "templates").string() +
                         " -DOUT=" + (dir / step).string() + " -P " +
                         (src / (step[0] == 'r' ? "model" : "gen") / step).string() + ".cmake > /dev/null 2>&1")
                            .c_str());
    return rc;
  };
  const std::string good =
      "// D_T: a test.\n// D_TEps: its guarded form.\nreal D_T(real a2)\n{\n    {{D_Source.d}}\n"
      "    {{hammonMix: d * a2 = a2 * d}}\n    return 1.0 / floorable(d * a2);\n}\n";
  ASSERT_EQ(steps("D_T", good), 0);
  const std::string reference = testing::slurp((dir / "reference_terms").string());
  EXPECT_NE(reference.find("real D_T(real a2)\n{\n    real d = a2 + real(1.0);\n\n"
                           "    return real(1.0) / ((hammonMix ? a2 * d : d * a2));\n}"),
            std::string::npos)
      << reference;
  EXPECT_NE(reference.find("real D_TEps(real a2, real eps)\n{\n    real d = a2 + real(1.0);\n\n"
                           "    return real(1.0) / max((hammonMix ? a2 * d : d * a2), eps);\n}"),
            std::string::npos)
      << reference;
  const std::string embedded = testing::slurp((dir / "embed_templates").string());
  EXPECT_NE(embedded.find("{\"ndf/D_T.tmpl\", R\"brdfgen_tmpl(// D_T: a test.\nreal D_T(real a2)\n{\n"
                          "    real d = a2 + 1.0;\n    return 1.0 / (d * a2);\n}\n)brdfgen_tmpl\"}"),
            std::string::npos)
      << embedded;
  EXPECT_NE(embedded.find("{\"ndf/D_TEps.tmpl\", R\"brdfgen_tmpl(// D_TEps: its guarded form.\n"
                          "real D_TEps(real a2, real eps)\n{\n    real d = a2 + 1.0;\n"
                          "    return 1.0 / max(d * a2, eps);\n}\n)brdfgen_tmpl\"}"),
            std::string::npos)
      << embedded;
  EXPECT_NE(steps("D_T", "// D_T: no paragraph.\nreal D_T(real a2)\n{\n    return 1.0 / floorable(a2);\n}\n"), 0);
  EXPECT_NE(steps("D_T", "// D_T: x.\nreal D_T(real a2)\n{\n    {{D_Source.e}}\n    return a2;\n}\n"), 0);
  for (const char* code : {"    return floorable(a2) + 1.0;\n", "    return 1.0 / floorable(a2) + min(a2, 1.0);\n"})
    EXPECT_NE(steps("D_T", "// D_T: x.\n// D_TEps: y.\nreal D_T(real a2)\n{\n" + std::string(code) + "}\n"), 0) << code;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace brdfgen
