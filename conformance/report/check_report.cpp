#include "conformance/report/check_report.h"

#include <fmt/format.h>

#include <cmath>

#include "model/format.h"

namespace brdfgen::conformance {
namespace {

std::string num(double x, const char* fmtSpec = "{:.3g}") {
  if (std::isnan(x)) return "-";
  if (std::isinf(x)) return "unbounded";
  return fmt::format(fmt::runtime(fmtSpec), x);
}

std::string row(const CategoryTally& t) {
  return fmt::format("  {:<16} {:>8} {:>8} {:>5} {:>5} {:>8} {:>7} {:>9} {:>9} {:>7} {:>9} {:>9} {:>9.3g} {:>9.1f}\n",
                     t.category, t.vectors, t.pass, t.warn, t.fail, t.unstable, t.deviceNonFinite, t.modelNonFinite,
                     t.unbounded, t.marginVectors ? num(t.maxMargin, "{:.2f}") : "-", num(t.resolution.quantile(0.5)),
                     num(t.resolution.quantile(0.99)), t.maxRelError, t.maxUlpError);
}

std::string stressRow(const CategoryTally& t) {
  return fmt::format("  {:<16} {:>8} {:>8} {:>5} {:>5} {:>8} {:>7} {:>9}\n", t.category, t.vectors, t.pass, t.warn,
                     t.fail, t.findings, t.deviceNonFinite, t.modelNonFinite);
}

// Categories where the interval is too wide to see a change of a percent (fp32) or ten
// (fp16): the formula is ill-conditioned on those vectors, and the table would otherwise
// let a reader believe every small change is caught there.
std::string resolutionFindings(const CheckResult& r) {
  const double coarse = r.precision == "fp16" ? 0.1 : 0.01;
  std::string bad, fine;
  for (const auto& t : r.categories) {
    if (!t.vectors) continue;
    const double p99 = t.resolution.quantile(0.99);
    if (std::isnan(p99)) continue;
    if (p99 > coarse)
      bad += fmt::format("{}{} {}", bad.empty() ? "" : ", ", t.category, num(p99));
    else
      fine += fmt::format("{}{}", fine.empty() ? "" : ", ", t.category);
  }
  if (bad.empty()) return "";
  return fmt::format(
      "  resolution: the bounded intervals' p99 half-width exceeds {:g}% of the result in {}: the "
      "formulas are ill-conditioned there (e.g. GGX D's n.h^2 (a2 - 1) + 1 cancels near n.h = 1), so a "
      "smaller change of the result passes legitimately on those vectors{}\n",
      coarse * 100, bad, fine.empty() ? "" : "; the same terms are well-conditioned in " + fine);
}

// Where the filtered judge decided vectors without their interval, the resolution columns are
// over the resolution sample (check.h's inResolutionSample): say so, with its size.
std::string resolutionSample(const CheckResult& r) {
  const CategoryTally& t = r.total;
  if (t.outsideResolutionSample == 0) return "";
  return fmt::format(
      "  resolution: over {} of the {} vectors, the first {} of each category and every {}th after them (the "
      "filter decided {} without their interval; --full-judge takes every vector)\n",
      t.vectors - t.outsideResolutionSample, t.vectors, kResolutionPrefix, kResolutionStride, t.certified);
}

std::string vec(const float* f) { return fmt::format("({:a}, {:a}, {:a})", f[0], f[1], f[2]); }

std::string counts(const std::map<std::string, uint64_t>& m) {
  std::string out;
  for (const auto& [k, v] : m) out += fmt::format("{}{} {}", out.empty() ? "" : ", ", k, v);
  return out;
}

}  // namespace

namespace {
// "D (may overflow)" -> "D overflows" (unstableTerm's words, as a sentence's subject and verb).
std::string termSentence(const std::string& term) {
  const size_t at = term.find(" (");
  if (term.empty() || at == std::string::npos) return "the result is NaN or inf";
  const std::string name = term.substr(0, at), why = term.substr(at);
  if (why == " (may overflow)") return name + " overflows";
  if (why == " (may be NaN)") return name + " is NaN";
  return term;
}
}  // namespace

std::string formatCheckTable(const CheckResult& r) {
  std::string out = fmt::format("{} [{}, {}] on {} ({} {}, {})\n  variant {}\n", r.label, r.lang, r.precision,
                                r.device.name, r.device.backend, r.device.driver, r.device.driverInfo, r.key);
  if (r.workflowInputs) out += "  inputs: f0 = mix(0.04, albedo, metalness) in every vector and in the model\n";
  out += fmt::format("  {:<16} {:>8} {:>8} {:>5} {:>5} {:>8} {:>7} {:>9} {:>9} {:>7} {:>9} {:>9} {:>9} {:>9}\n",
                     "category", "vectors", "pass", "warn", "fail", "unstable", "dev-nan", "model-nan", "unbounded",
                     "margin", "res-med", "res-p99", "max-rel", "max-ulp");
  for (const auto& t : r.categories)
    if (t.vectors) out += row(t);
  if (r.categories.size() > 1) out += row(r.total);
  if (r.stressTotal.vectors) {
    out += fmt::format("  stress vectors (outside the contract: unit n, v, l; r, m, albedo, f0 in [0, 1]) — {}:\n",
                       r.strictDomain ? "judged for conformance (--strict-domain)"
                                      : "judged for robustness only; pass/warn/fail shown, not counted");
    out += fmt::format("  {:<16} {:>8} {:>8} {:>5} {:>5} {:>8} {:>7} {:>9}\n", "category", "vectors", "pass", "warn",
                       "fail", "findings", "dev-nan", "model-nan");
    for (const auto& t : r.stressCategories)
      if (t.vectors) out += stressRow(t);
  }
  // A backend without a device timer (Dawn's GL ES adapter has no timestamp-query) reports none.
  const std::string device =
      r.deviceSeconds > 0 ? fmt::format("device {:.3f} s", r.deviceSeconds) : std::string("device time n/a (no timer)");
  out += fmt::format("  wall {:.2f} s, {}: {}\n", r.wallSeconds, device,
                     r.passed() ? (r.total.warn ? "PASS (with warnings)" : "PASS") : "FAIL");
  if (r.total.warnAsFail)
    out += fmt::format(
        "  include mode: {} warnings counted as failures (the preset's own include has none on this "
        "device; --lenient keeps them warnings)\n",
        r.total.warnAsFail);
  if (!r.total.spellings.empty())
    out += fmt::format("  equivalent spellings: vectors admitted only as another spelling of the key: {}\n",
                       counts(r.total.spellings));
  if (r.total.unstable)
    out += fmt::format(
        "  stability: the device returned NaN/inf on {} in-contract vectors where the model is finite "
        "({}){}; terms: {}\n",
        r.total.unstable,
        [&] {
          std::string where;
          for (const auto& t : r.categories)
            if (t.unstable) where += fmt::format("{}{} {}", where.empty() ? "" : ", ", t.category, t.unstable);
          return where;
        }(),
        r.requireStable ? ": a failure (--require-stable)" : ": conformant, not stable (--require-stable fails it)",
        counts(r.total.unstableTerms));
  for (const auto& g : r.stabilityRegressions) out += "  " + describeStabilityRegression(r, g) + "\n";
  if (r.stressTotal.findings)
    out += fmt::format("  robustness: {} stress vectors non-finite, NaN or negative where the model is not ({})\n",
                       r.stressTotal.findings, [&] {
                         std::string where;
                         for (const auto& t : r.stressCategories)
                           if (t.findings)
                             where += fmt::format("{}{} {}", where.empty() ? "" : ", ", t.category, t.findings);
                         return where;
                       }());
  if (r.total.modelNonFinite) {
    std::string where;
    for (const auto& t : r.categories)
      if (t.modelNonFinite) where += fmt::format("{}{} {}", where.empty() ? "" : ", ", t.category, t.modelNonFinite);
    out += fmt::format("  finding: the model itself is non-finite on {} vectors ({}): not a device failure\n",
                       r.total.modelNonFinite, where);
  }
  out += resolutionFindings(r);
  out += resolutionSample(r);
  return out;
}

std::string describeStabilityRegression(const CheckResult& r, const StabilityRegression& g) {
  return fmt::format("stability: {} in {}: {} vectors in {} where {}'s own include has {}: {}", termSentence(g.term),
                     r.precision, g.vectors, g.category, r.label.empty() ? "the variant" : r.label, g.own,
                     r.lenientStability ? "a finding (--lenient)" : "a failure (--lenient keeps it a finding)");
}

std::string formatFailures(const CheckResult& r) {
  std::string out;
  if (r.failures.empty()) return out;
  const ref::Format format = r.precision == "fp16" ? ref::Format::fp16 : ref::Format::fp32;
  out += fmt::format(
      "  first {} failing vectors (inputs as the device saw them{}; the unrounded ones are row INDEX of "
      "`brdfgen vectors --category CATEGORY`):\n",
      r.failures.size(), format == ref::Format::fp16 ? ", rounded to fp16" : "");
  for (const auto& f : r.failures) {
    const auto& j = f.judgement;
    out += fmt::format("  FAIL {}[{}]\n", f.category, f.index);
    out += fmt::format("       n = {}  v = {}  l = {}\n", vec(f.input.n), vec(f.input.v), vec(f.input.l));
    out += fmt::format("       albedo = {}  f0 = {}  roughness = {:a}  metalness = {:a}\n", vec(f.input.albedo),
                       vec(f.input.f0), f.input.roughness, f.input.metalness);
    for (int c = 0; c < 3; ++c) {
      const double d = j.device[c];
      std::string verdict;
      if (std::isnan(d)) {
        verdict = j.admitsNan[c] ? "ok (NaN allowed)" : "<< NaN not allowed";
      } else if (d < j.lo[c]) {
        verdict = fmt::format("<< {:.3g} ulp below", (j.lo[c] - d) / ref::quantum(j.lo[c], format));
      } else if (d > j.hi[c]) {
        verdict = fmt::format("<< {:.3g} ulp above", (d - j.hi[c]) / ref::quantum(j.hi[c], format));
      } else {
        verdict = "ok";
      }
      out +=
          fmt::format("       {}: device {:<16a} allowed [{:a}, {:a}]  {}\n", "rgb"[c], d, j.lo[c], j.hi[c], verdict);
      out += fmt::format("          = {:<16.9g}         [{:.9g}, {:.9g}]  model {:.9g}\n", d, j.lo[c], j.hi[c],
                         j.reference[c]);
    }
  }
  return out;
}

nlohmann::json toJson(const CheckResult& r) {
  auto tally = [](const CategoryTally& t) {
    auto finiteOrNull = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
    return nlohmann::json{{"category", t.category},
                          {"vectors", t.vectors},
                          {"domain", t.stress ? "stress" : "contract"},
                          {"findings", t.findings},
                          {"unstable", t.unstable},
                          {"unstable_terms", t.unstableTerms},
                          {"spellings", t.spellings},
                          {"warn_as_fail", t.warnAsFail},
                          {"max_margin", t.marginVectors ? finiteOrNull(t.maxMargin) : nlohmann::json(nullptr)},
                          {"resolution_median", finiteOrNull(t.resolution.quantile(0.5))},
                          {"resolution_p99", finiteOrNull(t.resolution.quantile(0.99))},
                          // the vectors the resolution is over (all but the unbounded and the zero
                          // results, within the resolution sample) and those the filter decided
                          {"resolution_vectors", t.resolution.count},
                          {"certified", t.certified},
                          {"pass", t.pass},
                          {"warn", t.warn},
                          {"fail", t.fail},
                          {"device_non_finite", t.deviceNonFinite},
                          {"model_non_finite", t.modelNonFinite},
                          {"unbounded", t.unbounded},
                          {"max_rel_error", t.maxRelError},
                          {"mean_rel_error", t.meanRelError()},
                          {"max_ulp_error", t.maxUlpError}};
  };
  nlohmann::json cats = nlohmann::json::array();
  for (const auto& t : r.categories) cats.push_back(tally(t));
  nlohmann::json stress = nlohmann::json::array();
  for (const auto& t : r.stressCategories)
    if (t.vectors) stress.push_back(tally(t));
  nlohmann::json regressions = nlohmann::json::array();
  for (const auto& g : r.stabilityRegressions)
    regressions.push_back({{"category", g.category}, {"term", g.term}, {"vectors", g.vectors}, {"own", g.own}});
  return {{"label", r.label},
          {"variant", r.key},
          {"lang", r.lang},
          {"precision", r.precision},
          {"device",
           {{"backend", r.device.backend},
            {"name", r.device.name},
            {"driver", r.device.driver},
            {"driver_info", r.device.driverInfo}}},
          {"categories", cats},
          {"total", tally(r.total)},
          {"stress_categories", stress},
          {"stress_total", tally(r.stressTotal)},
          {"strict_domain", r.strictDomain},
          {"require_stable", r.requireStable},
          {"include_mode",
           {{"equivalent_spellings", r.equivalentSpellings},
            {"warnings_fail", r.warnIsFail},
            {"stability_regressions", regressions},
            {"stability_regressions_fail", !r.lenientStability}}},
          {"passed", r.passed()},
          {"wall_seconds", r.wallSeconds},
          {"setup_seconds", r.setupSeconds},
          {"device_seconds", r.deviceSeconds}};
}

std::string formatCrossTable(const std::string& title, const CrossResult& cross,
                             const std::vector<std::string>& pathNames, const std::vector<std::string>& skipped) {
  std::string out = title + "\n";
  for (size_t p = 0; p < cross.paths.size(); ++p)
    out += fmt::format("  path {}: {:<28} on {} ({} {})\n", p + 1, pathNames[p], cross.paths[p].device.name,
                       cross.paths[p].device.backend, cross.paths[p].device.driverInfo);
  for (const auto& s : skipped) out += "  skipped: " + s + "\n";
  out += fmt::format("  {:<18}", "category");
  for (size_t p = 0; p < cross.paths.size(); ++p) out += fmt::format(" | {:^27}", fmt::format("path {}", p + 1));
  out += " | max disagreement\n";
  out += fmt::format("  {:<18}", "");
  for (size_t p = 0; p < cross.paths.size(); ++p)
    out += fmt::format(" | {:>6} {:>5} {:>5} {:>8}", "pass", "warn", "fail", "dev-nan");
  out += " | between paths (ulp)\n";
  for (size_t c = 0; c < cross.maxDisagreementUlps.size(); ++c) {
    const auto& [category, ulps] = cross.maxDisagreementUlps[c];
    out += fmt::format("  {:<18}", category);
    for (const auto& path : cross.paths) {
      const CategoryTally& t = category == "all" ? path.total : path.categories[c];
      out += fmt::format(" | {:>6} {:>5} {:>5} {:>8}", t.pass, t.warn, t.fail, t.deviceNonFinite);
    }
    out += fmt::format(" | {:.1f}\n", ulps);
  }
  bool passed = true;
  for (const auto& path : cross.paths) passed = passed && path.passed();
  out += std::string("  ") + (passed ? "PASS on every path" : "FAIL on some path") + "\n";
  return out;
}

}  // namespace brdfgen::conformance
