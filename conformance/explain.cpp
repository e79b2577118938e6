#include "conformance/explain.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "conformance/parallel.h"
#include "model/error.h"
#include "model/precision.h"

namespace brdfgen::conformance {
namespace {

// A vector on which the neighbour's own model is NaN or inf, or its interval admits anything, is no
// evidence for it: such a neighbour would otherwise "explain" every failure it cannot compute.
bool admits(const Judgement& j) { return j.verdict != Verdict::fail && !j.unbounded && !j.modelNonFinite; }

}  // namespace

Explanation explainFailures(const CheckResult& r, const VariantKey& key, Precision precision) {
  Explanation e;
  e.failures = r.failSamples.size();
  if (r.failSamples.empty()) return e;
  const ref::Format format = ref::formatOf(precision);
  std::vector<std::pair<std::string, VariantKey>> keys;
  for (const auto& a : axes())
    for (const std::string& v : axisValues(a.axis)) {
      if (v == key[a.axis].value) continue;
      if (auto k = withAxisValue(key, a.axis, v))
        keys.emplace_back(std::string(a.name) + "=" + v, resolvedFor(*k, precision));
    }
  e.neighbours = keys.size();
  std::vector<NeighbourScore> scores(keys.size());
  parallelFor(keys.size(), [&](size_t k) {
    // the check's own inputs: with --inputs workflow the include derives f0 itself
    const JudgeSetup setup = judgeSetup(keys[k].second, format, /*equivalentSpellings=*/false, r.workflowInputs);
    NeighbourScore& s = scores[k];
    s.change = keys[k].first;
    std::map<std::string, uint64_t> per;
    for (const auto& f : r.failSamples) {
      ++s.failures;
      if (admits(judge(setup, f.input, f.device.data()))) {
        ++s.failuresExplained;
        ++per[f.category];
      }
    }
    for (const auto& p : r.passSamples) {
      ++s.passing;
      s.passingKept += admits(judge(setup, p.input, p.device.data()));
    }
    s.explainedPerCategory.assign(per.begin(), per.end());
  });
  // Best: most failures explained, then most passing vectors kept.
  auto score = [](const NeighbourScore& s) {
    const double kept = s.passing ? double(s.passingKept) / double(s.passing) : 1.0;
    return std::pair{double(s.failuresExplained) / double(std::max<uint64_t>(s.failures, 1)) * kept, kept};
  };
  std::stable_sort(scores.begin(), scores.end(), [&](const auto& a, const auto& b) { return score(a) > score(b); });
  e.ranked = std::move(scores);
  const auto& best = e.ranked.front();
  e.explained = best.failuresExplained == best.failures && best.passingKept == best.passing;
  return e;
}

std::string formatExplanation(const Explanation& e) {
  if (e.failures == 0 || e.ranked.empty()) return "";
  std::string out = fmt::format(
      "  explain: {} failing vectors re-judged against the {} one-axis neighbours of the key "
      "(CPU, the device's own outputs):\n",
      e.failures, e.neighbours);
  auto line = [](const NeighbourScore& s) {
    std::string cats;
    for (const auto& [c, n] : s.explainedPerCategory) cats += fmt::format("{}{} {}", cats.empty() ? "" : ", ", c, n);
    return fmt::format("{}: {} of {} failures pass ({}), {} of {} passing vectors still pass", s.change,
                       s.failuresExplained, s.failures, cats.empty() ? "none" : cats, s.passingKept, s.passing);
  };
  const auto& best = e.ranked.front();
  if (e.explained) {
    std::string cats;
    for (const auto& [c, n] : best.explainedPerCategory) cats += (cats.empty() ? "" : ", ") + c;
    out += fmt::format("    failures in {} vanish with {}\n", cats, best.change);
  } else if (best.failuresExplained == 0) {
    out += "    no single-axis change explains them\n";
  } else {
    out += "    no single-axis change explains all of them; the closest:\n";
  }
  for (size_t i = 0; i < std::min<size_t>(3, e.ranked.size()); ++i)
    if (e.ranked[i].failuresExplained) out += "    " + line(e.ranked[i]) + "\n";
  return out;
}

}  // namespace brdfgen::conformance
