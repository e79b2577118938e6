#include "conformance/recommend/recommend.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "conformance/check/check.h"
#include "conformance/judge/claims.h"
#include "conformance/kernel/scene_kernel.h"
#include "gen/specialize.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen::recommend {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

const conformance::Claim* claimNamed(const conformance::Claims& c, std::string_view name) {
  if (name == "non-negative") return &c.nonNegative;
  if (name == "reciprocal") return &c.reciprocal;
  if (name == "normalized-d") return &c.normalizedD;
  if (name == "weak-furnace") return &c.weakFurnace;
  if (name == "energy-bounded") return &c.energyBounded;
  return nullptr;
}

std::string presetName(const VariantKey& key) {
  for (const Preset& p : presets())
    if (presetKey(p.name) == key) return std::string(p.name);
  return "";
}

// The light units of a variant (compare's findings): "" when radiometric, else compare's line.
std::string unitsOf(const VariantKey& resolved) {
  const compare::Findings f = compare::findingsOf(compare::referenceModel(resolved), &resolved);
  return std::fabs(f.diffuseScale - 1) > 0.1 ? f.units : "";
}

// A miss's severity for "the closest": the worst ratio, then the worst value.
const Miss* worstMiss(const Candidate& c) { return c.misses.empty() ? nullptr : &c.misses.front(); }

class KeySearch {
 public:
  KeySearch(const RecommendRequest& req, const Domain& domain, const Domain& subset)
      : req_(req),
        format_(ref::formatOf(req.precision)),
        truth_(domain.records, domain.category, domain.categories, format_),
        subsetTruth_(subset.records, subset.category, subset.categories, format_) {}

  // The key's model error (on the subset, or the whole domain), claims and, when within the
  // budget, its static cost. Memoized by key; a later whole-domain call re-measures.
  Candidate& examine(const VariantKey& key, bool wholeDomain) {
    const std::string k = key.str();
    auto it = seen_.find(k);
    if (it != seen_.end() && (it->second.wholeDomain || !wholeDomain)) return it->second;
    Candidate& c = seen_[k];
    if (it == seen_.end()) order_.push_back(k);
    c.key = key;
    c.label = presetName(key);
    c.wholeDomain = wholeDomain;
    const VariantKey resolved = resolvedFor(key, req_.precision);
    c.model = compare::measureModelError(compare::referenceModel(resolved), wholeDomain ? truth_ : subsetTruth_);
    c.misses = misses(req_.budget, c.model);
    c.modelNonFinite = 0;
    c.modelNonFiniteWhere.clear();
    for (const auto& s : c.model.total)
      if (s.category != "all" && s.nonFinite) {
        c.modelNonFinite += s.nonFinite;
        c.modelNonFiniteWhere +=
            fmt::format("{}{} {}", c.modelNonFiniteWhere.empty() ? "" : ", ", s.category, s.nonFinite);
      }
    if (c.units.empty()) c.units = unitsOf(resolved);
    const conformance::Claims claims = conformance::claimsOf(resolved);
    std::string lacking;
    for (const std::string& p : req_.keep)
      if (const auto* claim = claimNamed(claims, p); claim && !claim->claimed)
        lacking += fmt::format("{}does not claim {} ({})", lacking.empty() ? "" : "; ", p, claim->why);
    if (!lacking.empty()) {
      c.status = Status::lacksClaim;
      c.reason = lacking;
    } else if (!c.misses.empty()) {
      c.status = Status::overBudget;
      c.reason = fmt::format("over budget: {}{}", c.misses.front().str(),
                             c.misses.size() > 1 ? fmt::format(" (and {} more)", c.misses.size() - 1) : "");
      if (!c.units.empty()) c.reason += "; measured in its own units: " + c.units;
    } else {
      c.status = Status::costlier;
      c.reason.clear();
    }
    // The cost of every key within the budget, and of every key measured on the whole domain (the
    // baseline's cost is reported even when it misses the budget).
    if ((c.status == Status::costlier || wholeDomain) && !c.counts) {
      try {
        c.counts = staticCounts(key);
        c.cost = weightedCost(*c.counts);
      } catch (const std::exception& e) {
        c.status = Status::invalid;
        c.reason =
            fmt::format("cannot be emitted or compiled for {} {}: {}", name(req_.lang), name(req_.precision), e.what());
      }
    }
    return c;
  }

  bool eligible(const Candidate& c) const { return c.status == Status::costlier && c.counts.has_value(); }

  // Coordinate descent from `start` (identify's idea): each round, every one-axis neighbour is
  // examined on the subset; the cheapest eligible one is taken when it costs less than the
  // current key, or, while the current key misses the budget, the one that misses it least.
  void descend(const VariantKey& start) {
    VariantKey current = start;
    for (int round = 0; round < 4; ++round) {
      const Candidate cur = examine(current, false);
      std::optional<VariantKey> next;
      double bestCost = eligible(cur) ? cur.cost : INFINITY;
      const Miss* bestMiss = eligible(cur) ? nullptr : worstMiss(cur);
      bool bestEligible = eligible(cur);
      for (const auto& a : axes())
        for (const std::string& v : axisValues(a.axis)) {
          if (v == current[a.axis].value) continue;
          const auto k = withAxisValue(current, a.axis, v);
          if (!k) continue;
          const Candidate& c = examine(*k, false);
          if (eligible(c)) {
            if (!bestEligible || c.cost < bestCost) {
              next = *k;
              bestCost = c.cost;
              bestEligible = true;
            }
          } else if (!bestEligible && c.status == Status::overBudget && (!bestMiss || worse(*bestMiss, c.misses[0]))) {
            next = *k;
            bestMiss = &c.misses[0];
          }
        }
      if (!next) break;
      current = *next;
    }
  }

  InstructionCounts staticCounts(const VariantKey& key) {
    if (req_.scene) {
      Scene s = *req_.scene;
      s.key = key;
      s.presetName = presetName(key);
      return conformance::sceneKernelCost(s, emitScene(s, req_.lang, req_.precision, true));
    }
    return compare::staticCost(compare::variantOf(key, "candidate"), req_.lang, req_.precision, 1).counts;
  }

  std::vector<Candidate*> all() {
    std::vector<Candidate*> out;
    for (const auto& k : order_) out.push_back(&seen_.at(k));
    return out;
  }
  size_t size() const { return seen_.size(); }

 private:
  const RecommendRequest& req_;
  ref::Format format_;
  compare::TruthTable truth_, subsetTruth_;
  std::map<std::string, Candidate> seen_;
  std::vector<std::string> order_;
};

// The axes whose values compute a local of brdf_direct (its slot, as unstableTerm names it), where
// an overflow there can be blamed on them: D and what feeds it, V or G, the specular that is their
// product, F, the diffuse lobe. `h` and the dots are every key's, blamed on none.
std::vector<Axis> axesOf(std::string_view term) {
  const std::vector<Axis> d = {Axis::ndf, Axis::remap, Axis::clamp, Axis::dclamp};
  const std::vector<Axis> v = {Axis::g, Axis::denom, Axis::ndotv, Axis::vclamp};
  if (term == "D" || term == "r" || term == "alpha" || term == "a2") return d;
  if (term == "V" || term == "G") return v;
  if (term == "spec") {
    std::vector<Axis> both = d;
    both.insert(both.end(), v.begin(), v.end());
    return both;
  }
  if (term == "F" || term == "f90") return {Axis::fresnel, Axis::f90};
  if (term == "Fd" || term == "diffuse") return {Axis::diffuse, Axis::split};
  if (term == "NdotV") return {Axis::ndotv};
  return {};
}

// An unstable key with whose values on the axes of one overflowing term `c` agrees: `c` computes that
// term as it does and overflows the same way. Returns the key and the group.
std::pair<const Candidate*, const std::vector<Axis>*> lookAlike(const Candidate& c,
                                                                const std::vector<const Candidate*>& unstable) {
  for (const Candidate* u : unstable)
    for (const auto& group : u->culprits) {
      bool same = true;
      for (Axis a : group) same = same && c.key[a] == u->key[a];
      if (same) return {u, &group};
    }
  return {nullptr, nullptr};
}

// check's judge on the domain's vectors (the generic include), and for a scene its specialized
// include on records of the scene: stability and conformance.
void runOnDevice(Candidate& c, const RecommendRequest& req, const Domain& domain, backends::Backend& backend) {
  c.onDevice = true;
  conformance::CheckRequest check;
  check.key = c.key;
  check.label = c.label.empty() ? "candidate" : c.label;
  check.lang = req.lang;
  check.precision = req.precision;
  check.selection.categories = domain.categories;
  check.requireStable = true;
  conformance::PathRun run(check, backend);
  std::vector<float> out(domain.records.size() * vectors::kOutputFloats);
  constexpr size_t kChunk = 1 << 14;
  for (size_t first = 0; first < domain.records.size(); first += kChunk) {
    const size_t n = std::min(kChunk, domain.records.size() - first);
    run.process(std::span(domain.records).subspan(first, n), std::span(domain.category).subspan(first, n),
                std::span(out).subspan(first * vectors::kOutputFloats, n * vectors::kOutputFloats));
  }
  const conformance::CheckResult r = run.finish();
  c.deviceVectors = r.total.vectors;
  c.unstable = r.total.unstable;
  c.deviceNonFinite = r.total.deviceNonFinite;
  c.fail = r.total.fail;
  for (const auto& t : r.categories)
    if (t.unstable) {
      std::string terms;
      for (const auto& [term, n] : t.unstableTerms) {
        terms += fmt::format("{}{} {}", terms.empty() ? "" : ", ", term, n);
        const std::vector<Axis> group = axesOf(term.substr(0, term.find(' ')));
        if (!group.empty() && std::find(c.culprits.begin(), c.culprits.end(), group) == c.culprits.end())
          c.culprits.push_back(group);
      }
      c.unstableWhere += fmt::format("{}{} {} ({})", c.unstableWhere.empty() ? "" : "; ", t.category, t.unstable,
                                     terms.empty() ? "?" : terms);
    }
  if (req.scene) {
    Scene s = *req.scene;
    s.key = c.key;
    s.presetName = c.label;
    const SceneInclude inc = emitScene(s, req.lang, req.precision, true);
    const uint64_t n = std::max<uint64_t>(256, std::min<uint64_t>(req.vectors, 4096));
    const std::vector<float> records = conformance::sceneRecords(s, req.precision, n, req.seed);
    const std::vector<float> device = conformance::runScene(backend, s, inc, records);
    const uint32_t stride = conformance::sceneRecordFloats(s);
    c.sceneVectors = n;
    for (uint64_t i = 0; i < n; ++i) {
      const auto j = conformance::judgeScene(s, inc.key, req.precision, &records[i * stride], &device[i * 3]);
      c.sceneFail += j.verdict == conformance::Verdict::fail;
      c.sceneNonFinite += j.deviceNonFinite && !j.modelNonFinite;
    }
  }
  // check's stability: NaN/inf where the model is finite. Where the model itself is not (h =
  // normalize(0) on the `opposite` vectors, the lecture's 0/0 at n.v = n.l = 0) it is the formula's,
  // reported as the model's (Candidate::modelNonFinite), not the device's.
  if (c.unstable || c.sceneNonFinite) {
    c.status = Status::unstable;
    c.reason = c.unstable ? fmt::format(
                                "unstable in {}: NaN/inf on the device where the model is finite on {} of {} "
                                "vectors: {}",
                                name(req.precision), c.unstable, c.deviceVectors, c.unstableWhere)
                          : fmt::format("its specialized include is NaN/inf on {} of {} scene records",
                                        c.sceneNonFinite, c.sceneVectors);
  } else if (c.fail || c.sceneFail) {
    c.status = Status::notConformant;
    c.reason = fmt::format(
        "not conformant on the device: {} of {} vectors fail the interval model{}", c.fail, c.deviceVectors,
        req.scene ? fmt::format(", its specialized include {} of {} records", c.sceneFail, c.sceneVectors) : "");
  }
}

}  // namespace

const std::vector<std::string>& propertyNames() {
  static const std::vector<std::string> names = {"non-negative", "reciprocal", "normalized-d", "weak-furnace",
                                                 "energy-bounded"};
  return names;
}

double weightedCost(const InstructionCounts& c) {
  return c.arithmetic + c.branch + 4.0 * c.transcendental + 3.0 * c.division;
}

std::string_view name(Status s) {
  switch (s) {
    case Status::recommended: return "recommended";
    case Status::costlier: return "costlier";
    case Status::overBudget: return "over budget";
    case Status::lacksClaim: return "lacks a claim";
    case Status::unstable: return "unstable";
    case Status::notConformant: return "not conformant";
    case Status::invalid: return "invalid";
  }
  return "";
}

void validate(const RecommendRequest& req) {
  if (req.budget.bounds.empty())
    throw UserError("recommend needs --budget METRIC:BOUND (e.g. --budget p99-rel:0.05; docs/recommend.md)");
  for (const std::string& p : req.keep)
    if (std::find(propertyNames().begin(), propertyNames().end(), p) == propertyNames().end()) {
      std::string names;
      for (const auto& n : propertyNames()) names += (names.empty() ? "" : ", ") + n;
      throw UserError(fmt::format("--keep '{}': unknown property; properties are: {}", p, names));
    }
  // max-abs is radiance in radiometric units; a preset without the 1/pi on its diffuse (the
  // lecture's convention) has no radiance in those units to bound.
  if (req.budget.absolute()) {
    const VariantKey key = req.scene ? req.scene->key : presetKey(req.preset);
    const std::string units = unitsOf(resolvedFor(key, req.precision));
    if (!units.empty()) {
      const std::string where = req.scene
                                    ? fmt::format("{}:{}: {} '{}'", req.scene->path, req.scene->variantLine,
                                                  req.scene->presetName.empty() ? "variant" : "preset",
                                                  req.scene->presetName.empty() ? key.str() : req.scene->presetName)
                                    : fmt::format("--preset {}", req.preset);
      throw UserError(
          fmt::format("{}: a max-abs budget is radiance in radiometric units, which this variant does not "
                      "compute ({}); use p99-rel or mean-rel, or a radiometric preset",
                      where, units));
    }
  }
}

RecommendResult recommend(const RecommendRequest& req, backends::Backend& backend,
                          const compare::ProgressFn& progress) {
  validate(req);
  if (req.precision == Precision::fp16 && !backend.device().shaderFloat16)
    throw UserError(
        fmt::format("device '{}' has no 16-bit arithmetic (shaderFloat16); use another --device or "
                    "--precision fp32",
                    backend.device().name));
  auto report = [&](const std::string& phase, uint64_t done, uint64_t total) {
    if (progress) progress(phase, done, total);
  };
  const auto t0 = Clock::now();
  RecommendResult r;
  r.device = backend.device();
  r.lang = std::string(name(req.lang));
  r.precision = std::string(name(req.precision));
  r.budget = req.budget;
  r.keep = req.keep;
  r.search = req.search;
  r.rank = req.rank;
  const VariantKey baseline = req.scene ? req.scene->key : presetKey(req.preset);
  r.baseline = req.scene ? (req.scene->presetName.empty() ? baseline.str() : req.scene->presetName) : req.preset;
  r.target = req.scene ? req.scene->path : "preset " + req.preset;

  const Domain domain = req.scene ? sceneDomain(*req.scene, req.precision, req.vectors, req.seed, req.stiff)
                                  : contractDomain(req.precision, req.vectors, req.seed, req.stiff);
  // The search scores keys on a subset of the draws, where the budget holds; the whole domain
  // (the stiff categories too, reported) is measured for the finalists and runs on the device.
  const Domain subset = subsetOf(draws(domain), req.subset);
  r.domain = domain.description;
  r.domainVectors = domain.records.size();
  r.subsetVectors = subset.records.size();
  report("ground truth", 0, 1);
  KeySearch search(req, domain, subset);

  // 1. Candidates: the given keys, the presets, or the axes search from every preset.
  std::vector<VariantKey> starts = req.candidates;
  if (starts.empty())
    for (const Preset& p : presets()) starts.push_back(presetKey(p.name));
  starts.push_back(baseline);
  if (req.search == Search::axes && req.candidates.empty()) {
    for (size_t i = 0; i < starts.size(); ++i) {
      report("search", i, starts.size());
      search.descend(starts[i]);
    }
  }
  // 2. The whole domain and the device, cheapest first: the starting points are measured on the
  //    whole domain; then each key within the budget (on the subset, then on the whole domain) runs
  //    on the device until one is stable and conformant (with --rank device: four, to be timed),
  //    or kMaxDeviceRuns ran.
  for (const auto& k : starts) search.examine(k, true);
  // Cheapest first; at the same cost, the one nearer the ground truth.
  auto cheaper = [](const Candidate* a, const Candidate* b) {
    if (a->cost != b->cost) return a->cost < b->cost;
    return drawsMeanError(a->model) < drawsMeanError(b->model);
  };
  std::vector<Candidate*> pool;
  for (Candidate* c : search.all())
    if (search.eligible(*c)) pool.push_back(c);
  std::stable_sort(pool.begin(), pool.end(), cheaper);
  // Each device run is a check of the domain (0.1-0.6 s on lavapipe): 64 bound the time an fp16
  // target takes when every cheap key overflows somewhere (fp16 GGX's denominator squared
  // underflows at D's peak for r < 0.3; Hammon's V divides by an n.l that fp16 flushes to 0).
  constexpr size_t kMaxDeviceRuns = 64;
  double deviceSeconds = 0;
  std::vector<Candidate*> passing;
  const size_t wanted = req.rank == RankBy::device ? 4 : 1;
  std::vector<const Candidate*> unstable;
  std::map<Candidate*, std::pair<const Candidate*, const std::vector<Axis>*>> skipped;
  for (Candidate* c : pool) {
    if (passing.size() >= wanted || r.onDevice >= kMaxDeviceRuns) break;
    if (!search.eligible(search.examine(c->key, true))) continue;
    // A key with the values of an unstable key on the axes its overflow came from would overflow
    // alike: it is passed over unrun, naming that key, so the device's runs go to other values.
    if (const auto like = lookAlike(*c, unstable); like.first) {
      skipped[c] = like;
      continue;
    }
    report("device: stability and conformance", r.onDevice, kMaxDeviceRuns);
    const auto d = Clock::now();
    runOnDevice(*c, req, domain, backend);
    deviceSeconds += secondsSince(d);
    ++r.onDevice;
    if (c->status == Status::costlier) passing.push_back(c);
    if (c->status == Status::unstable) unstable.push_back(c);
  }
  for (const auto& [c, like] : skipped) {
    const auto& [u, group] = like;
    std::string axesText;
    for (Axis a : *group)
      axesText += fmt::format("{}{}={}", axesText.empty() ? "" : ",", info(a).name, c->key[a].value);
    c->status = Status::unstable;
    c->reason = fmt::format("not run on the device: it shares {} with {}, unstable there ({})", axesText, u->name(),
                            u->unstableWhere);
  }
  r.keysExamined = search.size();
  std::vector<Candidate*> eligible;
  for (Candidate* c : search.all())
    if (c->wholeDomain && search.eligible(*c)) eligible.push_back(c);
  std::stable_sort(eligible.begin(), eligible.end(), cheaper);
  r.searchSeconds = secondsSince(t0) - deviceSeconds;
  const auto d0 = Clock::now();

  // 4. Run time: compare's interleaved rounds over the passing candidates, the next cheapest
  //    eligible ones (to say how much slower they are) and the baseline.
  if (req.rounds > 0 && !passing.empty()) {
    std::vector<Candidate*> timed = passing;
    for (Candidate* c : eligible)
      if (timed.size() < passing.size() + 2 && std::find(timed.begin(), timed.end(), c) == timed.end() &&
          c->status == Status::costlier)
        timed.push_back(c);
    compare::CompareRequest creq;
    creq.variants.push_back(compare::variantOf(baseline, "baseline"));
    for (Candidate* c : timed) creq.variants.push_back(compare::variantOf(c->key, ""));
    creq.variants = compare::uniqueVariants(std::move(creq.variants));
    creq.baseline = creq.variants.front().label;
    creq.lang = req.lang;
    creq.precision = req.precision;
    creq.implementation = false;
    creq.rounds = req.rounds;
    creq.compileRepeats = 1;
    creq.selection.categories = {vectors::categoryIndex("random")};
    creq.selection.randomCount = 256;  // compare's own model error, unused here: the least it takes
    const compare::CompareResult cr = compare::runCompare(
        creq, backend, [&](const std::string& phase, uint64_t d, uint64_t t) { report("timing: " + phase, d, t); });
    r.timed = true;
    r.rounds = cr.rounds;
    r.roundsAgreeing = cr.roundsAgreeing;
    r.pairsAgreeing = cr.pairsAgreeing;
    for (const auto& v : cr.variants)
      for (Candidate* c : search.all())
        if (c->key == v.variant.key) c->timing = v.timing;
  }
  r.deviceSeconds = deviceSeconds + secondsSince(d0);

  // 5. The winner: the cheapest passing one by the ranked cost.
  Candidate* winner = nullptr;
  for (Candidate* c : passing) {
    const bool byDevice = req.rank == RankBy::device && c->timing && winner && winner->timing;
    if (!winner || (byDevice ? c->timing->relative < winner->timing->relative : false)) winner = c;
  }
  std::vector<Candidate*> all = search.all();
  if (winner) {
    winner->status = Status::recommended;
    winner->reason = "";
    for (Candidate* c : all) {
      if (c == winner || c->status != Status::costlier) continue;
      const bool byDevice = req.rank == RankBy::device && c->timing && winner->timing;
      const std::string device = c->timing     ? fmt::format(", device time {:.3g}x the baseline", c->timing->relative)
                                 : c->onDevice ? ""
                                               : "; not run on the device";
      if (byDevice)
        c->reason = fmt::format("slower on the device: {:.3g}x the baseline against the winner's {:.3g}x",
                                c->timing->relative, winner->timing->relative);
      else if (c->cost == winner->cost)
        c->reason = fmt::format(
            "as cheap (static cost {:.0f}), ranked after it by the mean relative error on the draws ({:.4g} "
            "against {:.4g}){}",
            c->cost, drawsMeanError(c->model), drawsMeanError(winner->model), device);
      else
        c->reason = fmt::format("costlier: static cost {:.0f} against the winner's {:.0f} (+{:.0f} %){}", c->cost,
                                winner->cost, 100 * (c->cost / winner->cost - 1), device);
    }
  } else {
    for (Candidate* c : all)
      if (c->status == Status::costlier && c->reason.empty())
        c->reason = c->wholeDomain ? "in budget, not run on the device" : "in budget on the subset only";
  }

  // Order: the winner, the other in-budget ones by cost, then the rest, closest to the budget first.
  auto rankOf = [](const Candidate* c) {
    switch (c->status) {
      case Status::recommended: return 0;
      case Status::costlier: return 1;
      case Status::unstable:
      case Status::notConformant: return 2;
      case Status::overBudget: return 3;
      default: return 4;
    }
  };
  std::stable_sort(all.begin(), all.end(), [&](const Candidate* a, const Candidate* b) {
    if (rankOf(a) != rankOf(b)) return rankOf(a) < rankOf(b);
    if (a->wholeDomain != b->wholeDomain) return a->wholeDomain;
    if (rankOf(a) <= 2) return cheaper(a, b);
    if (rankOf(a) == 3) return worse(b->misses.front(), a->misses.front());
    return false;
  });
  for (Candidate* c : all) r.candidates.push_back(*c);
  if (winner) r.winner = 0;
  for (size_t i = 0; i < r.candidates.size(); ++i)
    if (r.candidates[i].key == baseline) r.baselineIndex = i;

  // The Pareto front of (static cost, mean relative error of the whole domain) over the keys
  // measured on the whole domain (compare's paretoFront).
  std::vector<std::pair<double, double>> points;
  std::vector<size_t> which;
  for (size_t i = 0; i < r.candidates.size(); ++i) {
    const Candidate& c = r.candidates[i];
    // The front of the keys within the budget that the device did not veto.
    if (!c.wholeDomain || !c.counts || (c.status != Status::recommended && c.status != Status::costlier)) continue;
    points.emplace_back(c.cost, drawsMeanError(c.model));
    which.push_back(i);
  }
  for (size_t i : compare::paretoFront(points)) r.candidates[which[i]].pareto = true;

  if (!winner) {
    const Candidate* closest = nullptr;
    for (const Candidate& c : r.candidates)
      if (c.wholeDomain && (c.status == Status::unstable || c.status == Status::notConformant) && !closest)
        closest = &c;
    if (!closest)
      for (const Candidate& c : r.candidates)
        if (c.wholeDomain && c.status == Status::overBudget && (!closest || worse(closest->misses[0], c.misses[0])))
          closest = &c;
    r.closest = closest ? fmt::format("{}: {}", closest->name(), closest->reason) : "no candidate could be measured";
  }
  r.validKeys = countValidKeys();
  r.wallSeconds = secondsSince(t0);
  return r;
}

}  // namespace brdfgen::recommend
