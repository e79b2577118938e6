#include "conformance/recommend/report.h"

#include <map>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "model/presets.h"

namespace brdfgen::recommend {
namespace {

// The axes in which `key` differs from the baseline preset's.
std::string differences(const VariantKey& key, const VariantKey& from) {
  std::string d;
  for (const auto& a : axes())
    if (!(key[a.axis] == from[a.axis]))
      d += fmt::format("{}{}={}", d.empty() ? "" : ", ", a.name,
                       key[a.axis].value + (key[a.axis].param ? ":" + formatNumber(*key[a.axis].param) : ""));
  return d;
}

std::string countsText(const Candidate& c) {
  if (!c.counts) return "-";
  return fmt::format("{:.0f} (arith {}, transc {}, div {}, sqrt {}, branch {})", c.cost, c.counts->arithmetic,
                     c.counts->transcendental, c.counts->division, c.counts->sqrt, c.counts->branch);
}

// Each bound's value on the budgeted categories, and its worst stiff category (reported only).
std::string budgetValues(const Candidate& c, const Budget& budget) {
  std::string s;
  for (const Bound& b : budget.bounds) {
    const auto& rows = b.lobe == Lobe::total ? c.model.total : c.model.specular;
    std::string held, stiff;
    double worst = -1;
    for (size_t i = 0; i + 1 < rows.size(); ++i) {
      if (!rows[i].measured) continue;
      const double v = metricValue(rows[i], b.metric);
      if (budgeted(rows[i].category))
        held += fmt::format("{}{} {:.3g}", held.empty() ? "" : ", ", rows[i].category, v);
      else if (v > worst) {
        worst = v;
        stiff = fmt::format("{} {:.3g}", rows[i].category, v);
      }
    }
    s += fmt::format("\n    {}: {}{}", b.str(), held,
                     stiff.empty() ? "" : " (stiff categories, not budgeted: worst " + stiff + ")");
  }
  return s;
}

}  // namespace

std::string formatReport(const RecommendResult& r) {
  std::string out = fmt::format(
      "recommend for {} ({} {}) on {}: budget {}{}\n", r.target, r.lang, r.precision, r.device.name, r.budget.str(),
      r.keep.empty() ? "" : ", keeping " + [&] {
        std::string k;
        for (const auto& p : r.keep) k += (k.empty() ? "" : ", ") + p;
        return k;
      }());
  out +=
      fmt::format("  domain: {}; {} vectors ({} in the search's subset)\n", r.domain, r.domainVectors, r.subsetVectors);
  size_t whole = 0;
  for (const auto& c : r.candidates) whole += c.wholeDomain;
  out += fmt::format(
      "  search: {}, {} keys examined of {} valid, {} measured on the whole domain, {} run on the device; "
      "search {:.1f} s, device {:.1f} s, {:.1f} s in all\n",
      r.search == Search::axes ? "coordinate descent over the axes from every preset" : "the presets", r.keysExamined,
      r.validKeys, whole, r.onDevice, r.searchSeconds, r.deviceSeconds, r.wallSeconds);
  const bool cpu = r.device.type == "cpu";
  if (r.rank == RankBy::device)
    out +=
        fmt::format("  ranked by: the device's time (compare's interleaved rounds){}\n",
                    cpu ? fmt::format("; {} is a CPU: its time ranks a CPU's cost, not a GPU's", r.device.name) : "");
  else
    out += fmt::format(
        "  ranked by: static cost, SPIR-V after spirv-opt -O: arithmetic + branches + 4 x transcendental + 3 x "
        "division{}\n",
        cpu ? fmt::format(" ({} is a CPU: its time would rank a CPU's cost, not a GPU's; --rank device to rank by it)",
                          r.device.name)
            : "");
  if (r.timed)
    out += fmt::format("  device time: {} rounds, {} agree with the overall ranking, {:.0f} % of the pairs\n", r.rounds,
                       r.roundsAgreeing, 100 * r.pairsAgreeing);
  const VariantKey baseKey = r.candidates.empty() ? VariantKey{} : r.candidates[r.baselineIndex].key;
  if (r.winner) {
    const Candidate& w = r.candidates[*r.winner];
    const Candidate& b = r.candidates[r.baselineIndex];
    out += fmt::format("\nRECOMMENDED: {}\n  key: {}\n", w.name(), w.key.str());
    if (!(w.key == baseKey)) out += fmt::format("  differs from {} in: {}\n", r.baseline, differences(w.key, baseKey));
    out += fmt::format("  static cost {}", countsText(w));
    if (b.counts && !(w.key == baseKey))
      out += fmt::format("; {} costs {:.0f} ({:+.0f} %)", r.baseline, b.cost, 100 * (b.cost / w.cost - 1));
    out += "\n";
    out += fmt::format("  model error:{}\n", budgetValues(w, r.budget));
    out += fmt::format(
        "  on the device: {} vectors, 0 unstable, {} fail{}\n", w.deviceVectors, w.fail,
        w.sceneVectors ? fmt::format("; specialized include: {} records, {} fail", w.sceneVectors, w.sceneFail) : "");
    if (w.timing) out += fmt::format("  device time: {:.3g}x {}\n", w.timing->relative, r.baseline);
    if (!w.units.empty()) out += "  light units: " + w.units + "\n";
    if (w.modelNonFinite)
      out += fmt::format("  its model (like its formula) is NaN/inf on {} vectors: {}\n", w.modelNonFinite,
                         w.modelNonFiniteWhere);
  } else {
    out += fmt::format("\nNO CANDIDATE meets the budget; closest: {}\n", r.closest);
  }

  out += "\nPareto front within the budget (static cost vs mean relative error on the draws):\n";
  for (const auto& c : r.candidates)
    if (c.pareto)
      out += fmt::format("  {:>6.0f}  {:<10.3g}  {}  {}\n", c.cost, drawsMeanError(c.model), name(c.status), c.name());

  out += "\nOther candidates (measured on the whole domain):\n";
  std::map<std::string, size_t> subsetOnly;
  for (size_t i = 0; i < r.candidates.size(); ++i) {
    const Candidate& c = r.candidates[i];
    if (r.winner && i == *r.winner) continue;
    if (!c.wholeDomain) {
      ++subsetOnly[std::string(name(c.status))];
      continue;
    }
    out += fmt::format("  {}{}: {}\n", c.name(), c.key == baseKey ? " (baseline)" : "", c.reason);
  }
  if (!subsetOnly.empty()) {
    std::string counts;
    for (const auto& [s, n] : subsetOnly) counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", n, s);
    out += fmt::format(
        "  and {} keys seen on the subset only: {} (each with its reason in --json)\n",
        [&] {
          size_t n = 0;
          for (const auto& [s, k] : subsetOnly) n += k;
          return n;
        }(),
        counts);
  }
  return out;
}

std::string toJson(const RecommendResult& r, const std::string& commandLine) {
  using nlohmann::json;
  auto stats = [](const std::vector<compare::ErrorStats>& rows) {
    json a = json::array();
    for (const auto& s : rows)
      a.push_back({{"category", s.category},
                   {"vectors", s.vectors},
                   {"measured", s.measured},
                   {"non_finite", s.nonFinite},
                   {"p99_rel", s.p99},
                   {"mean_rel", s.mean},
                   {"max_rel", s.max},
                   {"max_abs", s.maxAbs}});
    return a;
  };
  json candidates = json::array();
  for (const auto& c : r.candidates) {
    json j = {{"key", c.key.str()},
              {"label", c.label},
              {"status", std::string(name(c.status))},
              {"reason", c.reason},
              {"whole_domain", c.wholeDomain},
              {"pareto", c.pareto},
              {"model_error", {{"total", stats(c.model.total)}, {"specular", stats(c.model.specular)}}}};
    json m = json::array();
    for (const auto& x : c.misses)
      m.push_back({{"bound", x.bound}, {"category", x.category}, {"value", x.value}, {"limit", x.limit}});
    j["misses"] = m;
    if (!c.units.empty()) j["units"] = c.units;
    j["model_non_finite"] = c.modelNonFinite;
    if (c.modelNonFinite) j["model_non_finite_where"] = c.modelNonFiniteWhere;
    if (c.counts)
      j["static_cost"] = {{"weighted", c.cost},
                          {"total", c.counts->total},
                          {"arithmetic", c.counts->arithmetic},
                          {"transcendental", c.counts->transcendental},
                          {"division", c.counts->division},
                          {"sqrt", c.counts->sqrt},
                          {"branch", c.counts->branch}};
    if (c.onDevice)
      j["device"] = {{"vectors", c.deviceVectors},        {"unstable", c.unstable},
                     {"non_finite", c.deviceNonFinite},   {"fail", c.fail},
                     {"unstable_where", c.unstableWhere}, {"scene_records", c.sceneVectors},
                     {"scene_fail", c.sceneFail},         {"scene_non_finite", c.sceneNonFinite}};
    if (c.timing)
      j["device_time"] = {{"relative", c.timing->relative},
                          {"relative_q1", c.timing->relativeQ1},
                          {"relative_q3", c.timing->relativeQ3},
                          {"median_ns", c.timing->medianNs}};
    candidates.push_back(j);
  }
  json budget = json::array();
  for (const auto& b : r.budget.bounds) budget.push_back(b.str());
  json j = {{"command", commandLine},
            {"target", r.target},
            {"lang", r.lang},
            {"precision", r.precision},
            {"device", r.device.name},
            {"budget", budget},
            {"keep", r.keep},
            {"domain", r.domain},
            {"domain_vectors", r.domainVectors},
            {"subset_vectors", r.subsetVectors},
            {"search", r.search == Search::axes ? "axes" : "presets"},
            {"rank", r.rank == RankBy::device ? "device" : "static"},
            {"keys_examined", r.keysExamined},
            {"valid_keys", r.validKeys},
            {"on_device", r.onDevice},
            {"search_seconds", r.searchSeconds},
            {"device_seconds", r.deviceSeconds},
            {"wall_seconds", r.wallSeconds},
            {"baseline", r.baseline},
            {"key", r.winner ? json(r.candidates[*r.winner].key.str()) : json(nullptr)},
            {"closest", r.closest},
            {"candidates", candidates}};
  if (r.timed)
    j["timing"] = {{"rounds", r.rounds}, {"rounds_agreeing", r.roundsAgreeing}, {"pairs_agreeing", r.pairsAgreeing}};
  if (r.winner) j["measurements"] = candidates[*r.winner];
  return j.dump(2) + "\n";
}

}  // namespace brdfgen::recommend
