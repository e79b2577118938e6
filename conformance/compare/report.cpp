#include "conformance/compare/report.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "conformance/compare/report_text.h"
#include "conformance/report/check_report.h"
#include "gen/io.h"
#include "gen/version.h"

namespace brdfgen::compare {
namespace {

std::string pct(double x) { return fmt::format("{:.1f}%", 100 * x); }

const AlbedoError* albedoOf(const VariantResult& v, std::string_view setup) {
  for (const auto& a : v.albedo)
    if (a.setup == setup) return &a;
  return nullptr;
}

// The implementation error on the random vectors when they ran, else over every category.
const conformance::CategoryTally* implHeadline(const VariantResult& v) {
  if (!v.implementation) return nullptr;
  for (const auto& t : v.implementation->categories)
    if (t.category == "random") return &t;
  return &v.implementation->total;
}

// The medians of the clock the ranking did not use, relative to the baseline's.
std::string otherClock(const CompareResult& r) {
  const Timing& base = r.variants[r.baseline].timing;
  const bool cpu = r.clock == RankClock::cpu;
  if (!cpu && base.cpuMedianNs <= 0) return "";
  std::string out = cpu ? "device timestamps, median relative to the baseline's:"
                        : "process CPU time per dispatch, median relative to the baseline's:";
  for (const auto& v : r.variants)
    out += fmt::format(" {} {:.3f}", v.variant.label,
                       cpu ? v.timing.medianNs / base.medianNs : v.timing.cpuMedianNs / base.cpuMedianNs);
  return out;
}

std::string tierOf(const VariantResult& v) { return std::to_string(v.tier) + (v.tied ? "=" : ""); }

double albedoMaxAbs(const VariantResult& v, std::string_view setup) {
  const AlbedoError* a = albedoOf(v, setup);
  return a ? a->maxAbs : 0;
}

std::string deviceLine(const CompareResult& r) {
  return fmt::format("{} [{}] ({} {}, {}, API {})", r.device.name, r.device.type, r.device.backend, r.device.driver,
                     r.device.driverInfo, r.device.apiVersion);
}

std::string timingLine(const CompareResult& r) {
  return fmt::format(
      "{} rounds x {} dispatches per variant, interleaved; {} invocations x {} evaluations per dispatch{}; "
      "ranked by {}",
      r.rounds, r.repeats, r.invocations, r.evaluationsPerInvocation,
      r.deviceTimed ? " (device timestamps)" : " (host clock: the device has no timestamps)",
      r.clock == RankClock::cpu ? "process CPU time" : "device time");
}

// Where a variant breaks in one category: model non-finite / negative, device failures.
std::string breakage(const VariantResult& v, size_t c) {
  std::vector<std::string> parts;
  const ErrorStats& m = v.model.total[c];
  if (m.nonFinite) parts.push_back(fmt::format("model NaN/inf {}", m.nonFinite));
  if (m.negative) parts.push_back(fmt::format("model < 0 {}", m.negative));
  if (v.implementation && c < v.implementation->categories.size()) {
    const auto& t = v.implementation->categories[c];
    if (t.fail) parts.push_back(fmt::format("device fail {}", t.fail));
    if (t.deviceNonFinite) parts.push_back(fmt::format("device NaN/inf {}", t.deviceNonFinite));
    if (t.unstable) parts.push_back(fmt::format("unstable (device NaN/inf, model finite) {}", t.unstable));
  }
  if (parts.empty()) return "ok";
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == s.npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

nlohmann::json statsJson(const ErrorStats& s) {
  return {{"category", s.category},
          {"vectors", s.vectors},
          {"measured", s.measured},
          {"non_finite", s.nonFinite},
          {"negative", s.negative},
          {"truth_singular", s.truthSingular},
          {"max", s.max},
          {"mean", s.mean},
          {"p99", s.p99}};
}

nlohmann::json timingJson(const Timing& t) {
  return {{"median_ns", t.medianNs},
          {"q1_ns", t.q1Ns},
          {"q3_ns", t.q3Ns},
          {"iqr_relative", t.iqrRelative()},
          {"ns_per_evaluation", t.nsPerEvaluation},
          {"evaluations_per_second", t.evaluationsPerSecond},
          {"relative", t.relative},
          {"relative_q1", t.relativeQ1},
          {"relative_q3", t.relativeQ3},
          {"relative_net", t.relativeNet},
          {"cpu_median_ns", t.cpuMedianNs},
          {"cpu_round_ns", t.cpuRoundNs},
          {"round_medians_ns", t.roundMedians},
          {"samples_ns", t.samples}};
}

// One property over its rows: "claimed, holds" / "claimed, **FAILS**" / "not claimed, holds here" / ...
std::string propertyCell(const std::vector<conformance::PropertyRow>& rows, std::string_view property) {
  size_t n = 0, held = 0, inconclusive = 0;
  bool claimed = false;
  for (const auto& row : rows) {
    if (row.property != property) continue;
    ++n;
    claimed = row.claim.claimed;
    if (!row.conclusive())
      ++inconclusive;
    else if (row.holds())
      ++held;
  }
  if (n == 0) return "not measured";
  const size_t failed = n - held - inconclusive;
  std::string cell = claimed ? "claimed, " : "not claimed, ";
  if (failed)
    cell +=
        claimed ? fmt::format("**FAILS** ({} of {})", failed, n) : fmt::format("does not hold ({} of {})", failed, n);
  else
    cell += claimed ? "holds" : "holds here";
  if (inconclusive) cell += fmt::format(", {} inconclusive", inconclusive);
  return cell;
}

nlohmann::json propertiesJson(const std::vector<conformance::PropertyRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& row : rows)
    out.push_back({{"property", row.property},
                   {"at", row.isIntegral ? row.integral.at : row.count.at},
                   {"claimed", row.claim.claimed},
                   {"conclusive", row.conclusive()},
                   {"holds", row.holds()}});
  return out;
}

}  // namespace

// ---- Terminal ------------------------------------------------------------------------------

std::string formatTable(const CompareResult& r) {
  std::string out = fmt::format("compare [{}, {}] on {}\n  {} vectors (seed {}); {}\n", r.lang, r.precision,
                                deviceLine(r), r.vectors, r.seed, timingLine(r));
  size_t w = 8;
  for (const auto& v : r.variants) w = std::max(w, v.variant.label.size() + 2);
  out += fmt::format("\n  {:<{}} {:>4} {:>4} {:>8} {:>13} {:>6} {:>8} {:>6} {:>9} {:>6} {:>6} {:>6} {:>7} {:>7}\n",
                     "variant", w, "rank", "tier", "rel-time", "rel Q1-Q3", "net", "ns/eval", "IQR", "Mevals/s",
                     "instr", "trans", "branch", "ecv-ms", "pareto");
  for (const auto& v : r.variants) {
    const Timing& t = v.timing;
    out += fmt::format(
        "  {:<{}} {:>4} {:>4} {:>8.3f} {:>13} {:>6.3f} {:>8.3g} {:>6} {:>9.4g} {:>6} {:>6} {:>6} {:>7.2f} {:>7}\n",
        v.variant.label + (&v == &r.variants[r.baseline] ? "*" : ""), w, v.rank, tierOf(v), t.relative,
        fmt::format("{:.3f}-{:.3f}", t.relativeQ1, t.relativeQ3), t.relativeNet, t.nsPerEvaluation,
        pct(t.iqrRelative()), t.evaluationsPerSecond * 1e-6, v.cost.counts.total, v.cost.counts.transcendental,
        v.cost.counts.branch, v.cost.emitCompileValidateMs(), v.pareto ? "front" : "");
  }
  out += fmt::format(
      "  rank, tier, rel-time, net: by {}; ns/eval, IQR, Mevals/s: device timestamps. tier: variants whose "
      "rel Q1-Q3 overlap share one (=), this run does not order them\n",
      r.clock == RankClock::cpu ? "process CPU time (every lavapipe thread, not counting preemption)"
                                : "device timestamps");
  if (const std::string other = otherClock(r); !other.empty()) out += "  " + other + "\n";
  out += fmt::format(
      "  * baseline. null BRDF (kernel overhead): {:.3g} ns/eval = {} of the baseline. "
      "Ranking held in {} of {} rounds, pairwise in {}.\n",
      r.null.nsPerEvaluation,
      pct(r.variants[r.baseline].timing.medianNs > 0 ? r.null.medianNs / r.variants[r.baseline].timing.medianNs : 0),
      r.roundsAgreeing, r.rounds, pct(r.pairsAgreeing));

  out += fmt::format("\n  {:<{}} {:>10} {:>10} {:>10} {:>10} {:>10} {:>9} {:>9} {:>7} {:>10} {:>6}\n", "variant", w,
                     "model-mean", "model-p99", "model-max", "spec-mean", "spec-p99", "E-furn", "E-diel", "nonfin",
                     "impl-max", "fail");
  for (const auto& v : r.variants) {
    const ErrorStats &m = v.model.totalHeadline(), &s = v.model.specularHeadline();
    out += fmt::format("  {:<{}} {:>10} {:>10} {:>10} {:>10} {:>10} {:>9} {:>9} {:>7} {:>10} {:>6}\n", v.variant.label,
                       w, g3(m.mean), g3(m.p99), g3(m.max), g3(s.mean), g3(s.p99), g3(albedoMaxAbs(v, "furnace")),
                       g3(albedoMaxAbs(v, "dielectric")), v.model.totalAll().nonFinite,
                       v.implementation ? g3(implHeadline(v)->maxRelError) : "-",
                       v.implementation ? std::to_string(v.implementation->total.fail) : "-");
  }
  out += fmt::format(
      "  model-*: relative error of the variant's model vs the ground truth on the {} vectors (total "
      "radiance; spec-*: specular alone); nonfin: model NaN/inf over every category; E-*: max |dE| "
      "of directional albedo; impl-max: device vs the variant's own reference on the random vectors; fail: every category\n",
      r.variants.front().model.totalHeadline().category);

  bool anyBreak = false;
  std::string breaks;
  for (const auto& v : r.variants)
    for (size_t c = 0; c + 1 < v.model.total.size(); ++c)
      if (const std::string b = breakage(v, c); b != "ok") {
        breaks += fmt::format("  {} in {}: {}\n", v.variant.label, v.model.total[c].category, b);
        anyBreak = true;
      }
  if (anyBreak) out += "\n  where variants break:\n" + breaks;

  out += "\n";
  for (const auto& v : r.variants) {
    out += fmt::format("  {}: {}\n", v.variant.label, v.findings.units);
    for (const auto& n : v.findings.notes) out += fmt::format("    - {}\n", n);
  }
  return out;
}

// ---- Markdown ------------------------------------------------------------------------------

std::string toMarkdown(const CompareResult& r, const std::string& command) {
  std::string md = "# brdfgen compare\n\n";
  if (!command.empty()) md += fmt::format("Command: `{}`  \n", command);
  md += fmt::format("Device: {}  \nTarget: {}, {}. brdfgen {}.  \n", deviceLine(r), r.lang, r.precision, kVersion);
  md +=
      fmt::format("Vectors: {} (seed {}), every selected category. Timing: {}.  \n", r.vectors, r.seed, timingLine(r));
  md +=
      fmt::format("Baseline: `{}`. Method and definitions: docs/compare.md.\n\n", r.variants[r.baseline].variant.label);
  md += "![model error vs relative run time](error-vs-time.svg)\n\n";

  md += fmt::format(
      "## Summary\n\nModel error: on the `{}` vectors (every category has its own rows below). Run "
      "time: the median over rounds of each round's time over the baseline's in that round (Q1-Q3: "
      "its quartiles); tier: variants whose quartiles overlap share one (marked =), and this run does not "
      "order them; net: the same less the null BRDF's time; Mevals/s: the median over every dispatch.\n\n",
      r.variants.front().model.totalHeadline().category);
  md +=
      "| variant | rank | tier | run time (rel.) | Q1-Q3 over rounds | net of kernel | Mevals/s | model error mean | p99 | "
      "specular mean | E furnace max abs err | E dielectric max abs err | impl. rel err max / mean "
      "(random) | instructions | Pareto |\n";
  md += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const auto& v : r.variants) {
    const Timing& t = v.timing;
    md += fmt::format(
        "| {}{} | {} | {} | {:.3f} | {:.3f}-{:.3f} | {:.3f} | {:.4g} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
        v.variant.label, &v == &r.variants[r.baseline] ? " (baseline)" : "", v.rank, tierOf(v), t.relative,
        t.relativeQ1, t.relativeQ3, t.relativeNet, t.evaluationsPerSecond * 1e-6, g3(v.model.totalHeadline().mean),
        g3(v.model.totalHeadline().p99), g3(v.model.specularHeadline().mean), g3(albedoMaxAbs(v, "furnace")),
        g3(albedoMaxAbs(v, "dielectric")),
        v.implementation ? g3(implHeadline(v)->maxRelError) + " / " + g3(implHeadline(v)->meanRelError()) : "-",
        v.cost.counts.total, v.pareto ? "front" : "");
  }
  md += fmt::format(
      "\nRun-time ranking held in {} of {} rounds; {} of the (round, pair) orders agree with it. Null "
      "BRDF (the kernel's own input generation and fold): {:.3g} ns/evaluation.\n\n",
      r.roundsAgreeing, r.rounds, pct(r.pairsAgreeing), r.null.nsPerEvaluation);

  md += "## Light units and findings\n\n";
  md += "| variant | light units | diffuse scale | specular scale | reciprocity f(v,l)/f(l,v) specular | diffuse |\n";
  md += "|---|---|---:|---:|---:|---:|\n";
  for (const auto& v : r.variants) {
    const Findings& f = v.findings;
    md += fmt::format("| {} | {} | {:.4g} | {:.4g} | {:.4g} | {:.4g} |\n", v.variant.label, f.units, f.diffuseScale,
                      f.specularScale, f.specularReciprocity, f.diffuseReciprocity);
  }
  md += "\n";
  for (const auto& v : r.variants)
    for (const auto& n : v.findings.notes) md += fmt::format("- **{}**: {}\n", v.variant.label, n);
  md += "\n";

  auto categoryTable = [&](const char* title, const char* what, auto statsOf) {
    md += fmt::format(
        "## {}\n\n{}\n\n| variant | category | vectors | mean | p99 | max | non-finite | negative | "
        "truth singular |\n|---|---|---:|---:|---:|---:|---:|---:|---:|\n",
        title, what);
    for (const auto& v : r.variants)
      for (const ErrorStats& s : statsOf(v))
        md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", v.variant.label, s.category, s.vectors,
                          g3(s.mean), g3(s.p99), g3(s.max), s.nonFinite, s.negative, s.truthSingular);
    md += "\n";
  };
  md += "## Where each variant breaks\n\n| variant |";
  const auto& cats = r.variants.front().model.total;
  for (size_t c = 0; c + 1 < cats.size(); ++c) md += " " + cats[c].category + " |";
  md += "\n|---|";
  for (size_t c = 0; c + 1 < cats.size(); ++c) md += "---|";
  md += "\n";
  for (const auto& v : r.variants) {
    md += "| " + v.variant.label + " |";
    for (size_t c = 0; c + 1 < cats.size(); ++c) md += " " + breakage(v, c) + " |";
    md += "\n";
  }
  md += "\n";
  categoryTable("Model error: total radiance",
                "Relative error of the variant's CPU reference against the ground truth, per vector "
                "(max over channels of |x - t| / max(|t|, 1e-4)).",
                [](const VariantResult& v) -> const std::vector<ErrorStats>& { return v.model.total; });
  categoryTable("Model error: specular alone", "The variant with albedo = 0 against the ground truth's specular lobe.",
                [](const VariantResult& v) -> const std::vector<ErrorStats>& { return v.model.specular; });

  md +=
      "## Directional albedo E(v)\n\nQuadrature over the hemisphere of l; furnace: f0 = 1, metalness 1, albedo 0 "
      "(F = 1); dielectric: f0 = 0.04, metalness 0, albedo 1. Grid: roughness {0.1, 0.25, 0.5, 0.75, 1} x cos(theta_v) "
      "{0.1 .. 1}.\n\n| variant | setup | max abs err | mean abs err | max rel err | E at r=0.5, n.v=0.5 (variant / "
      "truth) |\n|---|---|---:|---:|---:|---|\n";
  for (const auto& v : r.variants)
    for (const auto& a : v.albedo) {
      std::string at = "-";
      for (const auto& p : a.points)
        if (p.roughness == 0.5 && std::fabs(p.cosTheta_v - 0.5) < 1e-9)
          at = fmt::format("{:.4f} / {:.4f}", p.variant, p.truth);
      md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", v.variant.label, a.setup, g3(a.maxAbs), g3(a.meanAbs),
                        g3(a.maxRel), at);
    }
  md += "\n";

  md +=
      "## Implementation error (device vs the variant's own reference)\n\n| variant | category | vectors | pass | "
      "warn | fail | device non-finite | max rel | mean rel | max ulp |\n|---|---|---:|---:|---:|---:|---:|---:|---:|"
      "---:|\n";
  for (const auto& v : r.variants) {
    if (!v.implementation) continue;
    auto row = [&](const conformance::CategoryTally& t) {
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.1f} |\n", v.variant.label, t.category,
                        t.vectors, t.pass, t.warn, t.fail, t.deviceNonFinite, g3(t.maxRelError), g3(t.meanRelError()),
                        t.maxUlpError);
    };
    for (const auto& t : v.implementation->categories) row(t);
    row(v.implementation->total);
  }
  md += "\n";

  if (std::any_of(r.variants.begin(), r.variants.end(), [](const auto& v) { return !v.properties.empty(); })) {
    const auto points = comparePropertyPoints();
    md += fmt::format(
        "## Physical properties (on the device)\n\nFrom the emitted include and its term probe (docs/properties.md), "
        "at roughness {{{}}}, n.v {{{}}}, {} random vectors and pairs. A cell sums the property's rows: whether the "
        "variant's axis values claim it, and whether it held within its derived tolerance. Unclaimed properties are "
        "measurements, not failures.\n\n| variant | non-negativity | reciprocity | D normalization | weak white furnace "
        "| directional albedo |\n|---|---|---|---|---|---|\n",
        fmt::join(points.roughness, ", "), fmt::join(points.mu, ", "), points.vectors);
    for (const auto& v : r.variants) {
      if (v.properties.empty()) continue;
      md += "| " + v.variant.label;
      for (const char* name :
           {"non-negativity", "reciprocity", "D normalization", "weak white furnace", "directional albedo"})
        md += " | " + propertyCell(v.properties, name);
      md += " |\n";
    }
    md += "\n";
  }

  md +=
      "## Run time\n\n| variant | median ns/dispatch | Q1 | Q3 | IQR | ns/evaluation | Mevals/s | relative | Q1-Q3 | "
      "net | rank |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  auto timeRow = [&](const std::string& label, const Timing& t, int rank) {
    md += fmt::format(
        "| {} | {:.0f} | {:.0f} | {:.0f} | {} | {:.3g} | {:.4g} | {:.3f} | {:.3f}-{:.3f} | {:.3f} | {} |\n", label,
        t.medianNs, t.q1Ns, t.q3Ns, pct(t.iqrRelative()), t.nsPerEvaluation, t.evaluationsPerSecond * 1e-6, t.relative,
        t.relativeQ1, t.relativeQ3, t.relativeNet, rank ? std::to_string(rank) : "-");
  };
  for (const auto& v : r.variants) timeRow(v.variant.label, v.timing, v.rank);
  timeRow("(null BRDF)", r.null, 0);
  md += fmt::format("\nrelative, Q1-Q3, net, rank: by {}. The other clock: {}.\n\n",
                    r.clock == RankClock::cpu ? "process CPU time per dispatch (every lavapipe thread; time preempted "
                                                "by other processes is not in it)"
                                              : "device timestamps",
                    otherClock(r).empty() ? "none on this device" : otherClock(r));

  md +=
      "## Static cost\n\nThe check kernel (one brdf_direct call, its 17-float load and 3-float store, the same for "
      "every variant) after spirv-opt -O; times are medians.\n\n| variant | instructions | arithmetic | "
      "transcendental | branch | other | emit ms | compile ms | validate ms | optimize ms |\n|---|---:|---:|---:|"
      "---:|---:|---:|---:|---:|---:|\n";
  for (const auto& v : r.variants) {
    const auto& c = v.cost;
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} |\n", v.variant.label,
                      c.counts.total, c.counts.arithmetic, c.counts.transcendental, c.counts.branch, c.counts.other,
                      c.emitMs, c.compileMs, c.validateMs, c.optimizeMs);
  }
  md += "\n## Variants\n\n| variant | key | description |\n|---|---|---|\n";
  for (const auto& v : r.variants)
    md += fmt::format("| {} | `{}` | {} |\n", v.variant.label, v.variant.key.str(), v.variant.description);
  return md;
}

// ---- JSON / CSV ------------------------------------------------------------------------------

nlohmann::json toJson(const CompareResult& r, const std::string& command) {
  nlohmann::json variants = nlohmann::json::array();
  for (const auto& v : r.variants) {
    nlohmann::json total = nlohmann::json::array(), spec = nlohmann::json::array(), albedo = nlohmann::json::array();
    for (const auto& s : v.model.total) total.push_back(statsJson(s));
    for (const auto& s : v.model.specular) spec.push_back(statsJson(s));
    for (const auto& a : v.albedo) {
      nlohmann::json points = nlohmann::json::array();
      for (const auto& p : a.points)
        points.push_back(
            {{"roughness", p.roughness}, {"cos_theta_v", p.cosTheta_v}, {"variant", p.variant}, {"truth", p.truth}});
      albedo.push_back({{"setup", a.setup},
                        {"max_abs", a.maxAbs},
                        {"mean_abs", a.meanAbs},
                        {"max_rel", a.maxRel},
                        {"non_finite", a.nonFinite},
                        {"points", points}});
    }
    const auto& c = v.cost;
    variants.push_back(
        {{"label", v.variant.label},
         {"key", v.variant.key.str()},
         {"preset", v.variant.preset},
         {"description", v.variant.description},
         {"rank", v.rank},
         {"tier", v.tier},
         {"tied", v.tied},
         {"pareto", v.pareto},
         {"findings",
          {{"units", v.findings.units},
           {"diffuse_scale", v.findings.diffuseScale},
           {"specular_scale", v.findings.specularScale},
           {"specular_reciprocity", v.findings.specularReciprocity},
           {"diffuse_reciprocity", v.findings.diffuseReciprocity},
           {"notes", v.findings.notes}}},
         {"model_error",
          {{"metric", modelErrorMetric(v)},
           {"metric_category", v.model.totalHeadline().category},
           {"total", total},
           {"specular", spec}}},
         {"directional_albedo", albedo},
         {"implementation_error", v.implementation ? conformance::toJson(*v.implementation) : nlohmann::json()},
         {"physical_properties", propertiesJson(v.properties)},
         {"static_cost",
          {{"instructions", c.counts.total},
           {"arithmetic", c.counts.arithmetic},
           {"transcendental", c.counts.transcendental},
           {"branch", c.counts.branch},
           {"other", c.counts.other},
           {"emit_ms", c.emitMs},
           {"compile_ms", c.compileMs},
           {"validate_ms", c.validateMs},
           {"optimize_ms", c.optimizeMs}}},
         {"timing", timingJson(v.timing)}});
  }
  return {{"brdfgen", kVersion},
          {"command", command},
          {"device",
           {{"backend", r.device.backend},
            {"name", r.device.name},
            {"type", r.device.type},
            {"driver", r.device.driver},
            {"driver_info", r.device.driverInfo},
            {"api_version", r.device.apiVersion}}},
          {"lang", r.lang},
          {"precision", r.precision},
          {"vectors", r.vectors},
          {"seed", r.seed},
          {"timing",
           {{"rounds", r.rounds},
            {"repeats", r.repeats},
            {"invocations", r.invocations},
            {"evaluations_per_invocation", r.evaluationsPerInvocation},
            {"device_timed", r.deviceTimed},
            {"clock", r.clock == RankClock::cpu ? "cpu" : "device"},
            {"rounds_agreeing", r.roundsAgreeing},
            {"pairs_agreeing", r.pairsAgreeing},
            {"null", timingJson(r.null)}}},
          {"baseline", r.variants[r.baseline].variant.label},
          {"variants", variants},
          {"wall_seconds", r.wallSeconds}};
}

std::string toCsv(const CompareResult& r) {
  std::string csv =
      "label,key,preset,baseline,rank,tier,tied,pareto,relative_time,relative_time_net,median_ns,q1_ns,q3_ns,ns_per_evaluation,"
      "evaluations_per_second,model_mean,model_p99,model_max,model_non_finite_all,model_negative_all,specular_mean,"
      "specular_p99,specular_max,albedo_furnace_max_abs,albedo_dielectric_max_abs,impl_max_rel,impl_mean_rel,"
      "impl_fail,impl_device_non_finite,instructions,arithmetic,transcendental,branch,emit_ms,compile_ms,"
      "validate_ms,optimize_ms,diffuse_scale,specular_scale,specular_reciprocity,model_category,device,lang,precision\n";
  for (const auto& v : r.variants) {
    const Timing& t = v.timing;
    const ErrorStats &m = v.model.totalHeadline(), &s = v.model.specularHeadline();
    const auto* impl = implHeadline(v);  // rel errors on the random vectors; counts over every category
    const auto* all = v.implementation ? &v.implementation->total : nullptr;
    csv += fmt::format(
        "{},{},{},{},{},{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},{},{:.6g},{:.6g},"
        "{:.6g},{:.6g},{:.6g},{},{},{},{},{},{},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.6g},{:.6g},{:.6g},{},{},{},{}\n",
        csvField(v.variant.label), csvField(v.variant.key.str()), v.variant.preset ? 1 : 0,
        &v == &r.variants[r.baseline] ? 1 : 0, v.rank, v.tier, v.tied ? 1 : 0, v.pareto ? 1 : 0, t.relative,
        t.relativeNet, t.medianNs, t.q1Ns, t.q3Ns, t.nsPerEvaluation, t.evaluationsPerSecond, m.mean, m.p99, m.max,
        v.model.totalAll().nonFinite, v.model.totalAll().negative, s.mean, s.p99, s.max, albedoMaxAbs(v, "furnace"),
        albedoMaxAbs(v, "dielectric"), impl ? g3(impl->maxRelError) : "", impl ? g3(impl->meanRelError()) : "",
        all ? std::to_string(all->fail) : "", all ? std::to_string(all->deviceNonFinite) : "", v.cost.counts.total,
        v.cost.counts.arithmetic, v.cost.counts.transcendental, v.cost.counts.branch, v.cost.emitMs, v.cost.compileMs,
        v.cost.validateMs, v.cost.optimizeMs, v.findings.diffuseScale, v.findings.specularScale,
        v.findings.specularReciprocity, v.model.totalHeadline().category, csvField(r.device.name), r.lang, r.precision);
  }
  return csv;
}

void addReports(const CompareResult& r, const std::string& dir, const std::string& command, const std::string& appendix,
                OutputSet& set) {
  const std::string contents[] = {toMarkdown(r, command) + appendix, toJson(r, command).dump(2) + "\n", toCsv(r),
                                  toSvg(r)};
  for (size_t i = 0; i < std::size(kReportFiles); ++i) set.add(dir + "/" + kReportFiles[i], contents[i]);
}

void writeReports(const CompareResult& r, const std::string& dir, const std::string& command) {
  // One set (gen/io.h): a failure or a signal never leaves old and new reports mixed.
  OutputSet set;
  addReports(r, dir, command, "", set);
  ensureDirectory(dir);
  set.commit();
}

}  // namespace brdfgen::compare
