#include "conformance/check/identify.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "conformance/kernel/kernel.h"
#include "conformance/parallel.h"
#include "model/error.h"
#include "model/precision.h"
#include "model/presets.h"

namespace brdfgen::conformance {
namespace {

// A vector on which the key's model is non-finite or its interval unbounded (score's tally).
constexpr uint8_t kNoEvidence = 0xff;

struct Captured {
  std::vector<vectors::BrdfInput> inputs;
  std::vector<float> outputs;  // 3 per vector
  std::vector<uint8_t> category;
};

// Judges `key` on the vectors `which` (indices into cap): how many it admits with bounded
// intervals, how many give it no evidence (unbounded), how many it fails.
KeyScore score(const VariantKey& key, Precision precision, const Captured& cap, const std::vector<size_t>& which,
               bool workflowF0) {
  const ref::Format format = ref::formatOf(precision);
  const VariantKey resolved = resolvedFor(key, precision);
  const JudgeSetup setup = judgeSetup(resolved, format, /*equivalentSpellings=*/true, workflowF0);
  std::vector<uint8_t> verdict(which.size());
  std::vector<double> distance(which.size());
  // in blocks gathered from `which`, so that judgeBatch can take four vectors at a time
  constexpr size_t kBlock = 64;
  parallelFor((which.size() + kBlock - 1) / kBlock, [&](size_t b) {
    const size_t first = b * kBlock, count = std::min(kBlock, which.size() - first);
    std::array<vectors::BrdfInput, kBlock> in;
    std::array<float, 3 * kBlock> out{};
    std::array<Judgement, kBlock> judged;
    for (size_t c = 0; c < count; ++c) {
      const size_t i = which[first + c];
      in[c] = cap.inputs[i];
      std::copy_n(&cap.outputs[i * 3], 3, &out[3 * c]);
    }
    judgeBatch(setup, {in.data(), count}, out.data(), 3, judged.data());
    for (size_t c = 0; c < count; ++c) {
      const Judgement& j = judged[c];
      verdict[first + c] = admitsAnything(j) ? kNoEvidence : static_cast<uint8_t>(j.verdict);
      distance[first + c] = std::isfinite(j.relError) ? std::min(j.relError, 1.0) : (j.modelNonFinite ? 0.0 : 1.0);
    }
  });
  KeyScore s;
  s.key = key;
  std::map<std::string, uint64_t> fails;
  for (size_t k = 0; k < which.size(); ++k) {
    s.modelDistance += distance[k];
    ++s.vectors;
    if (verdict[k] == kNoEvidence) {
      ++s.unbounded;
      continue;
    }
    const auto v = static_cast<Verdict>(verdict[k]);
    if (v != Verdict::fail) ++s.admitted;
    if (v == Verdict::warn) ++s.warn;
    if (v == Verdict::fail) {
      ++s.fail;
      ++fails[std::string(vectors::categories()[cap.category[which[k]]].name)];
    }
  }
  s.failsPerCategory.assign(fails.begin(), fails.end());
  return s;
}

// What the search (step 3 of identify) compares of a key: its counts on the pruning subset.
struct SubsetTally {
  VariantKey key;
  uint64_t admitted = 0, fail = 0;
  // Every subset vector judged; otherwise the key was stopped, admitted is a lower bound and
  // reach (admitted plus the vectors not judged, `rest`) an upper bound of what it admits.
  bool complete = true;
  uint64_t reach = 0;
  std::vector<uint32_t> rest;
};

// Judges keys on the pruning subset, the vectors the keys before it did not admit first (where
// keys part), a few at a time, and stops a key once the vectors it admitted plus those not yet
// judged are at most `floor`: the search cannot take such a key (identify says where the floor
// comes from), and the rest of its judgements would change nothing.
class SubsetJudge {
 public:
  SubsetJudge(const Captured& cap, const std::vector<size_t>& subset, Precision precision, bool workflowF0)
      : cap_(cap), subset_(subset), precision_(precision), workflowF0_(workflowF0), misses_(subset.size(), 0) {}

  SubsetTally score(const VariantKey& key, std::optional<uint64_t> floor) {
    std::vector<uint32_t> order(subset_.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return misses_[a] > misses_[b]; });
    SubsetTally t{key};
    judge(t, order, floor);
    return t;
  }
  // A stopped key judged on the rest of the subset.
  void finish(SubsetTally& t) {
    const std::vector<uint32_t> rest = std::move(t.rest);
    t.complete = true;
    t.reach = 0;
    judge(t, rest, std::nullopt);
  }
  uint64_t judgements() const { return judgements_; }

 private:
  void judge(SubsetTally& t, const std::vector<uint32_t>& order, std::optional<uint64_t> floor) {
    const JudgeSetup setup = judgeSetup(resolvedFor(t.key, precision_), ref::formatOf(precision_),
                                        /*equivalentSpellings=*/true, workflowF0_);
    std::vector<uint8_t> verdict;
    size_t judged = 0;
    while (judged < order.size()) {
      // a key is stopped no sooner than it has missed `need` more vectors: judged that many at a
      // time (or kFewest, split into blocks over the cores), it is stopped as soon as it can be
      const size_t left = order.size() - judged;
      if (floor && t.admitted + left <= *floor) {
        t.complete = false;
        t.reach = t.admitted + left;
        t.rest.assign(order.begin() + static_cast<std::ptrdiff_t>(judged), order.end());
        break;
      }
      const size_t need = floor ? static_cast<size_t>(t.admitted + left - *floor) : left;
      const size_t count = std::min(left, std::max(need, kFewest));
      verdict.assign(count, 0);
      parallelFor((count + kBlock - 1) / kBlock, [&](size_t b) {
        const size_t first = b * kBlock, n = std::min(kBlock, count - first);
        std::array<vectors::BrdfInput, kBlock> in;
        std::array<float, 3 * kBlock> out{};
        std::array<Judgement, kBlock> j;
        for (size_t c = 0; c < n; ++c) {
          const size_t i = subset_[order[judged + first + c]];
          in[c] = cap_.inputs[i];
          std::copy_n(&cap_.outputs[i * 3], 3, &out[3 * c]);
        }
        judgeBatch(setup, {in.data(), n}, out.data(), 3, j.data());
        for (size_t c = 0; c < n; ++c)
          verdict[first + c] = admitsAnything(j[c]) ? kNoEvidence : static_cast<uint8_t>(j[c].verdict);
      });
      for (size_t c = 0; c < count; ++c) {
        const uint8_t v = verdict[c];
        if (v == kNoEvidence || v == static_cast<uint8_t>(Verdict::fail)) ++misses_[order[judged + c]];
        if (v == kNoEvidence) continue;
        ++(v == static_cast<uint8_t>(Verdict::fail) ? t.fail : t.admitted);
      }
      judged += count;
    }
    judgements_ += judged;
  }

  // Two blocks per core of a 2-core machine at the least: a key that fails every vector where the
  // descent's best admits all is stopped after 32.
  static constexpr size_t kBlock = 8, kFewest = 32;
  const Captured& cap_;
  const std::vector<size_t>& subset_;
  Precision precision_;
  bool workflowF0_;
  std::vector<uint32_t> misses_;  // per subset vector: the keys judged on it that did not admit it
  uint64_t judgements_ = 0;
};

// The family of a key's D: the GGX spellings are one family (ggx-urp is GGX in other units).
std::string_view ndfFamily(const VariantKey& k) {
  const std::string& v = k[Axis::ndf].value;
  return v.rfind("ggx", 0) == 0 ? std::string_view("ggx") : std::string_view(v);
}

// Where a key's failures lie when one input bounds them: "the failing vectors all have roughness <
// 0.089" when every failing vector has the input on one side of a threshold that at least half of
// the admitted vectors are beyond. Empty when no input separates them so.
std::string describeResidue(const KeyScore& s, const Captured& cap, const std::vector<size_t>& which,
                            Precision precision, bool workflowF0) {
  if (s.fail == 0) return "";
  const JudgeSetup setup =
      judgeSetup(resolvedFor(s.key, precision), ref::formatOf(precision), /*equivalentSpellings=*/true, workflowF0);
  struct Feature {
    const char* name;
    double (*of)(const vectors::BrdfInput&);
  };
  static const Feature features[] = {
      {"roughness", [](const vectors::BrdfInput& x) { return double(x.roughness); }},
      {"metalness", [](const vectors::BrdfInput& x) { return double(x.metalness); }},
      {"n.v",
       [](const vectors::BrdfInput& x) {
         return double(x.n[0]) * x.v[0] + double(x.n[1]) * x.v[1] + double(x.n[2]) * x.v[2];
       }},
      {"n.l",
       [](const vectors::BrdfInput& x) {
         return double(x.n[0]) * x.l[0] + double(x.n[1]) * x.l[1] + double(x.n[2]) * x.l[2];
       }},
  };
  std::vector<vectors::BrdfInput> in;
  std::vector<float> out;
  for (size_t i : which) {
    in.push_back(cap.inputs[i]);
    out.insert(out.end(), &cap.outputs[i * 3], &cap.outputs[i * 3 + 3]);
  }
  std::vector<Judgement> judged(in.size());
  judgeBatch(setup, in, out.data(), 3, judged.data());
  std::vector<std::array<double, 4>> failing, admitted;
  for (size_t k = 0; k < which.size(); ++k) {
    const size_t i = which[k];
    const Judgement& j = judged[k];
    if (admitsAnything(j)) continue;
    std::array<double, 4> f{};
    for (size_t k = 0; k < 4; ++k) f[k] = features[k].of(cap.inputs[i]);
    (j.verdict == Verdict::fail ? failing : admitted).push_back(f);
  }
  if (failing.empty() || admitted.empty()) return "";
  std::string best;
  double bestShare = 0.5;
  for (size_t k = 0; k < 4; ++k) {
    double lo = failing[0][k], hi = failing[0][k];
    for (const auto& f : failing) lo = std::min(lo, f[k]), hi = std::max(hi, f[k]);
    size_t above = 0, below = 0;
    for (const auto& a : admitted) above += a[k] > hi, below += a[k] < lo;
    const double shareAbove = double(above) / double(admitted.size()),
                 shareBelow = double(below) / double(admitted.size());
    if (shareAbove > bestShare) {
      bestShare = shareAbove;
      best = fmt::format("the failing vectors all have {} <= {:.3g}", features[k].name, hi);
    }
    if (shareBelow > bestShare) {
      bestShare = shareBelow;
      best = fmt::format("the failing vectors all have {} >= {:.3g}", features[k].name, lo);
    }
  }
  return best;
}

// Whether the include ignores f0: the same vectors run again with every f0 channel replaced by
// 1 - f0 (another value of the contract's domain, rounded to the format) give the same outputs bit
// for bit (NaN payloads aside). A vector whose specular lobe is zero (light or view below the
// surface) would not tell; the random vectors are most of the selection and have a lobe.
template <class Run>
bool ignoresF0(const std::vector<vectors::BrdfInput>& in, const std::vector<float>& out, Run&& run,
               ref::Format format) {
  std::vector<vectors::BrdfInput> other = in;
  for (auto& x : other) {
    for (float& c : x.f0) c = 1.0f - c;
    x = roundInput(x, format);
  }
  const std::vector<float> again = run(other);
  for (size_t i = 0; i < out.size(); ++i)
    if (!(out[i] == again[i] || (std::isnan(out[i]) && std::isnan(again[i])))) return false;
  return true;
}

}  // namespace

IdentifyResult identify(const IdentifyRequest& req, backends::Backend& backend) {
  IdentifyResult r;
  r.device = backend.device();
  const ref::Format format = ref::formatOf(req.precision);
  // 1. The include once on the device; only in-contract vectors are kept (the search asks
  //    which BRDF the include computes on the contract's domain).
  auto program = backend.load(buildCheckKernel(req.includeText, req.lang, req.precision, Api::vulkan, "identify",
                                               req.origin ? &*req.origin : nullptr));
  Captured cap;
  {
    vectors::VectorStream stream(req.selection);
    std::vector<vectors::BrdfInput> in(stream.total());
    std::vector<uint8_t> cat(stream.total());
    const size_t n = stream.next(in, cat);
    in.resize(n);
    cat.resize(n);
    if (req.inputs == F0Inputs::workflow)
      for (auto& x : in) vectors::applyWorkflow(x);
    for (auto& x : in) x = roundInput(x, format);
    auto run = [&](const std::vector<vectors::BrdfInput>& inputs) {
      std::vector<float> out(n * 3);
      const double ns = program->run(std::span<const float>(&inputs[0].n[0], n * vectors::kInputFloats), out,
                                     static_cast<uint32_t>(n));
      if (ns > 0) r.deviceSeconds += ns * 1e-9;
      return out;
    };
    const std::vector<float> out = run(in);
    r.workflowInputs = req.inputs == F0Inputs::workflow;
    if (req.inputs == F0Inputs::automatic && ignoresF0(in, out, run, format)) {
      // The include derives F0 itself (every engine's metallic workflow does): judging it against
      // an independent f0 would make every key fail. The outputs do not depend on f0, so they are
      // the outputs for the workflow's f0 too.
      r.workflowInputs = true;
      r.inputsNote =
          "the include's outputs do not depend on f0 (the same on every vector with another f0): judged with "
          "workflow inputs, f0 = mix(0.04, albedo, metalness) (--inputs given to judge f0 as an input)";
      for (auto& x : in) {
        vectors::applyWorkflow(x);
        x = roundInput(x, format);
      }
    }
    for (size_t i = 0; i < n; ++i) {
      if (!inContract(in[i], format)) continue;
      cap.inputs.push_back(in[i]);
      cap.category.push_back(cat[i]);
      cap.outputs.insert(cap.outputs.end(), &out[i * 3], &out[i * 3 + 3]);
    }
  }
  r.vectors = cap.inputs.size();
  if (cap.inputs.empty()) throw UserError("identify: no in-contract vector in the selection");
  const auto t0 = std::chrono::steady_clock::now();
  // 2. The pruning subset: evenly spread over the captured vectors (every category).
  std::vector<size_t> all(cap.inputs.size()), subset;
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  const size_t step = std::max<size_t>(1, all.size() / req.subset);
  for (size_t i = 0; i < all.size(); i += step) subset.push_back(i);
  SubsetJudge subsetJudge(cap, subset, req.precision, r.workflowInputs);
  std::set<std::string> examined;
  std::vector<SubsetTally> all_scored;  // every key examined, with its subset score
  auto scored = [&](const VariantKey& k, std::optional<uint64_t> floor) {
    examined.insert(k.str());
    all_scored.push_back(subsetJudge.score(k, req.stopEarly ? floor : std::nullopt));
    return all_scored.back();
  };
  // 3. Coordinate descent from the presets nearest the outputs: every preset is scored on the
  //    subset, and the descent starts from the kStarts best (and every preset tied with the last
  //    of them). With 15 presets a descent from each examined 900-1200 keys (25-40 s); the
  //    presets far from the outputs end where the near ones do, or lower. A key that cannot
  //    admit more than the descent's best is stopped (SubsetJudge): it cannot become the best.
  std::vector<SubsetTally> starts;
  for (const auto& p : presets()) starts.push_back(scored(presetKey(p.name), std::nullopt));
  std::stable_sort(starts.begin(), starts.end(), [](const SubsetTally& a, const SubsetTally& b) {
    return a.admitted != b.admitted ? a.admitted > b.admitted : a.fail < b.fail;
  });
  constexpr size_t kStarts = 3;
  size_t keep = std::min(kStarts, starts.size());
  while (keep < starts.size() && starts[keep].admitted == starts[keep - 1].admitted &&
         starts[keep].fail == starts[keep - 1].fail)
    ++keep;
  starts.resize(keep);
  std::vector<SubsetTally> ends;
  for (SubsetTally& start : starts) {
    SubsetTally best = std::move(start);
    for (int round = 0; round < 4; ++round) {
      bool improved = false;
      for (const auto& a : axes())
        for (const std::string& v : axisValues(a.axis)) {
          if (v == best.key[a.axis].value) continue;
          const auto k = withAxisValue(best.key, a.axis, v);
          if (!k || examined.count(k->str())) continue;
          SubsetTally s = scored(*k, best.admitted);
          if (s.admitted > best.admitted) {
            best = std::move(s);
            improved = true;
          }
        }
      if (!improved) break;
    }
    ends.push_back(std::move(best));
  }
  // 4. The end points and the best keys on the subset (a key the subset ranks a little
  //    lower may fail fewer vectors in all), judged on every vector; fewest failures first,
  //    then the fewest axes away from a preset (the simpler explanation). The best keys are
  //    taken from the front of every examined key sorted by admitted (ties: examined first), a
  //    stopped key placed by its reach: where the entries taken and passed are all complete, a
  //    stopped key's own count would place it behind them too, so they are the same; otherwise
  //    the stopped keys among them are judged on the rest of the subset, and the keys taken again.
  constexpr size_t kMoreFinalists = 12;
  std::vector<VariantKey> finalists;
  for (bool settled = false; !settled;) {
    std::vector<size_t> sorted(all_scored.size());
    std::iota(sorted.begin(), sorted.end(), size_t(0));
    auto placed = [&](size_t i) { return all_scored[i].complete ? all_scored[i].admitted : all_scored[i].reach; };
    std::stable_sort(sorted.begin(), sorted.end(), [&](size_t a, size_t b) { return placed(a) > placed(b); });
    finalists.clear();
    std::set<std::string> seen;
    for (const auto& e : ends)
      if (seen.insert(e.key.str()).second) finalists.push_back(e.key);
    settled = true;
    for (size_t i = 0; i < sorted.size() && finalists.size() < ends.size() + kMoreFinalists; ++i) {
      SubsetTally& t = all_scored[sorted[i]];
      if (!t.complete) {
        subsetJudge.finish(t);
        settled = false;
      }
      if (seen.insert(t.key.str()).second) finalists.push_back(t.key);
    }
  }
  r.subsetJudgements = subsetJudge.judgements();
  auto axesFromPresets = [](const VariantKey& k) {
    size_t fewest = kAxisCount;
    for (const auto& p : presets()) {
      const VariantKey pk = presetKey(p.name);
      size_t d = 0;
      for (const auto& a : axes()) d += !(pk[a.axis] == k[a.axis]);
      fewest = std::min(fewest, d);
    }
    return fewest;
  };
  for (const auto& k : finalists) r.ranked.push_back(score(k, req.precision, cap, all, r.workflowInputs));
  // Most vectors admitted with bounded intervals first (a vector on which the key's model is NaN
  // or inf is no evidence for it: KeyScore::unbounded), then the fewest failures; then the fewest
  // axes away from a preset (the simpler explanation);
  // then, between keys as near a preset, the key whose double model is nearer the outputs
  // (KeyScore::modelDistance in steps of 0.01: rounding noise between equivalent spellings is
  // ~1e-7 per vector, ~1e-3 over 10^4 vectors, while one vector a clamp moves by 10 % is 0.1).
  // The model distance comes last, not before the presets: the double model itself is
  // ill-conditioned at D's peak for tiny roughness (ggx's n.h^2 (a2 - 1) + 1 cancels in double
  // too at r = 1e-4), where it would prefer ggx-lagrange to the equivalent ggx for no reason.
  auto steps = [](const KeyScore& s) { return std::llround(s.modelDistance * 100.0); };
  std::stable_sort(r.ranked.begin(), r.ranked.end(), [&](const KeyScore& a, const KeyScore& b) {
    if (a.admitted != b.admitted) return a.admitted > b.admitted;
    if (a.fail != b.fail) return a.fail < b.fail;
    const size_t da = axesFromPresets(a.key), db = axesFromPresets(b.key);
    if (da != db) return da < db;
    return steps(a) < steps(b);
  });
  r.keysExamined = examined.size();
  // 5. The nearest preset: the fewest axes apart, and between presets as far, the one that
  //    shares the best key's D, V and F families (a filament with Smith's separable G is nearer
  //    filament, one axis away, than gltf, five axes away with the same G).
  const VariantKey& best = r.ranked.front().key;
  std::pair<size_t, size_t> fewest{kAxisCount + 1, 4};
  for (const auto& p : presets()) {
    const VariantKey pk = presetKey(p.name);
    std::vector<std::string> diff;
    for (const auto& a : axes())
      if (!(pk[a.axis] == best[a.axis]))
        diff.push_back(fmt::format("{}={} (preset: {})", a.name, best[a.axis].value, pk[a.axis].value));
    const size_t families = size_t(ndfFamily(pk) != ndfFamily(best)) + size_t(!pk.is(Axis::g, best[Axis::g].value)) +
                            size_t(!pk.is(Axis::fresnel, best[Axis::fresnel].value));
    if (std::pair{diff.size(), families} < fewest) {
      fewest = {diff.size(), families};
      r.nearestPreset = std::string(p.name);
      r.differsFromPreset = diff;
    }
  }
  if (!r.matched()) r.residue = describeResidue(r.ranked.front(), cap, all, req.precision, r.workflowInputs);
  r.searchSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::string formatIdentify(const IdentifyResult& r) {
  std::string out = fmt::format(
      "identify on {}: {} in-contract vectors run once on the device ({:.3f} s), {} keys "
      "examined on the CPU in {:.1f} s\n",
      r.device.name, r.vectors, r.deviceSeconds, r.keysExamined, r.searchSeconds);
  if (!r.inputsNote.empty()) out += "  inputs: " + r.inputsNote + "\n";
  for (size_t i = 0; i < std::min<size_t>(3, r.ranked.size()); ++i) {
    const auto& s = r.ranked[i];
    std::string fails;
    for (const auto& [c, n] : s.failsPerCategory) fails += fmt::format("{}{} {}", fails.empty() ? "" : ", ", c, n);
    out += fmt::format("  {}. {}\n     pass {}  warn {}  fail {}{}{}\n", i + 1, s.key.str(), s.admitted - s.warn,
                       s.warn, s.fail, s.unbounded ? fmt::format("  unbounded {} (no evidence)", s.unbounded) : "",
                       fails.empty() ? "" : "  (fails in " + fails + ")");
  }
  if (!r.ranked.empty()) {
    out += fmt::format("  nearest preset: {}", r.nearestPreset);
    if (r.differsFromPreset.empty())
      out += " (the best key is the preset)\n";
    else {
      out += ", differing in:";
      for (const auto& d : r.differsFromPreset) out += " " + d;
      out += "\n";
    }
    const auto& b = r.ranked.front();
    if (r.matched())
      out += b.unbounded ? fmt::format(
                               "  MATCH: the best key admits every in-contract vector on which its model is bounded "
                               "({} of {}; on the other {} its model is NaN or inf, as the include may be)\n",
                               b.vectors - b.unbounded, b.vectors, b.unbounded)
                         : "  MATCH: the best key admits every in-contract vector\n";
    else if (b.fail == 0)
      out += fmt::format(
          "  NO MATCH: the best key fails no vector, but its model is NaN or inf on {} of {} ({:.1f} %): "
          "no evidence for it\n",
          b.unbounded, b.vectors, 100 * b.unboundedShare());
    else
      out += fmt::format("  NO MATCH: the best key still fails {} of {} vectors ({:.1f} %){}\n", b.fail, b.vectors,
                         100 * b.failShare(), r.residue.empty() ? "" : "; " + r.residue);
  }
  return out;
}

}  // namespace brdfgen::conformance
