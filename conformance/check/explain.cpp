#include "conformance/check/explain.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "conformance/parallel.h"
#include "model/error.h"
#include "model/precision.h"

namespace brdfgen::conformance {
namespace {

// A failure the neighbour cannot judge: its interval admits anything (unbounded, or a NaN/inf
// model) and it does not predict a non-finite output the device gave. Such a vector is no
// evidence either way: counted as explained, a neighbour would "explain" every failure it cannot
// compute (a NaN-everywhere key would win); counted against, the true change would lose the
// vectors where its own model is 0/0 with a finite output.
bool noEvidence(const Judgement& j) { return admitsAnything(j) && !(j.modelNonFinite && j.deviceNonFinite); }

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
    // the samples judged several at a time (judgeBatch: judge()'s judgements)
    auto judgedAll = [&](const std::vector<Sample>& samples) {
      std::vector<vectors::BrdfInput> in(samples.size());
      std::vector<float> dev(3 * samples.size());
      for (size_t i = 0; i < samples.size(); ++i) {
        in[i] = samples[i].input;
        for (int c = 0; c < 3; ++c) dev[3 * i + c] = samples[i].device[c];
      }
      std::vector<Judgement> out(samples.size());
      judgeBatch(setup, in, dev.data(), 3, out.data());
      return out;
    };
    const std::vector<Judgement> failing = judgedAll(r.failSamples), passing = judgedAll(r.passSamples);
    for (size_t i = 0; i < r.failSamples.size(); ++i) {
      const auto& f = r.failSamples[i];
      const Judgement& j = failing[i];
      if (noEvidence(j)) {
        ++s.noEvidence;
        continue;
      }
      ++s.failures;
      if (j.verdict != Verdict::fail) {
        ++s.failuresExplained;
        ++per[f.category];
      }
    }
    for (const Judgement& j : passing) {
      ++s.passing;
      // a passing vector is kept unless the neighbour contradicts it (no evidence is no contradiction)
      s.passingKept += j.verdict != Verdict::fail;
    }
    s.explainedPerCategory.assign(per.begin(), per.end());
  });
  // Best: most failures explained, then most passing vectors kept.
  // Failures it cannot judge lower its score by their share.
  auto score = [](const NeighbourScore& s) {
    const double kept = s.passing ? double(s.passingKept) / double(s.passing) : 1.0;
    const double judged = double(s.failures) / double(std::max<uint64_t>(s.failures + s.noEvidence, 1));
    return std::pair{double(s.failuresExplained) / double(std::max<uint64_t>(s.failures, 1)) * kept * judged, kept};
  };
  std::stable_sort(scores.begin(), scores.end(), [&](const auto& a, const auto& b) { return score(a) > score(b); });
  e.ranked = std::move(scores);
  const auto& best = e.ranked.front();
  // explained: every failure it can judge, and it can judge most
  e.explained =
      best.failuresExplained == best.failures && best.passingKept == best.passing && best.failures > best.noEvidence;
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
    return fmt::format(
        "{}: {} of {} failures pass ({}){}, {} of {} passing vectors still pass", s.change, s.failuresExplained,
        s.failures, cats.empty() ? "none" : cats,
        s.noEvidence ? fmt::format(", {} it cannot judge (its interval admits anything)", s.noEvidence) : "",
        s.passingKept, s.passing);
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
