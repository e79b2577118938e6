// The term table (model/terms.def) against the templates and the reference: every
// term template is reachable from a valid key, every axis value has rows, G and V come in
// pairs, each value compiles in every target, and a few reference terms are checked
// against closed forms they must satisfy.
#include <gtest/gtest.h>
#include <algorithm>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "conformance/kernel/kernel.h"
#include "gen/emitter.h"
#include "gen/template_store.h"
#include "model/brdf_direct.h"
#include "model/error.h"
#include "model/presets.h"
#include "model/terms.h"
#include "model/variant_key.h"

namespace brdfgen {
namespace {

std::string templatePath(const TermRow& row) {
  return std::string(info(row.axis).family) + "/" + std::string(row.templateName) + ".tmpl";
}

// The folders that hold term templates (the axes' families); other folders (kernels,
// lights, ...) belong to other parts of the generator.
std::set<std::string> termFamilies() {
  std::set<std::string> out;
  for (const auto& a : axes()) out.insert(std::string(a.family));
  return out;
}

VariantKey keyFrom(const std::map<std::string, std::string>& items) {
  std::string text;
  for (const auto& a : axes())
    text += (text.empty() ? "" : ",") + std::string(a.name) + "=" + items.at(std::string(a.name));
  return VariantKey::parse(text);
}

std::map<std::string, std::string> lectureItems() {
  std::map<std::string, std::string> items;
  const VariantKey k = presetKey("lecture");
  for (const auto& a : axes()) items[std::string(a.name)] = k[a.axis].value;
  return items;
}

// One valid key per axis value: the lecture with that value, with its partner where a
// validity predicate asks for one. g values come twice, with a G-form and a V-form denom (a g
// value with no G row, once).
std::vector<VariantKey> valueKeys() {
  // The other axes' values a predicate asks for (docs/variants.md, "Validity predicates").
  const std::map<std::string, std::map<std::string, std::string>> companions = {
      {"diffuse=none", {{"split", "none"}}},
      {"split=none", {{"diffuse", "none"}}},
      {"ndf=ggx-urp", {{"g", "urp"}, {"denom", "visibility"}}},
      {"remap=squared-eps", {{"clamp", "none"}}},
      {"g=urp", {{"denom", "visibility"}}},
      {"denom=urp-mobile", {{"g", "urp"}}},
      {"ndotl=saturate-eps", {{"ndotv", "abs-eps"}}},
      {"multiscatter=analytic", {{"g", "smith-correlated"}, {"denom", "visibility"}}},
  };
  std::vector<VariantKey> out;
  for (const auto& a : axes())
    for (const std::string& v : axisValues(a.axis)) {
      auto items = lectureItems();
      items[std::string(a.name)] = v;
      if (auto c = companions.find(std::string(a.name) + "=" + v); c != companions.end())
        for (const auto& [axis, value] : c->second) items[axis] = value;
      if (a.axis == Axis::vclamp && v != "none") items["denom"] = "visibility";  // V exists only there
      VariantKey key = keyFrom(items);
      EXPECT_FALSE(invalidReason(key).has_value()) << key.str() << ": " << invalidReason(key).value_or("");
      out.push_back(key);
      if (a.axis == Axis::g && items["denom"] != "visibility") {
        items["denom"] = "visibility";
        out.push_back(keyFrom(items));
      }
    }
  return out;
}

TEST(TermsCoverage, EveryAxisValueOfTheCatalogueIsInTheTable) {
  // docs/variants.md is the catalogue; the table must offer exactly these values, in order.
  const std::map<Axis, std::vector<std::string>> expected = {
      {Axis::ndf, {"ggx", "ggx-lagrange", "beckmann", "blinn-phong", "ggx-urp"}},
      {Axis::remap, {"linear", "squared", "squared-eps"}},
      {Axis::clamp, {"none", "lecture", "perceptual", "auto"}},
      {Axis::g,
       {"schlick-ggx-direct", "schlick-ggx-ibl", "smith-separable", "smith-correlated", "smith-correlated-fast",
        "kelemen", "implicit", "urp"}},
      {Axis::denom, {"max-ndotv-ndotl", "clamped", "visibility", "add-eps", "urp-mobile"}},
      {Axis::ndotv, {"saturate", "clamp-min", "abs-eps", "saturate-eps"}},
      {Axis::fresnel, {"schlick", "schlick-sg", "dielectric-exact", "constant"}},
      {Axis::f90, {"one", "from-f0", "from-f0-metallic"}},
      {Axis::diffuse, {"lambert", "lambert-lecture", "burley", "burley-alpha", "oren-nayar", "none"}},
      {Axis::split, {"lecture", "gltf", "metalness", "reflectivity", "none"}},
      {Axis::dclamp, {"none", "eps", "max"}},
      {Axis::vclamp, {"none", "eps", "max"}},
      {Axis::multiscatter, {"none", "analytic"}},
      {Axis::ndotl, {"saturate", "saturate-eps"}},
  };
  for (const auto& a : axes()) EXPECT_EQ(axisValues(a.axis), expected.at(a.axis)) << a.name;
}

TEST(TermsCoverage, EveryAxisValueHasARowAndComputesItsSlots) {
  // The slots each axis is responsible for (none for the values that compute nothing).
  const std::map<Axis, std::set<Slot>> owns = {
      {Axis::ndotv, {Slot::NdotV}},       {Axis::clamp, {Slot::r, Slot::a2}},
      {Axis::remap, {Slot::alpha}},       {Axis::ndf, {Slot::D}},
      {Axis::f90, {Slot::f90}},           {Axis::fresnel, {Slot::F}},
      {Axis::g, {Slot::G, Slot::V}},      {Axis::denom, {Slot::spec}},
      {Axis::diffuse, {Slot::Fd}},        {Axis::split, {Slot::diffuse}},
      {Axis::dclamp, {Slot::D}},          {Axis::vclamp, {Slot::V}},
      {Axis::multiscatter, {Slot::spec}}, {Axis::ndotl, {Slot::NdotL}},
  };
  // g=urp is a fit of V with no G form (its keys are V-form only: VariantKeyValidity).
  const std::set<std::string> vOnly = {"urp"};
  for (const auto& a : axes())
    for (const std::string& v : axisValues(a.axis)) {
      std::set<Slot> slots;
      std::set<std::pair<Slot, std::string_view>> conditional;  // BRDF_TERM_WHEN: one row per other value
      size_t rows = 0;
      for (const TermRow& row : termRows()) {
        if (row.axis != a.axis || row.value != v) continue;
        ++rows;
        if (row.computes) {
          if (row.conditional)
            EXPECT_TRUE(conditional.insert({row.slot, row.whenValue}).second)
                << a.name << "=" << v << " computes " << name(row.slot) << " twice for " << row.whenValue;
          else
            EXPECT_FALSE(slots.count(row.slot)) << a.name << "=" << v << " computes " << name(row.slot) << " twice";
          slots.insert(row.slot);
          EXPECT_FALSE(row.expression.empty());
        }
      }
      EXPECT_GE(rows, 1u) << a.name << "=" << v;
      if (v == "none" && (a.axis == Axis::diffuse || a.axis == Axis::split || a.axis == Axis::dclamp ||
                          a.axis == Axis::vclamp || a.axis == Axis::multiscatter))
        EXPECT_TRUE(slots.empty()) << a.name << "=none computes nothing";
      else if (a.axis == Axis::g && vOnly.count(v))
        EXPECT_EQ(slots, std::set<Slot>{Slot::V}) << a.name << "=" << v;
      else
        EXPECT_EQ(slots, owns.at(a.axis)) << a.name << "=" << v;
    }
}

// The clamps replace the D (V) row of the key's ndf (g): every valid key with a clamp plans the
// clamp's row for the slot, conditioned on the key's own ndf (g), and a key without one plans the
// ndf's (g's) row. Enumerated over the axes that decide it (ndf x dclamp, g x denom x vclamp).
TEST(TermsCoverage, EveryValidClampKeyPlansItsClampRow) {
  auto items = lectureItems();
  size_t checked = 0;
  for (const std::string& ndf : axisValues(Axis::ndf))
    for (const std::string& dc : axisValues(Axis::dclamp)) {
      items = lectureItems();
      items["ndf"] = ndf;
      items["dclamp"] = dc;
      const VariantKey k = keyFrom(items);
      if (invalidReason(k)) continue;
      const TermRow* row = planFor(k)[Slot::D];
      ASSERT_NE(row, nullptr) << k.str();
      EXPECT_EQ(row->axis, dc == "none" ? Axis::ndf : Axis::dclamp) << k.str();
      if (dc != "none") {
        EXPECT_EQ(row->whenValue, ndf) << k.str();
      }
      ++checked;
    }
  for (const std::string& g : axisValues(Axis::g))
    for (const std::string& denom : axisValues(Axis::denom))
      for (const std::string& vc : axisValues(Axis::vclamp)) {
        items = lectureItems();
        items["g"] = g;
        items["denom"] = denom;
        items["vclamp"] = vc;
        const VariantKey k = keyFrom(items);
        if (invalidReason(k)) continue;
        const TermPlan plan = planFor(k);
        const TermRow* row = plan[denom == "visibility" || denom == "urp-mobile" ? Slot::V : Slot::G];
        ASSERT_NE(row, nullptr) << k.str();
        EXPECT_EQ(row->axis, vc == "none" ? Axis::g : Axis::vclamp) << k.str();
        if (vc != "none") {
          EXPECT_EQ(row->whenValue, g) << k.str();
        }
        ++checked;
      }
  // 11 (ndf, dclamp) with the lecture's g (ggx-urp needs g=urp) and 42 (g, denom, vclamp) with
  // multiscatter=none: 7 x 3 G-form, 1 + 6 x 3 under visibility, g=urp's 2 (docs/variants.md, Count)
  EXPECT_EQ(checked, 11u + 42u);
}

// Every g value has a V row; one without a G row (a fit of V alone) is valid with no denominator
// that reads G, so planFor never plans a G it lacks.
TEST(TermsCoverage, EveryGRowHasAVSibling) {
  std::map<std::string, std::set<Slot>> byValue;
  for (const TermRow& row : termRows())
    if (row.axis == Axis::g) byValue[std::string(row.value)].insert(row.slot);
  for (const auto& [value, slots] : byValue) {
    EXPECT_TRUE(slots.count(Slot::V)) << "g=" << value << " has no V row";
    if (slots.count(Slot::G)) continue;
    for (const std::string& denom : axisValues(Axis::denom)) {
      auto items = lectureItems();
      items["g"] = value;
      items["denom"] = denom;
      const VariantKey k = keyFrom(items);
      if (invalidReason(k)) continue;
      EXPECT_EQ(planFor(k)[Slot::G], nullptr) << k.str();
      EXPECT_NE(planFor(k)[Slot::V], nullptr) << k.str();
    }
  }
  for (const std::string& v : axisValues(Axis::g)) EXPECT_TRUE(byValue.count(v)) << v;
}

TEST(TermsCoverage, EveryRowWithATemplateHasItsFileNamingItsSource) {
  for (const TermRow& row : termRows()) {
    if (row.templateName.empty()) continue;
    const std::string path = templatePath(row);
    std::string_view text;
    ASSERT_NO_THROW(text = templateText(path)) << path;
    const std::string first(text.substr(0, text.find('\n')));
    EXPECT_EQ(first.rfind("// " + std::string(row.templateName) + ": ", 0), 0u) << path << ": " << first;
    // The header comment (its leading // lines, wrapped at 100 columns) names the source.
    std::string header;
    for (size_t at = 0; at < text.size() && text.substr(at, 2) == "//";) {
      const size_t end = std::min(text.find('\n', at), text.size());
      header += std::string(text.substr(at, end - at)) + " ";
      at = end + 1;
    }
    EXPECT_NE(header.find('['), std::string::npos) << path << " names no source: " << header;
    // The function the row calls is the one the template defines.
    EXPECT_NE(text.find(" " + std::string(row.templateName) + "("), std::string_view::npos) << path;
    // The expression calls it.
    EXPECT_NE(row.expression.find(std::string(row.templateName) + "("), std::string_view::npos) << row.expression;
  }
}

TEST(TermsCoverage, TemplatesHaveNoDataDependentBranches) {
  const std::regex branch(R"(\b(if|else|for|while|switch)\b|\?)");
  const std::set<std::string> families = termFamilies();
  for (std::string_view name : templateNames()) {
    const std::string n(name);
    if (!families.count(n.substr(0, n.find('/')))) continue;
    std::istringstream lines{std::string(templateText(name))};
    for (std::string line; std::getline(lines, line);) {
      const std::string code = line.substr(0, line.find("//"));
      EXPECT_FALSE(std::regex_search(code, branch)) << n << ": " << line;
    }
  }
}

TEST(TermsCoverage, EveryTermTemplateIsUsedByAValidKey) {
  // Which templates the valid keys reach: a row's template is reached when some valid key
  // has the row's value and planFor keeps the row's slot (G or V, by the denominator).
  std::set<std::string> used;
  forEachValidKey([&](const VariantKey& key) {
    // Which rows a key plans does not depend on clamp=auto's number: give it any.
    VariantKey k = key;
    if (!isResolved(k)) k[Axis::clamp].param = 0.5;
    const TermPlan plan = planFor(k);
    for (const TermRow* row : plan.rows)
      if (row && !row->templateName.empty()) used.insert(templatePath(*row));
  });
  const std::set<std::string> families = termFamilies();
  size_t termTemplates = 0;
  for (std::string_view name : templateNames()) {
    const std::string n(name);
    if (n == "brdf_direct.tmpl" || !families.count(n.substr(0, n.find('/')))) continue;
    ++termTemplates;
    EXPECT_TRUE(used.count(n)) << n << " is used by no valid key";
  }
  EXPECT_GE(termTemplates, 30u);
}

// Every global identifier of an include starts with brdf_ / BRDF_ (docs/architecture.md).
void expectPrefixedGlobals(const std::string& inc, const std::string& what) {
  const std::regex global(R"(^(?:static )?(?:const )?\w+ (\w+)\s*(?:\(|=))");
  const std::regex macro(R"(^#(?:define|ifndef) (\w+))");
  std::istringstream lines(inc);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, global) || std::regex_search(line, m, macro)) {
      const std::string id = m[1];
      EXPECT_TRUE(id.rfind("brdf_", 0) == 0 || id.rfind("BRDF_", 0) == 0) << id << " in " << what;
    }
  }
}

TEST(TermsCoverage, EveryAxisValueCompilesAndValidatesInEveryTarget) {
  for (const VariantKey& key : valueKeys())
    for (Language lang : {Language::glsl, Language::hlsl})
      for (Precision p : {Precision::fp32, Precision::fp16}) {
        const std::string what = key.str() + " [" + std::string(name(lang)) + ", " + std::string(name(p)) + "]";
        const std::string inc = emitInclude(key, {lang, p, ""}).text;
        expectPrefixedGlobals(inc, what);
        try {
          const auto k = conformance::buildCheckKernel(inc, lang, p, conformance::Api::vulkan, what);
          EXPECT_GT(k.spirv.size(), 100u) << what;
        } catch (const UserError& e) {
          ADD_FAILURE() << what << ": " << e.what() << "\n" << inc;
        }
      }
}

TEST(TermsCoverage, EveryPresetCompilesInEveryTarget) {
  for (const Preset& preset : presets())
    for (Language lang : {Language::glsl, Language::hlsl})
      for (Precision p : {Precision::fp32, Precision::fp16}) {
        const std::string what =
            std::string(preset.name) + " [" + std::string(name(lang)) + ", " + std::string(name(p)) + "]";
        const std::string inc = emitInclude(presetKey(preset.name), {lang, p, std::string(preset.name)}).text;
        EXPECT_NO_THROW(conformance::buildCheckKernel(inc, lang, p, conformance::Api::vulkan, what)) << what;
      }
}

// ---- the reference against closed forms ------------------------------------------------
ref::Inputs<double> inputs(double thetaV, double thetaL, double phi, double roughness) {
  ref::Inputs<double> in;
  in.n = {0, 0, 1};
  in.v = {std::sin(thetaV), 0, std::cos(thetaV)};
  in.l = {std::sin(thetaL) * std::cos(phi), std::sin(thetaL) * std::sin(phi), std::cos(thetaL)};
  in.albedo = {0.8, 0.5, 0.2};
  in.f0 = {0.04, 0.5, 0.95};
  in.roughness = roughness;
  in.metalness = 0.25;
  return in;
}

// V is G / (4 n.v n.l): for every g value, the visibility form D V F n.l equals the G form
// D F G / max(4 n.v n.l, 0) n.l wherever n.v, n.l > 0.
TEST(TermsReference, EveryVRowIsItsGRowOverFourNdotVNdotL) {
  for (const std::string& g : axisValues(Axis::g)) {
    // a fit of V with no G form has nothing to compare (TermsCoverage.EveryGRowHasAVSibling)
    if (std::none_of(termRows().begin(), termRows().end(),
                     [&](const TermRow& row) { return row.axis == Axis::g && row.value == g && row.slot == Slot::G; }))
      continue;
    auto items = lectureItems();
    items["g"] = g;
    items["diffuse"] = "none";
    items["split"] = "none";
    items["denom"] = "visibility";
    const VariantKey vis = keyFrom(items);
    items["denom"] = "clamped:0";
    const VariantKey gForm = keyFrom(items);
    for (double tv : {0.1, 0.7, 1.3})
      for (double tl : {0.2, 0.9, 1.4})
        for (double r : {0.05, 0.4, 1.0}) {
          const auto in = inputs(tv, tl, 2.0, r);
          const auto a = ref::brdf_direct(planFor(vis), vis, in);
          const auto b = ref::brdf_direct(planFor(gForm), gForm, in);
          EXPECT_NEAR(a.x, b.x, 1e-12 * std::fmax(1.0, std::fabs(b.x)))
              << g << " tv=" << tv << " tl=" << tl << " r=" << r;
          EXPECT_NEAR(a.z, b.z, 1e-12 * std::fmax(1.0, std::fabs(b.z))) << g;
        }
  }
}

// Every NDF is normalized: the projected area of the microfacets is the macro surface,
// integral of D(h) (n.h) over the hemisphere = 1.
TEST(TermsReference, EveryNdfIsNormalized) {
  const ref::Vec3<double> n(0, 0, 1);
  for (double alpha : {0.2, 0.5, 1.0}) {
    const double a2 = alpha * alpha;
    auto integrate = [&](auto D) {
      const int steps = 200000;
      double sum = 0;
      for (int i = 0; i < steps; ++i) {
        const double t = (i + 0.5) / steps * (M_PI / 2);
        sum += D(std::cos(t), std::sin(t)) * std::cos(t) * std::sin(t);
      }
      return sum * (M_PI / 2) / steps * 2 * M_PI;
    };
    EXPECT_NEAR(integrate([&](double c, double) { return ref::Terms<double>{}.D_GGX(c, a2); }), 1.0, 1e-3) << alpha;
    EXPECT_NEAR(integrate([&](double c, double s) {
                  return ref::Terms<double>{}.D_GGXLagrange(n, ref::Vec3<double>(s, 0, c), c, alpha);
                }),
                1.0, 1e-3)
        << alpha;
    EXPECT_NEAR(integrate([&](double c, double) { return ref::Terms<double>{}.D_Beckmann(c, a2); }), 1.0, 1e-3)
        << alpha;
    EXPECT_NEAR(integrate([&](double c, double) { return ref::Terms<double>{}.D_BlinnPhong(c, a2); }), 1.0, 1e-3)
        << alpha;
    // URP's D is pi D_GGX (Unity's light units) with d offset by 1e-5: pi to within the offset's
    // 2e-5 / a2 relative change at the peak (5e-4 at alpha = 0.2).
    EXPECT_NEAR(integrate([&](double c, double) { return ref::Terms<double>{}.D_GGXURP(c, a2); }) / M_PI, 1.0, 1e-3)
        << alpha;
    // The Lagrange form is GGX itself.
    for (double c : {0.1, 0.5, 0.9, 0.999})
      EXPECT_NEAR(ref::Terms<double>{}.D_GGXLagrange(n, ref::Vec3<double>(std::sqrt(1 - c * c), 0, c), c, alpha),
                  ref::Terms<double>{}.D_GGX(c, a2), 1e-9 * ref::Terms<double>{}.D_GGX(c, a2));
  }
}

// F_DielectricExact is the textbook formula in eta, and finite up to f0 = 1.
TEST(TermsReference, DielectricExactMatchesTheTextbookForm) {
  auto textbook = [](double c, double f0) {
    const double s = std::sqrt(f0), eta = (1 + s) / (1 - s), g = std::sqrt(eta * eta - 1 + c * c);
    const double a = (g - c) / (g + c), b = (c * (g + c) - 1) / (c * (g - c) + 1);
    return 0.5 * a * a * (1 + b * b);
  };
  for (double f0 : {0.0, 0.02, 0.04, 0.17, 0.5, 0.9})
    for (double c : {0.01, 0.3, 0.7, 1.0}) {
      const auto F = ref::Terms<double>{}.F_DielectricExact(c, ref::Vec3<double>(f0, f0, f0));
      EXPECT_NEAR(F.x, f0 == 0 ? 0.0 : textbook(c, f0), 1e-12) << "f0=" << f0 << " c=" << c;
    }
  for (double c : {0.01, 0.5, 1.0}) {
    EXPECT_NEAR(ref::Terms<double>{}.F_DielectricExact(1.0, ref::Vec3<double>(0.3, 0.3, 0.3)).x, 0.3, 1e-12);
    const auto one = ref::Terms<double>{}.F_DielectricExact(c, ref::Vec3<double>(1, 1, 1));
    EXPECT_DOUBLE_EQ(one.x, 1.0) << c;
  }
}

// The Fresnel fits stay close to the exact curve they approximate.
TEST(TermsReference, SchlickFitsAgree) {
  const ref::Vec3<double> f0(0.04, 0.04, 0.04);
  for (double c = 0.0; c <= 1.0; c += 0.05) {
    const double schlick = ref::Terms<double>{}.F_Schlick(c, f0, 1.0).x,
                 sg = ref::Terms<double>{}.F_SchlickSG(c, f0, 1.0).x;
    EXPECT_NEAR(sg, schlick, 0.01) << c;
  }
  EXPECT_DOUBLE_EQ(ref::Terms<double>{}.F90_FromF0(ref::Vec3<double>(0.04, 0.04, 0.04)), 1.0);
  EXPECT_NEAR(ref::Terms<double>{}.F90_FromF0(ref::Vec3<double>(0.005, 0.005, 0.005)), 50 * 0.33 * 0.015, 1e-12);
}

// Diffuse lobes: Burley and Oren-Nayar reduce to Lambert where their papers say they do.
TEST(TermsReference, DiffuseLobesReduceToLambert) {
  for (double nl : {0.1, 0.5, 1.0})
    for (double nv : {0.2, 0.8}) {
      // Oren-Nayar with sigma = 0 is Lambert.
      EXPECT_NEAR(ref::Terms<double>{}.Fd_OrenNayar(0.3, nv, nl, 0.0), ref::Terms<double>{}.Fd_Lambert(nl), 1e-12);
    }
  // Burley at normal incidence and view is Lambert for any roughness (fd90 does not enter).
  for (double r : {0.0, 0.5, 1.0})
    EXPECT_NEAR(ref::Terms<double>{}.Fd_Burley(1.0, 1.0, 1.0, r), ref::Terms<double>{}.Fd_Lambert(1.0), 1e-12);
  // The lecture's Lambert lacks the 1/pi.
  EXPECT_NEAR(ref::Terms<double>{}.Fd_LambertLecture(0.5), M_PI * ref::Terms<double>{}.Fd_Lambert(0.5), 1e-12);
}

// The glTF split is Appendix B's mix: (1 - F_dielectric(ior 1.5)) (1 - metallic) on the
// diffuse; the metalness split drops the Fresnel weight.
TEST(TermsReference, SplitsFollowTheirSources) {
  const double c = 0.6, Fd = 0.3, m = 0.25;
  const double Fdiel = 0.04 + 0.96 * std::pow(1 - c, 5);
  EXPECT_NEAR(ref::Terms<double>{}.DiffuseGltf(Fd, c, m).y, Fd * (1 - Fdiel) * (1 - m), 1e-12);
  EXPECT_NEAR(ref::Terms<double>{}.DiffuseMetalness(Fd, m).z, Fd * (1 - m), 1e-12);
}

}  // namespace
}  // namespace brdfgen

namespace brdfgen {
namespace {

// docs/architecture.md's "adding a variant" is a two-file change: in a temporary copy of
// model/, gen/ and templates/, add one template and one terms.def row
// (fresnel=constant, F = f0), run the build's two template steps (embedding for the shader,
// model/reference_terms.cmake for the reference) and compile a probe against the copy. The
// probe parses a key with the new value, emits its GLSL (which must call the new term) and
// evaluates the reference in double and in fp32 intervals (which must give F = f0). Fails
// if any third file would be needed: a hand-kept reference copy, a value list, a switch.
TEST(TermsCoverage, TermsTwoFileChange) {
  namespace fs = std::filesystem;
  const fs::path src = BRDFGEN_SOURCE_DIR;
  const fs::path dir = fs::temp_directory_path() / ("brdfgen_two_file_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  for (const char* sub : {"model", "gen", "templates"}) {
    fs::create_directories(dir / sub);
    fs::copy(src / sub, dir / sub, fs::copy_options::recursive);
  }
  fs::create_directories(dir / "generated/model");
  auto write = [](const fs::path& p, const std::string& text) { std::ofstream(p) << text; };
  // File 1: the template.
  write(dir / "templates/fresnel/F_Constant.tmpl",
        "// F_Constant: F = f0 at every angle; a baseline, not a physical model.\n"
        "real3 F_Constant(real3 f0)\n{\n    return f0;\n}\n");
  // File 2: its row, after the last fresnel row.
  {
    std::ifstream in(dir / "model/terms.def");
    std::stringstream text;
    text << in.rdbuf();
    std::string def = text.str();
    const std::string anchor = "BRDF_TERM(fresnel, \"dielectric-exact\"";
    const size_t at = def.find('\n', def.find(anchor));
    ASSERT_NE(at, std::string::npos);
    def.insert(at + 1, "BRDF_TERM(fresnel, \"constant\", F_Constant, F, F_Constant(f0))\n");
    write(dir / "model/terms.def", def);
  }
  write(dir / "probe.cpp", R"probe(#include <cstdio>
#include "model/brdf_direct.h"
#include "model/interval.h"
#include "gen/emitter.h"
#include "model/presets.h"
using namespace brdfgen;
int main() {
  std::string text = presetKey("lecture").str();
  text.replace(text.find("fresnel=schlick"), 15, "fresnel=constant");
  const VariantKey key = VariantKey::parse(text);
  EmitOptions options;
  const std::string glsl = emitInclude(key, options).text;
  if (glsl.find("brdf_F_Constant(f0)") == std::string::npos) { std::puts("shader does not call F_Constant"); return 1; }
  const TermPlan plan = planFor(key);
  ref::Inputs<double> in;
  in.n = {0, 0, 1}; in.v = {0.6, 0, 0.8}; in.l = {0, 0.6, 0.8}; in.albedo = {1, 1, 1};
  in.roughness = 0.5; in.f0 = {0.25, 0.5, 0.75};
  const auto L = ref::brdf_locals(plan, key, in);
  if (L.F.x != 0.25 || L.F.y != 0.5 || L.F.z != 0.75) { std::puts("double F != f0"); return 1; }
  ref::Inputs<ref::Interval32> iv;
  iv.n = {0.0, 0.0, 1.0}; iv.v = {0.6, 0.0, 0.8}; iv.l = {0.0, 0.6, 0.8}; iv.albedo = {1.0, 1.0, 1.0};
  iv.roughness = 0.5; iv.f0 = {0.25, 0.5, 0.75};
  const auto LI = ref::brdf_locals(plan, key, iv);
  if (!LI.F.y.contains(0.5) || LI.F.y.lo != 0.5 || LI.F.y.hi != 0.5) { std::puts("interval F != f0"); return 1; }
  std::puts("ok");
  return 0;
}
)probe");
  auto run = [](const std::string& cmd) { return std::system((cmd + " > /dev/null 2>&1").c_str()); };
  const std::string d = dir.string();
  ASSERT_EQ(run(std::string(BRDFGEN_CMAKE) + " -DDIR=" + d + "/templates -DOUT=" + d +
                "/generated/model/terms.inc -P " + d + "/model/reference_terms.cmake"),
            0);
  ASSERT_EQ(run(std::string(BRDFGEN_CMAKE) + " -DDIR=" + d + "/templates -DOUT=" + d +
                "/generated/templates_embedded.cpp -P " + d + "/gen/embed_templates.cmake"),
            0);
  // The translation units that read terms.def or the templates, compiled in parallel.
  std::string compile = "cd " + d + " && (", link = std::string(BRDFGEN_CXX) + " -o probe";
  int unit = 0;
  for (const char* f : {"probe.cpp", "model/terms.cpp", "model/variant_key.cpp", "model/syntax.cpp", "gen/emitter.cpp",
                        "gen/sections.cpp", "gen/wgsl_declarations.cpp", "gen/comment.cpp", "model/presets.cpp",
                        "model/auto_clamp.cpp", "generated/templates_embedded.cpp"}) {
    const std::string object = "unit" + std::to_string(unit++) + ".o";
    compile += std::string(BRDFGEN_CXX) + " -std=c++20 -O0 -g0 -I. -Igenerated -c " + f + " -o " + object + " & ";
    link += " " + object;
  }
  compile += "wait) && " + link + " -lfmt";
  ASSERT_EQ(run(compile), 0) << "the two-file change did not build:\n" << compile;
  EXPECT_EQ(run(d + "/probe"), 0) << "run " << d << "/probe to see which side lacks the new value";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace brdfgen
