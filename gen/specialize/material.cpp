#include "gen/specialize/material.h"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "gen/specialize/evaluator.h"
#include "gen/specialize/expr.h"
#include "gen/template_store.h"
#include "model/precision.h"

namespace brdfgen::specializer {

namespace {

std::string n(double v) { return formatNumber(v); }
// A bound for display, 4 significant digits rounded outward (down for a lower bound).
std::string show(double v, bool lower) {
  if (v == 0 || !std::isfinite(v)) return fmt::format("{}", v);
  const double unit = std::pow(10.0, std::floor(std::log10(std::fabs(v))) - 3);
  return fmt::format("{:.4g}", (lower ? std::floor(v / unit) : std::ceil(v / unit)) * unit);
}

// Split terms (templates/split) whose whole result is scaled by the factor (1.0 - metalness),
// written exactly so in their template.
bool scalesByOneMinusMetalness(std::string_view templateName) {
  return templateName == "DiffuseEnergyConserve" || templateName == "DiffuseGltf" || templateName == "DiffuseMetalness";
}
constexpr std::string_view kMetalnessFactor = " * (1.0 - metalness)";

bool isScalarSlot(Slot s) { return s != Slot::F && s != Slot::spec && s != Slot::diffuse; }

std::string templatePathOf(const TermRow& row) {
  return std::string(info(row.axis).family) + "/" + std::string(row.templateName) + ".tmpl";
}

}  // namespace

template <Format F>
void foldMaterial(const Scene& scene, const VariantKey& key, const TermPlan& plan, Specialization& spec,
                  std::vector<Removal>& removed, std::vector<std::string>& ignored) {
  const MaterialFacts& m = scene.material;
  const std::string prec = F == Format::fp32 ? "fp32" : "fp16";

  // The diffuse lobe.
  bool metalnessConsumed = false;
  if (const TermRow* split = plan[Slot::diffuse]) {
    const bool known = scalesByOneMinusMetalness(split->templateName);
    std::string lobe = "the diffuse lobe: slots Fd and diffuse";
    for (Slot s : {Slot::Fd, Slot::diffuse})
      if (plan[s] && !plan[s]->templateName.empty()) lobe += ", " + templatePathOf(*plan[s]);
    lobe += "; brdf_direct returns spec";
    auto drop = [&](std::string reason, std::string field, int line) {
      spec.dropped[static_cast<size_t>(Slot::Fd)] = spec.dropped[static_cast<size_t>(Slot::diffuse)] = true;
      removed.push_back({lobe, std::move(reason), std::move(field), line, true});
      ignored.push_back("albedo (no diffuse lobe)");
    };
    if (!m.diffuse) {
      drop("material.diffuse = false: every albedo is black, so diffuse * albedo = 0", "material.diffuse",
           m.diffuseLine);
    } else if (m.metalness && *m.metalness == 1 && known) {
      drop("material.metalness = 1: " + templatePathOf(*split) + " scales the lobe by (1 - metalness) = 0",
           "material.metalness", m.metalnessLine);
      metalnessConsumed = true;
    } else if (m.metalness && *m.metalness == 0 && known) {
      const std::string path = templatePathOf(*split);
      std::string text(templateText(path));
      const size_t at = text.find(kMetalnessFactor);
      if (at != std::string::npos && text.find(kMetalnessFactor, at + 1) == std::string::npos) {
        text.erase(at, kMetalnessFactor.size());
        size_t afterHeader = 0;  // the line after the template's header comment
        while (text.compare(afterHeader, 2, "//") == 0 && text.find('\n', afterHeader) != std::string::npos)
          afterHeader = text.find('\n', afterHeader) + 1;
        text.insert(
            afterHeader,
            "// Specialized: the scene fixes metalness = 0, so the factor (1 - metalness) is 1 and is left out.\n");
        spec.templates[path] = text;
        removed.push_back({"the factor (1.0 - metalness) of " + path, "material.metalness = 0: the factor is exactly 1",
                           "material.metalness", m.metalnessLine, true});
        metalnessConsumed = true;
      }
    }
  }
  if (metalnessConsumed) ignored.push_back("metalness (fixed at " + n(*m.metalness) + " by the scene)");

  // Fixed inputs become literals; slots over them are evaluated, clamps checked.
  std::map<std::string, Val<F>> env;
  std::vector<std::pair<std::string, Expr>> literals;
  if (m.roughness.constant()) {
    const double r = inputValue(m.roughness.min, F);
    env["roughness"] = point<F>(r);
    literals.emplace_back("roughness", numberExpr(r, F));
  } else {
    Val<F> range;
    range.iv = Interval<F>::exact(ref::roundDown(m.roughness.min, F), ref::roundUp(m.roughness.max, F));
    env["roughness"] = range;
  }
  if (m.metalness && !metalnessConsumed) {
    const double v = inputValue(*m.metalness, F);
    env["metalness"] = point<F>(v);
    literals.emplace_back("metalness", numberExpr(v, F));
  }
  if (m.f0) {
    Expr f0;
    f0.kind = Expr::Call;
    f0.text = "real3";
    for (double c : *m.f0) f0.kids.push_back(numberExpr(inputValue(c, F), F));
    literals.emplace_back("f0", f0);
  }

  // Evaluated in the warn tier of `check` (ref::warnLooseness: 3 ULPs per operation looser
  // than the spec in fp32, 1 in fp16): a clamp is taken out only with that margin, so
  // reassociation by a driver cannot reach it either.
  ref::LoosenessScope loose(ref::warnLooseness(F));
  std::map<std::string, std::vector<std::string>> usedLiterals;  // input -> slots
  std::vector<std::string> folded;
  for (size_t s = 0; s < kSlotCount; ++s) {
    const TermRow* row = plan.rows[s];
    if (!row || spec.dropped[s]) continue;
    const Slot slot = static_cast<Slot>(s);
    std::string text(row->expression);
    if (auto p = key[row->axis].param) {
      const std::string lit = "(" + floatLiteralNeutral(*p) + ")";
      for (size_t i = text.find("param"); i != text.npos; i = text.find("param", i + lit.size()))
        text.replace(i, 5, lit);
    }
    auto tree = parseExpr(text);
    if (!tree) continue;
    bool changed = false;
    for (const auto& [input, literal] : literals)
      if (substitute(*tree, input, literal)) {
        changed = true;
        usedLiterals[input].push_back(std::string(name(slot)));
      }
    std::vector<ClampDrop> drops;
    auto value = Evaluator<F>(env, drops).eval(*tree);
    const double k = ref::warnLooseness(F);
    const std::string looser = fmt::format("{} ULP{} looser", k, k == 1 ? "" : "s");
    for (const auto& d : drops) {
      removed.push_back({"the clamp " + d.clamp + " of slot " + std::string(name(slot)) + " (" +
                             std::string(info(row->axis).name) + "=" + key[row->axis].value + ")",
                         "material.roughness in [" + n(m.roughness.min) + ", " + n(m.roughness.max) +
                             "]: " + d.operand + " stays in [" + show(d.lo, true) + ", " + show(d.hi, false) +
                             "] on every conforming " + prec + " device (interval model, " + looser +
                             " than the spec), so the clamp never acts",
                         "material.roughness", m.roughnessLine, true});
      changed = true;
    }
    if (value && value->constant && isScalarSlot(slot) && tree->kind != Expr::Num) {
      *tree = numberExpr(value->step, F);
      folded.push_back(std::string(name(slot)) + " = " + tree->text);
      changed = true;
    }
    if (value) env[std::string(name(slot))] = *value;
    if (changed) spec.expressions[s] = print(*tree);
  }
  auto slotsOf = [&](const std::string& input) {
    std::string out;
    for (const auto& s : usedLiterals[input]) out += (out.empty() ? "" : ", ") + s;
    return out;
  };
  if (m.roughness.constant() && !usedLiterals["roughness"].empty()) {
    std::string part = "input roughness: the literal " + literal(inputValue(m.roughness.min, F), F) + " in slot " +
                       slotsOf("roughness");
    if (!folded.empty()) {
      part += "; slots folded to literals:";
      for (size_t i = 0; i < folded.size(); ++i) part += (i ? ", " : " ") + folded[i];
    }
    removed.push_back({part, "material.roughness = " + n(m.roughness.min) + " (constant)", "material.roughness",
                       m.roughnessLine, false});
    ignored.push_back("roughness (fixed at " + n(m.roughness.min) + " by the scene)");
  }
  if (m.metalness && !metalnessConsumed && !usedLiterals["metalness"].empty()) {
    removed.push_back(
        {"input metalness: the literal " + literal(inputValue(*m.metalness, F), F) + " in slot " + slotsOf("metalness"),
         "material.metalness = " + n(*m.metalness), "material.metalness", m.metalnessLine, false});
    ignored.push_back("metalness (fixed at " + n(*m.metalness) + " by the scene)");
  }
  if (m.f0 && !usedLiterals["f0"].empty()) {
    const auto& f = *m.f0;
    removed.push_back(
        {"input f0: the literal real3(" + literal(inputValue(f[0], F), F) + ", " + literal(inputValue(f[1], F), F) +
             ", " + literal(inputValue(f[2], F), F) + ") in slot " + slotsOf("f0"),
         "material.f0 = (" + n(f[0]) + ", " + n(f[1]) + ", " + n(f[2]) + ")", "material.f0", m.f0Line, false});
    ignored.push_back("f0 (fixed by the scene)");
  }
}

template void foldMaterial<Format::fp32>(const Scene&, const VariantKey&, const TermPlan&, Specialization&,
                                         std::vector<Removal>&, std::vector<std::string>&);
template void foldMaterial<Format::fp16>(const Scene&, const VariantKey&, const TermPlan&, Specialization&,
                                         std::vector<Removal>&, std::vector<std::string>&);

}  // namespace brdfgen::specializer
