#include "conformance/compare/compare.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "conformance/compare/timing_kernel.h"
#include "conformance/kernel/kernel.h"
#include "gen/emitter.h"
#include "gen/input_file.h"
#include "model/error.h"
#include "model/precision.h"
#include "model/presets.h"

namespace brdfgen::compare {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double median(std::vector<double> x) {
  if (x.empty()) return 0;
  const size_t m = x.size() / 2;
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(m), x.end());
  if (x.size() % 2) return x[m];
  const double hi = x[m];
  return (*std::max_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(m)) + hi) / 2;
}

// Linear interpolation between order statistics (the "type 7" quantile of R and NumPy).
double quantile(std::vector<double> x, double q) {
  if (x.empty()) return 0;
  std::sort(x.begin(), x.end());
  const double at = q * static_cast<double>(x.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(at));
  const size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (x[hi] - x[lo]) * (at - static_cast<double>(lo));
}

std::string trim(std::string_view s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == s.npos) return "";
  const size_t b = s.find_last_not_of(" \t\r");
  return std::string(s.substr(a, b - a + 1));
}

double processCpuNs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e9 + double(ts.tv_nsec);
}

void summarize(Timing& t, uint32_t evaluations) {
  t.cpuMedianNs = median(t.cpuRoundNs);
  t.medianNs = median(t.samples);
  t.q1Ns = quantile(t.samples, 0.25);
  t.q3Ns = quantile(t.samples, 0.75);
  t.nsPerEvaluation = t.medianNs / evaluations;
  t.evaluationsPerSecond = t.medianNs > 0 ? evaluations / (t.medianNs * 1e-9) : 0;
}

// Ranks by value, fastest first: rank[i] is 0 for the smallest.
std::vector<size_t> order(const std::vector<double>& values) {
  std::vector<size_t> idx(values.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return values[a] < values[b]; });
  return idx;
}

}  // namespace

// ---- Variant selection -------------------------------------------------------------------

conformance::PropertyPoints comparePropertyPoints() {
  conformance::PropertyPoints p;
  p.roughness = {0.5, 1.0};
  p.mu = {0.2, 0.9};
  p.vectors = 4000;
  return p;
}

Variant variantOf(const VariantKey& key, const std::string& fallbackLabel) {
  for (const Preset& p : presets())
    if (VariantKey::parse(p.key) == key) return {std::string(p.name), key, true, std::string(p.description)};
  return {fallbackLabel, key, false, ""};
}

std::vector<Variant> presetVariants() {
  std::vector<Variant> out;
  for (const Preset& p : presets())
    out.push_back({std::string(p.name), presetKey(p.name), true, std::string(p.description)});
  return out;
}

std::vector<Variant> parseVariantsList(std::string_view text, const std::string& source) {
  std::vector<Variant> out;
  size_t lineNo = 0, pos = 0;
  while (pos <= text.size()) {
    const size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lineNo;
    if (const size_t hash = line.find('#'); hash != line.npos) line = line.substr(0, hash);
    const std::string entry = trim(line);
    if (entry.empty()) continue;
    try {
      if (entry.find('=') != entry.npos) {
        VariantKey key = VariantKey::parse(entry);
        requireValid(key);
        out.push_back(variantOf(key, ""));
      } else {
        const Preset& p = findPreset(entry);
        out.push_back({std::string(p.name), presetKey(p.name), true, std::string(p.description)});
      }
    } catch (const UserError& e) {
      throw UserError(fmt::format("{}:{}: {}", source, lineNo, e.what()));
    }
  }
  if (out.empty())
    throw UserError(source + ": no variants in it; write one preset name or variant key per line ('#' comments)");
  return out;
}

std::vector<Variant> readVariantsFile(const std::string& path) {
  return parseVariantsList(readInputFile(path, InputKind::variantList), path);
}

std::vector<Variant> uniqueVariants(std::vector<Variant> variants) {
  std::vector<Variant> out;
  std::set<std::string> seen;
  int unnamed = 0;
  for (auto& v : variants) {
    if (!seen.insert(v.key.str()).second) continue;
    if (v.label.empty()) v.label = fmt::format("v{}", ++unnamed);
    out.push_back(std::move(v));
  }
  return out;
}

// ---- Static cost -------------------------------------------------------------------------

StaticCost staticCost(const Variant& v, Language lang, Precision prec, int repeats) {
  std::vector<double> emit, compileMs, validate, opt;
  StaticCost cost;
  const std::string includeName = conformance::includeName(lang);
  const std::string label = fmt::format("{} ({}, {})", v.label, name(lang), name(prec));
  for (int r = 0; r < std::max(1, repeats); ++r) {
    auto t0 = Clock::now();
    const std::string include = emitInclude(v.key, {lang, prec, v.preset ? v.label : ""}).text;
    emit.push_back(msSince(t0));
    CompileRequest req;
    req.lang = lang;
    req.source = conformance::checkKernelSource(lang, prec, conformance::Api::vulkan, includeName);
    req.label = label;
    req.includes[includeName] = include;
    const SpirvModule module = compile(req);
    compileMs.push_back(module.compileMs);
    validate.push_back(module.validateMs);
    t0 = Clock::now();
    const auto optimized = optimize(module.words, label);
    opt.push_back(msSince(t0));
    if (r == 0) cost.counts = countInstructions(optimized);
  }
  cost.emitMs = median(emit);
  cost.compileMs = median(compileMs);
  cost.validateMs = median(validate);
  cost.optimizeMs = median(opt);
  return cost;
}

// ---- Metrics -------------------------------------------------------------------------------

double modelErrorMetric(const VariantResult& v) { return v.model.totalHeadline().mean; }

std::vector<size_t> paretoFront(const std::vector<std::pair<double, double>>& points) {
  std::vector<size_t> idx(points.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return points[a] < points[b]; });
  std::vector<size_t> front;
  double best = INFINITY;
  for (size_t i : idx)
    if (points[i].second < best) {  // strictly more accurate than everything faster
      front.push_back(i);
      best = points[i].second;
    }
  return front;
}

// ---- The run -------------------------------------------------------------------------------

CompareResult runCompare(const CompareRequest& request, backends::Backend& backend, const ProgressFn& progress) {
  const auto t0 = Clock::now();
  auto report = [&](const std::string& phase, uint64_t done, uint64_t total) {
    if (progress) progress(phase, done, total);
  };
  std::vector<Variant> variants = uniqueVariants(request.variants);
  if (variants.empty()) throw UserError("nothing to compare: give --preset, --variants FILE or --all");
  size_t baseline = 0;
  if (!request.baseline.empty()) {
    auto it =
        std::find_if(variants.begin(), variants.end(), [&](const Variant& v) { return v.label == request.baseline; });
    if (it == variants.end()) {
      std::string labels;
      for (const auto& v : variants) labels += (labels.empty() ? "" : ", ") + v.label;
      const Preset* found = nullptr;
      for (const Preset& p : presets())
        if (p.name == request.baseline) found = &p;
      if (!found)
        throw UserError(
            fmt::format("unknown baseline '{}': neither a compared variant ({}) nor a preset (see "
                        "`brdfgen list`)",
                        request.baseline, labels));
      const Preset& p = *found;
      const VariantKey key = presetKey(p.name);
      it = std::find_if(variants.begin(), variants.end(), [&](const Variant& v) { return v.key == key; });
      if (it == variants.end())  // measured in the same run, first in the tables
        it = variants.insert(variants.begin(), {std::string(p.name), key, true, std::string(p.description)});
    }
    baseline = static_cast<size_t>(it - variants.begin());
  }
  if (request.clock == RankClock::cpu && backend.device().type != "cpu")
    throw UserError(
        fmt::format("--clock cpu ranks by the process's CPU time, which measures only a CPU device; '{}' "
                    "is a {}: use --clock device",
                    backend.device().name, backend.device().type));
  if (request.precision == Precision::fp16 && !backend.device().shaderFloat16)
    throw UserError(
        fmt::format("device '{}' has no 16-bit arithmetic (shaderFloat16); compare fp16 on another "
                    "--device or use --precision fp32",
                    backend.device().name));

  CompareResult result;
  result.device = backend.device();
  result.lang = std::string(name(request.lang));
  result.precision = std::string(name(request.precision));
  result.seed = request.selection.seed;
  result.rounds = std::max(1, request.rounds);
  result.repeats = std::max(1, request.repeats);
  result.evaluationsPerInvocation = kEvaluationsPerInvocation;
  result.baseline = baseline;
  result.clock = request.clock != RankClock::automatic ? request.clock
                 : backend.device().type == "cpu"      ? RankClock::cpu
                                                       : RankClock::device;
  const ref::Format format = ref::formatOf(request.precision);

  // Ground truth: once for every variant.
  const TruthTable truth(request.selection, format, [&](uint64_t d, uint64_t t) { report("ground truth", d, t); });
  result.vectors = truth.size();
  const AlbedoTable albedo;

  // Errors and static cost, variant by variant.
  const size_t n = variants.size();
  for (size_t i = 0; i < n; ++i) {
    VariantResult r;
    r.variant = variants[i];
    const Model model = referenceModel(r.variant.key);
    report("model error, static cost", i, n);
    r.findings = findingsOf(model, &r.variant.key);
    r.model = measureModelError(model, truth);
    r.albedo = measureAlbedo(model, albedo);
    r.cost = staticCost(r.variant, request.lang, request.precision, request.compileRepeats);
    if (request.implementation) {
      conformance::CheckRequest check;
      check.key = r.variant.key;
      check.label = r.variant.label;
      check.lang = request.lang;
      check.precision = request.precision;
      check.selection = request.selection;
      check.keepFailures = 4;
      const std::string phase = fmt::format("implementation error: {} ({}/{})", r.variant.label, i + 1, n);
      r.implementation = conformance::runCheck(check, backend, [&](uint64_t d, uint64_t t) { report(phase, d, t); });
      conformance::PropertyTarget target;
      target.key = r.variant.key;
      target.label = r.variant.label;
      target.lang = request.lang;
      target.precision = request.precision;
      target.api = conformance::apiOf(backend.device().backend);
      conformance::PropertyRun properties(target, backend);
      report(fmt::format("physical properties: {} ({}/{})", r.variant.label, i + 1, n), 0, 1);
      r.properties = conformance::measureProperties(properties, comparePropertyPoints());
    }
    result.variants.push_back(std::move(r));
  }
  report("model error, static cost", n, n);

  // Run time: one program per variant plus the null BRDF (last), loaded before any timing.
  std::vector<std::unique_ptr<backends::Program>> programs;
  for (size_t i = 0; i < n; ++i) {
    const auto& v = variants[i];
    const std::string include = emitInclude(v.key, {request.lang, request.precision, v.preset ? v.label : ""}).text;
    programs.push_back(
        backend.load(buildTimingKernel(include, request.lang, request.precision,
                                       fmt::format("{} timing ({}, {})", v.label, result.lang, result.precision))));
    report("loading timing kernels", i + 1, n + 1);
  }
  programs.push_back(backend.load(
      buildTimingKernel(nullInclude(request.lang, request.precision), request.lang, request.precision, "null timing")));
  report("loading timing kernels", n + 1, n + 1);

  // ns per dispatch of `count` invocations, as many samples as `repeats`; *cpuNs: the
  // process's CPU time per dispatch over the call.
  const bool cpuDevice = backend.device().type == "cpu";
  auto timeOnce = [&](backends::Program& p, uint32_t count, int repeats, uint32_t seed, double* cpuNs = nullptr) {
    const auto start = Clock::now();
    const double cpu0 = processCpuNs();
    std::vector<double> ns = p.time(count, count, repeats, seed);
    if (cpuNs) *cpuNs = (processCpuNs() - cpu0) / repeats;
    if (!ns.empty() && ns[0] < 0) {  // no timestamps: the host's clock over the whole call
      result.deviceTimed = false;
      const double each = std::chrono::duration<double, std::nano>(Clock::now() - start).count() / repeats;
      std::fill(ns.begin(), ns.end(), each);
    }
    return ns;
  };
  uint32_t count = request.invocations;
  if (count == 0) {  // calibrate: the baseline should take about targetDispatchMs per dispatch
    count = 4096;
    timeOnce(*programs[baseline], count, 1, 0);  // first dispatch: caches, JIT warm-up
    for (int step = 0; step < 6; ++step) {
      // The fastest of 3: load from other processes only ever adds, and would shrink the count.
      const auto ns = timeOnce(*programs[baseline], count, 3, 0);
      const double ms = *std::min_element(ns.begin(), ns.end()) * 1e-6;
      const double scaled = count * std::clamp(request.targetDispatchMs / std::max(ms, 1e-3), 0.125, 64.0);
      const uint32_t next = static_cast<uint32_t>(std::clamp(scaled, 256.0, double(1u << 24)));
      const bool settled = std::fabs(double(next) / count - 1) < 0.2;
      count = next;
      if (settled) break;
    }
  }
  result.invocations = count;
  const uint64_t evaluations = uint64_t(count) * kEvaluationsPerInvocation;
  for (auto& p : programs) timeOnce(*p, count, 1, 0);  // warm every program once

  std::vector<Timing> timings(n + 1);
  for (auto& t : timings) t.roundMedians.reserve(static_cast<size_t>(result.rounds));
  for (int round = 0; round < result.rounds; ++round) {
    // Interleaved, and the order rotated each round: drift in the machine hits every variant.
    for (size_t j = 0; j <= n; ++j) {
      const size_t k = (j + static_cast<size_t>(round)) % (n + 1);
      double cpu = 0;
      const auto ns = timeOnce(*programs[k], count, result.repeats, static_cast<uint32_t>(round + 1), &cpu);
      timings[k].samples.insert(timings[k].samples.end(), ns.begin(), ns.end());
      timings[k].roundMedians.push_back(median(ns));
      if (cpuDevice) timings[k].cpuRoundNs.push_back(cpu);
    }
    report("timing rounds", static_cast<uint64_t>(round + 1), static_cast<uint64_t>(result.rounds));
  }
  for (auto& t : timings) summarize(t, static_cast<uint32_t>(evaluations));
  // The per-round series the ranking uses: the device's timestamps, or the process CPU time.
  const bool byCpu = result.clock == RankClock::cpu;
  auto series = [&](const Timing& t) -> const std::vector<double>& { return byCpu ? t.cpuRoundNs : t.roundMedians; };
  for (size_t i = 0; i <= n; ++i) {
    std::vector<double> ratio, net;
    for (int round = 0; round < result.rounds; ++round) {
      const size_t k = static_cast<size_t>(round);
      const double t = series(timings[i])[k], b = series(timings[baseline])[k], z = series(timings[n])[k];
      if (b > 0) ratio.push_back(t / b);
      if (b > z) net.push_back((t - z) / (b - z));
    }
    timings[i].relative = median(ratio);
    timings[i].relativeQ1 = quantile(ratio, 0.25);
    timings[i].relativeQ3 = quantile(ratio, 0.75);
    timings[i].relativeNet = median(net);
  }
  result.null = timings[n];
  for (size_t i = 0; i < n; ++i) result.variants[i].timing = std::move(timings[i]);

  // Ranking, and how many rounds agree with it.
  std::vector<double> medians;
  for (const auto& v : result.variants) medians.push_back(v.timing.relative);
  const auto overall = order(medians);
  int tier = 0;
  double tierQ3 = -INFINITY;
  for (size_t r = 0; r < overall.size(); ++r) {
    VariantResult& v = result.variants[overall[r]];
    v.rank = static_cast<int>(r + 1);
    if (v.timing.relativeQ1 > tierQ3) {  // clear of the tier's fastest member's quartiles: a new tier
      ++tier;
      tierQ3 = v.timing.relativeQ3;
    } else {
      v.tied = result.variants[overall[r - 1]].tied = true;
    }
    v.tier = tier;
  }
  uint64_t pairs = 0, pairsAgreeing = 0;
  for (int round = 0; round < result.rounds; ++round) {
    std::vector<double> m;
    for (const auto& v : result.variants) m.push_back(series(v.timing)[static_cast<size_t>(round)]);
    result.roundsAgreeing += order(m) == overall;
    for (size_t a = 0; a < n; ++a)
      for (size_t b = a + 1; b < n; ++b, ++pairs) pairsAgreeing += (m[overall[a]] <= m[overall[b]]);
  }
  result.pairsAgreeing = pairs ? double(pairsAgreeing) / double(pairs) : 1.0;

  std::vector<std::pair<double, double>> points;
  for (const auto& v : result.variants) points.emplace_back(v.timing.relative, modelErrorMetric(v));
  for (size_t i : paretoFront(points)) result.variants[i].pareto = true;
  result.wallSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace brdfgen::compare
