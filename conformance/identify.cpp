#include "conformance/identify.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "conformance/kernel.h"
#include "conformance/parallel.h"
#include "model/error.h"
#include "model/precision.h"
#include "model/presets.h"

namespace brdfgen::conformance {
namespace {

struct Captured {
  std::vector<vectors::BrdfInput> inputs;
  std::vector<float> outputs;  // 3 per vector
  std::vector<uint8_t> category;
};

// Judges `key` on the vectors `which` (indices into cap): how many it admits.
KeyScore score(const VariantKey& key, Precision precision, const Captured& cap, const std::vector<size_t>& which) {
  const ref::Format format = ref::formatOf(precision);
  const VariantKey resolved = resolvedFor(key, precision);
  const JudgeSetup setup = judgeSetup(resolved, format, /*equivalentSpellings=*/true);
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
      verdict[first + c] = static_cast<uint8_t>(j.verdict);
      distance[first + c] = std::isfinite(j.relError) ? std::min(j.relError, 1.0) : (j.modelNonFinite ? 0.0 : 1.0);
    }
  });
  KeyScore s;
  s.key = key;
  std::map<std::string, uint64_t> fails;
  for (size_t k = 0; k < which.size(); ++k) {
    s.modelDistance += distance[k];
    ++s.vectors;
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
    for (auto& x : in) x = roundInput(x, format);
    std::vector<float> out(n * 3);
    const double ns =
        program->run(std::span<const float>(&in[0].n[0], n * vectors::kInputFloats), out, static_cast<uint32_t>(n));
    if (ns > 0) r.deviceSeconds = ns * 1e-9;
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
  std::set<std::string> examined;
  std::vector<KeyScore> all_scored;  // every key examined, with its subset score
  auto scored = [&](const VariantKey& k) {
    examined.insert(k.str());
    KeyScore s = score(k, req.precision, cap, subset);
    all_scored.push_back(s);
    return s;
  };
  // 3. Coordinate descent from every preset; the best end point wins.
  std::vector<KeyScore> ends;
  for (const auto& p : presets()) {
    KeyScore best = scored(presetKey(p.name));
    for (int round = 0; round < 4; ++round) {
      bool improved = false;
      for (const auto& a : axes())
        for (const std::string& v : axisValues(a.axis)) {
          if (v == best.key[a.axis].value) continue;
          const auto k = withAxisValue(best.key, a.axis, v);
          if (!k || examined.count(k->str())) continue;
          KeyScore s = scored(*k);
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
  //    then the fewest axes away from a preset (the simpler explanation).
  std::stable_sort(all_scored.begin(), all_scored.end(),
                   [](const KeyScore& a, const KeyScore& b) { return a.admitted > b.admitted; });
  std::vector<VariantKey> finalists;
  std::set<std::string> seen;
  for (const auto& e : ends)
    if (seen.insert(e.key.str()).second) finalists.push_back(e.key);
  for (size_t i = 0; i < all_scored.size() && finalists.size() < ends.size() + 12; ++i)
    if (seen.insert(all_scored[i].key.str()).second) finalists.push_back(all_scored[i].key);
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
  for (const auto& k : finalists) r.ranked.push_back(score(k, req.precision, cap, all));
  // Fewest failures first; then the fewest axes away from a preset (the simpler explanation);
  // then, between keys as near a preset, the key whose double model is nearer the outputs
  // (KeyScore::modelDistance in steps of 0.01: rounding noise between equivalent spellings is
  // ~1e-7 per vector, ~1e-3 over 10^4 vectors, while one vector a clamp moves by 10 % is 0.1).
  // The model distance comes last, not before the presets: the double model itself is
  // ill-conditioned at D's peak for tiny roughness (ggx's n.h^2 (a2 - 1) + 1 cancels in double
  // too at r = 1e-4), where it would prefer ggx-lagrange to the equivalent ggx for no reason.
  auto steps = [](const KeyScore& s) { return std::llround(s.modelDistance * 100.0); };
  std::stable_sort(r.ranked.begin(), r.ranked.end(), [&](const KeyScore& a, const KeyScore& b) {
    if (a.fail != b.fail) return a.fail < b.fail;
    const size_t da = axesFromPresets(a.key), db = axesFromPresets(b.key);
    if (da != db) return da < db;
    return steps(a) < steps(b);
  });
  r.keysExamined = examined.size();
  // 5. The nearest preset: the fewest axes apart from the best key.
  size_t fewest = kAxisCount + 1;
  for (const auto& p : presets()) {
    const VariantKey pk = presetKey(p.name);
    std::vector<std::string> diff;
    for (const auto& a : axes())
      if (!(pk[a.axis] == r.ranked.front().key[a.axis]))
        diff.push_back(fmt::format("{}={} (preset: {})", a.name, r.ranked.front().key[a.axis].value, pk[a.axis].value));
    if (diff.size() < fewest) {
      fewest = diff.size();
      r.nearestPreset = std::string(p.name);
      r.differsFromPreset = diff;
    }
  }
  r.searchSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::string formatIdentify(const IdentifyResult& r) {
  std::string out = fmt::format(
      "identify on {}: {} in-contract vectors run once on the device ({:.3f} s), {} keys "
      "examined on the CPU in {:.1f} s\n",
      r.device.name, r.vectors, r.deviceSeconds, r.keysExamined, r.searchSeconds);
  for (size_t i = 0; i < std::min<size_t>(3, r.ranked.size()); ++i) {
    const auto& s = r.ranked[i];
    std::string fails;
    for (const auto& [c, n] : s.failsPerCategory) fails += fmt::format("{}{} {}", fails.empty() ? "" : ", ", c, n);
    out += fmt::format("  {}. {}\n     pass {}  warn {}  fail {}{}\n", i + 1, s.key.str(), s.admitted - s.warn, s.warn,
                       s.fail, fails.empty() ? "" : "  (fails in " + fails + ")");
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
    out += r.matched() ? "  MATCH: the best key admits every in-contract vector\n"
                       : fmt::format("  NO MATCH: the best key still fails {} of {} vectors ({:.1f} %)\n", b.fail,
                                     b.vectors, 100 * b.failShare());
  }
  return out;
}

}  // namespace brdfgen::conformance
