#include "conformance/check/check.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <ctime>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "conformance/judge/claims.h"
#include "conformance/kernel/reference_kernel.h"
#include "conformance/parallel.h"
#include "gen/emitter.h"
#include "model/error.h"
#include "model/precision.h"
#include "model/terms.h"

namespace brdfgen::conformance {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void add(CategoryTally& t, const Judgement& j, bool inResolutionSample = true) {
  ++t.vectors;
  if (j.verdict == Verdict::pass) ++t.pass;
  if (j.verdict == Verdict::warn) ++t.warn;
  if (j.verdict == Verdict::fail) ++t.fail;
  t.deviceNonFinite += j.deviceNonFinite;
  t.modelNonFinite += j.modelNonFinite;
  t.unbounded += j.unbounded;
  // Error statistics only where both sides are numbers: non-finite ones are counted above.
  if (std::isfinite(j.relError)) {
    t.maxRelError = std::max(t.maxRelError, j.relError);
    t.sumRelError += j.relError;
  }
  if (std::isfinite(j.ulpError)) t.maxUlpError = std::max(t.maxUlpError, j.ulpError);
  if (j.certified) {
    // its interval is finite and its device value too, so the full judge would count its margin;
    // judgeAll asked the filter for a margin no larger than this tally's maximum, which it keeps
    ++t.certified;
    ++t.marginVectors;
  } else if (!std::isnan(j.margin)) {
    t.maxMargin = std::max(t.maxMargin, j.margin);
    ++t.marginVectors;
  }
  if (inResolutionSample)
    t.resolution.add(j.resolution);
  else
    ++t.outsideResolutionSample;
}

template <class K, class V>
void mergeCounts(std::map<K, V>& into, const std::map<K, V>& from) {
  for (const auto& [k, v] : from) into[k] += v;
}

void merge(CategoryTally& into, const CategoryTally& t) {
  into.vectors += t.vectors;
  into.pass += t.pass;
  into.warn += t.warn;
  into.fail += t.fail;
  into.deviceNonFinite += t.deviceNonFinite;
  into.modelNonFinite += t.modelNonFinite;
  into.unbounded += t.unbounded;
  into.maxRelError = std::max(into.maxRelError, t.maxRelError);
  into.sumRelError += t.sumRelError;
  into.maxUlpError = std::max(into.maxUlpError, t.maxUlpError);
  into.findings += t.findings;
  into.unstable += t.unstable;
  into.warnAsFail += t.warnAsFail;
  mergeCounts(into.unstableTerms, t.unstableTerms);
  mergeCounts(into.spellings, t.spellings);
  into.maxMargin = std::max(into.maxMargin, t.maxMargin);
  into.marginVectors += t.marginVectors;
  into.resolution.merge(t.resolution);
  into.certified += t.certified;
  into.outsideResolutionSample += t.outsideResolutionSample;
}

// Robustness of a stress vector (outside the contract): the device must be finite where
// the model is, return no NaN where the model has none, and stay non-negative where the
// key claims f >= 0.
bool robustnessFinding(const Judgement& j, bool claimsNonNegative) {
  for (int c = 0; c < 3; ++c) {
    const double d = j.device[c], m = j.reference[c];
    if (std::isfinite(m) && !std::isfinite(d)) return true;
    if (std::isnan(d) && !std::isnan(m)) return true;
    if (claimsNonNegative && d < 0 && !(m < 0)) return true;
  }
  return false;
}

bool unstable(const Judgement& j) {
  for (int c = 0; c < 3; ++c)
    if (std::isfinite(j.reference[c]) && !std::isfinite(j.device[c])) return true;
  return false;
}

}  // namespace

namespace {
// 2^(q/4) for q = 0..4, rounded to nearest: the quarter-octave edges within a binade.
constexpr double kQuarterEdges[5] = {1.0, 1.189207115002721, 1.4142135623730951, 1.681792830507429, 2.0};
}  // namespace

int ResolutionHistogram::binOf(double x) {
  if (!(x < ref::kInf)) return kBins - 1;
  constexpr double kFloor = [] {  // 2^kMinExp
    double r = 1;
    for (int i = 0; i < -kMinExp; ++i) r /= 2;
    return r;
  }();
  if (x <= kFloor) return 0;
  // The bin is 1 + floor((log2(x) - kMinExp) * kBinsPerOctave) as the library's log2 rounds it.
  // x = m 2^e with m in [1, 2): the bin is that of e and of the quarter of [1, 2) m lies in,
  // which the exact edges decide, except where m lies within 2^-40 of an edge: there the
  // rounded log2 (and the rounded sum) may fall on the edge's other side, and the library
  // decides, as it always did. (A relative 2^-40 is far beyond log2's error of an ULP or two
  // and the sum's half ULP, 2^-52 of values below 2^7.)
  // (x is normal here: above 2^kMinExp and finite; its exponent and significand from its bits)
  const uint64_t bits = std::bit_cast<uint64_t>(x);
  const int e = static_cast<int>(bits >> 52) - 1023;
  const double m = std::bit_cast<double>((bits & ((uint64_t{1} << 52) - 1)) | (uint64_t{1023} << 52));
  int q = 0;
  while (q < 3 && m >= kQuarterEdges[q + 1]) ++q;
  const double nearest = std::min(m - kQuarterEdges[q], kQuarterEdges[q + 1] - m);
  int b;
  if (nearest <= 0x1p-40 * m)
    b = 1 + static_cast<int>(std::floor((std::log2(x) - kMinExp) * kBinsPerOctave));
  else
    b = 1 + (e - kMinExp) * kBinsPerOctave + q;
  return std::clamp(b, 1, kBins - 2);
}

void ResolutionHistogram::add(double x) {
  // unbounded intervals are counted in their own column; the resolution is over the rest
  if (std::isnan(x) || std::isinf(x)) return;
  ++bins[binOf(x)];
  ++count;
}

void ResolutionHistogram::merge(const ResolutionHistogram& o) {
  for (int b = 0; b < kBins; ++b) bins[b] += o.bins[b];
  count += o.count;
}

double ResolutionHistogram::quantile(double q) const {
  if (count == 0) return std::numeric_limits<double>::quiet_NaN();
  const uint64_t rank = static_cast<uint64_t>(std::ceil(q * static_cast<double>(count)));
  uint64_t seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins[b];
    if (seen >= std::max<uint64_t>(rank, 1)) {
      if (b == kBins - 1) return ref::kInf;
      return std::ldexp(1.0, kMinExp) * std::exp2(static_cast<double>(b) / kBinsPerOctave);
    }
  }
  return ref::kInf;
}

struct PathRun::State {
  CheckRequest req;
  backends::Backend* backend;
  std::unique_ptr<backends::Program> program;
  JudgeSetup setup;
  ref::Format format;
  bool claimsNonNegative = false;
  CheckResult result;
  std::vector<CategoryTally> tallies;
  std::vector<uint64_t> indexInCategory;
  std::vector<Judgement> judgements;
  std::vector<uint8_t> inContract;
  std::vector<uint8_t> resolutionSample;  // per vector of the chunk: inResolutionSample
  std::vector<double> marginCap;          // per vector of the chunk: judgeBatchFiltered's
  // The filter's record so far: vectors it was asked about and those it decided. Where it decides
  // too few to pay for itself it is turned off for the rest of the run (only the time changes).
  uint64_t filterAsked = 0, filterDecided = 0;
  bool filterOff = false;
  std::vector<uint32_t> sampledFail, sampledPass;  // samples kept per category
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
};

PathRun::PathRun(const CheckRequest& req, backends::Backend& backend) : s_(std::make_unique<State>()) {
  State& s = *s_;
  s.req = req;
  s.req.key = resolvedFor(req.key, req.precision);  // clamp=auto's number for this precision
  s.backend = &backend;
  s.result.label = req.label;
  s.result.key = req.key.str();
  s.result.lang = std::string(name(req.lang));
  s.result.precision = std::string(name(req.precision));
  s.result.device = backend.device();
  const std::string include =
      req.includeText.empty() ? emitInclude(req.key, {req.lang, req.precision, req.label}).text : req.includeText;
  const std::string kernelLabel =
      fmt::format("{} ({}, {})", req.label.empty() ? "variant" : req.label, s.result.lang, s.result.precision);
  const IncludeOrigin* origin = req.includeText.empty() || !req.includeOrigin ? nullptr : &*req.includeOrigin;
  if (req.stage == Stage::fragment && req.api == Api::opengl) {
    s.program = backend.load(buildGlFragmentCheckKernel(include, req.lang, req.precision, kernelLabel, origin));
  } else if (req.stage == Stage::fragment) {
    if (req.api != Api::vulkan)
      throw UserError(
          "the fragment stage runs on the vulkan backend (and GLSL ES's on opengl); use --backend vulkan or --stage "
          "compute");
    s.program = backends::fragmentCheckProgram(backend,
                                               buildFragmentCheckKernel(include, req.lang, req.precision, kernelLabel));
  } else {
    s.program = backend.load(req.api == Api::cpu
                                 ? referenceKernel(s.req.key, req.precision, kernelLabel)
                                 : buildCheckKernel(include, req.lang, req.precision, req.api, kernelLabel, origin));
  }
  if (const backends::DeviceInfo* runsOn = s.program->device()) s.result.device = *runsOn;  // GL: its ES context
  s.format = ref::formatOf(req.precision);
  s.setup = judgeSetup(s.req.key, s.format, req.equivalentSpellings, req.workflowInputs, req.equivalentSpellings);
  s.claimsNonNegative = claimsOf(s.req.key).nonNegative.claimed;
  s.result.strictDomain = req.strictDomain;
  s.result.requireStable = req.requireStable;
  s.result.warnIsFail = req.warnIsFail;
  s.result.equivalentSpellings = req.equivalentSpellings;
  s.result.workflowInputs = req.workflowInputs;
  const auto& cats = vectors::categories();
  // [2c]: category c's in-contract vectors; [2c + 1]: its stress vectors
  s.tallies.resize(2 * cats.size());
  for (size_t c = 0; c < cats.size(); ++c) {
    s.tallies[2 * c].category = s.tallies[2 * c + 1].category = std::string(cats[c].name);
    s.tallies[2 * c + 1].stress = true;
  }
  s.indexInCategory.assign(cats.size(), 0);
  s.sampledFail.assign(cats.size(), 0);
  s.sampledPass.assign(cats.size(), 0);
  s.result.setupSeconds = secondsSince(s.t0);
}

PathRun::~PathRun() = default;
PathRun::PathRun(PathRun&&) noexcept = default;

void PathRun::process(std::span<const vectors::BrdfInput> inputs, std::span<const uint8_t> category,
                      std::span<float> outputs) {
  State& s = *s_;
  const size_t n = inputs.size();
  const double ns = s.program->run(std::span<const float>(&inputs[0].n[0], n * vectors::kInputFloats),
                                   outputs.first(n * vectors::kOutputFloats), static_cast<uint32_t>(n));
  if (ns > 0) s.result.deviceSeconds += ns * 1e-9;
  judgeAll(inputs, category, outputs.data());
}

void PathRun::addGenerationSeconds(double seconds) { s_->result.generationSeconds += seconds; }

std::span<vectors::BrdfInput> PathRun::inputSpace(size_t n) {
  const std::span<float> floats = s_->program->mapInput(n * vectors::kInputFloats);
  return {reinterpret_cast<vectors::BrdfInput*>(floats.data()), n};
}

void PathRun::processMapped(size_t n, std::span<const uint8_t> category) {
  State& s = *s_;
  // The inputs stay where the caller wrote them (the same size never moves the buffer).
  const std::span<float> floats = s.program->mapInput(n * vectors::kInputFloats);
  double ns = 0;
  const auto out = s.program->runMapped(static_cast<uint32_t>(n), n * vectors::kOutputFloats, ns);
  if (ns > 0) s.result.deviceSeconds += ns * 1e-9;
  judgeAll({reinterpret_cast<const vectors::BrdfInput*>(floats.data()), n}, category, out.data());
}

void PathRun::judgeAll(std::span<const vectors::BrdfInput> inputs, std::span<const uint8_t> category,
                       const float* outputs) {
  State& s = *s_;
  const size_t n = inputs.size();
  // The reference is the expensive part (two interval evaluations per miss): share it.
  s.judgements.resize(n);
  s.inContract.resize(n);
  // The filter (judgeBatchFiltered) decides a vector only outside the resolution sample, and only
  // with a margin no larger than its tally's maximum so far: the maximum only grows, so the
  // tally's maximum margin is the full judge's. (Its first kResolutionPrefix vectors, judged in
  // full, set that maximum.)
  const bool filter = !s.req.fullJudge && !s.filterOff;
  s.resolutionSample.resize(n);
  {
    std::vector<uint64_t> next(s.indexInCategory);
    for (size_t i = 0; i < n; ++i) s.resolutionSample[i] = s.req.fullJudge || inResolutionSample(next[category[i]]++);
  }
  if (filter) s.marginCap.resize(n);
  const auto judgeStart = std::chrono::steady_clock::now();
  // in blocks, so that judgeBatch can take four vectors at a time
  constexpr size_t kBlock = 256;
  s.result.judgeCpuSeconds += parallelForCpu((n + kBlock - 1) / kBlock, [&](size_t b) {
    const size_t first = b * kBlock, count = std::min(kBlock, n - first);
    for (size_t i = first; i < first + count; ++i) s.inContract[i] = inContract(inputs[i], s.format);
    const double* cap = nullptr;  // no caps: every vector judged in full
    if (filter) {
      for (size_t i = first; i < first + count; ++i) {
        const CategoryTally& t = s.tallies[2 * category[i] + !s.inContract[i]];
        s.marginCap[i] = s.resolutionSample[i] || t.marginVectors == 0 ? -1.0 : t.maxMargin;
      }
      cap = &s.marginCap[first];
    }
    judgeBatchFiltered(s.setup, inputs.subspan(first, count), &outputs[first * vectors::kOutputFloats],
                       vectors::kOutputFloats, cap, &s.judgements[first]);
  });
  s.result.judgeSeconds += secondsSince(judgeStart);
  for (size_t i = 0; i < n; ++i) {
    const uint8_t c = category[i];
    Judgement& j = s.judgements[i];
    if (filter) {
      s.filterAsked += s.marginCap[i] >= 0;
      s.filterDecided += j.certified;
    }
    const bool stress = !s.inContract[i];
    // Include mode: the preset's own include ran without a warning, so a warning within the
    // key's own spelling is the include's. A warning admitted only by another spelling stays
    // one: the driver's behaviour on that spelling was not measured.
    if (s.req.warnIsFail && j.verdict == Verdict::warn && j.spelling < 0) {
      j.verdict = Verdict::fail;
      ++s.tallies[2 * c + stress].warnAsFail;
    }
    CategoryTally& t = s.tallies[2 * c + stress];
    add(t, j, s.resolutionSample[i]);
    if (j.spelling >= 0 && j.verdict != Verdict::fail) ++t.spellings[s.setup.alternatives[j.spelling].label];
    if (stress) {
      t.findings += robustnessFinding(j, s.claimsNonNegative);
    } else if (unstable(j)) {
      ++t.unstable;
      const std::string term = unstableTerm(s.setup, inputs[i], j.spelling);
      ++t.unstableTerms[term.empty() ? "no local's interval overflows" : term];
    }
    const uint64_t index = s.indexInCategory[c]++;
    const bool counts = !stress || s.req.strictDomain;
    if (counts) {
      // a quarter of the samples at most from one category, so every failing one is seen
      const bool failed = j.verdict == Verdict::fail;
      auto& samples = failed ? s.result.failSamples : s.result.passSamples;
      uint32_t& fromHere = (failed ? s.sampledFail : s.sampledPass)[c];
      if (samples.size() < s.req.keepSamples && fromHere < std::max<size_t>(s.req.keepSamples / 4, 1)) {
        ++fromHere;
        samples.push_back({t.category, inputs[i], {float(j.device[0]), float(j.device[1]), float(j.device[2])}});
      }
    }
    if (counts && j.verdict == Verdict::fail && s.result.failures.size() < s.req.keepFailures)
      s.result.failures.push_back({t.category, index, inputs[i], j});
  }
  // The filter costs about three quarters of the full judge per vector it is asked about
  // (docs/performance.md, "The filtered judge"): below 85 % decided it does not pay.
  if (filter && s.filterAsked >= kFilterTrial && s.filterDecided < s.filterAsked / 100 * 85) s.filterOff = true;
}

CheckResult PathRun::finish() {
  State& s = *s_;
  s.result.lenientStability = s.req.lenientStability;
  s.result.filterTurnedOff = s.filterOff;
  for (size_t c : s.req.selection.categories) {
    const CategoryTally& t = s.tallies[2 * c];
    if (s.req.ownUnstable) {
      const auto it = s.req.ownUnstable->find(t.category);
      const uint64_t own = it == s.req.ownUnstable->end() ? 0 : it->second;
      if (t.unstable > own + kStabilityAllowance) {
        // the term of the vectors the own include does not have: the one whose count grew most
        const auto& ownTerms = s.req.ownUnstableTerms[t.category];
        std::string term;
        int64_t most = std::numeric_limits<int64_t>::min();
        for (const auto& [name, count] : t.unstableTerms) {
          const auto o = ownTerms.find(name);
          const int64_t grew =
              static_cast<int64_t>(count) - (o == ownTerms.end() ? 0 : static_cast<int64_t>(o->second));
          if (grew > most) most = grew, term = name;
        }
        s.result.stabilityRegressions.push_back({t.category, term, t.unstable, own});
      }
    }
    s.result.categories.push_back(s.tallies[2 * c]);
    merge(s.result.total, s.tallies[2 * c]);
    s.result.stressCategories.push_back(s.tallies[2 * c + 1]);
    merge(s.result.stressTotal, s.tallies[2 * c + 1]);
  }
  s.result.total.category = "all";
  s.result.stressTotal.category = "all";
  s.result.stressTotal.stress = true;
  s.result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - s.t0).count();
  return std::move(s.result);
}

namespace {

// Rounds a chunk to the format and hands it to every path.
template <class Each>
void streamChunks(const CheckRequest& req, const ProgressFn& progress, Each&& each) {
  const ref::Format format = ref::formatOf(req.precision);
  vectors::VectorStream stream(req.selection);
  std::vector<vectors::BrdfInput> inputs(req.chunk);
  std::vector<uint8_t> category(req.chunk);
  uint64_t done = 0;
  while (size_t n = stream.next(inputs, category)) {
    for (size_t i = 0; i < n; ++i) {
      if (req.workflowInputs) vectors::applyWorkflow(inputs[i]);
      inputs[i] = roundInput(inputs[i], format);
    }
    each(std::span<const vectors::BrdfInput>(inputs.data(), n), std::span<const uint8_t>(category.data(), n));
    done += n;
    if (progress) progress(done, stream.total());
  }
}

}  // namespace

void PathRun::processStream(const ProgressFn& progress) {
  State& s = *s_;
  const CheckRequest& req = s.req;
  const ref::Format format = s.format;
  const unsigned slots = std::min(s.program->slots(), 3u);
  vectors::VectorStream stream(req.selection);
  const uint64_t total = stream.total();
  auto prepare = [&](std::span<vectors::BrdfInput> inputs, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      if (req.workflowInputs) vectors::applyWorkflow(inputs[i]);
      inputs[i] = roundInput(inputs[i], format);
    }
  };
  if (slots < 3) {  // one buffer: generate, run and judge in turn
    std::vector<uint8_t> category(req.chunk);
    uint64_t done = 0;
    while (true) {
      const std::span<vectors::BrdfInput> inputs = inputSpace(req.chunk);
      const auto generationStart = std::chrono::steady_clock::now();
      const size_t n = stream.next(inputs, category);
      if (n == 0) break;
      prepare(inputs, n);
      addGenerationSeconds(secondsSince(generationStart));
      processMapped(n, std::span<const uint8_t>(category.data(), n));
      done += n;
      if (progress) progress(done, total);
    }
    return;
  }
  // Three slots, three stages: chunk k is produced into slot k % 3 once chunk k - 3 (the
  // slot's previous chunk) is judged, run once produced, judged once run. Only this thread
  // and the device thread call the program, never at once: the slots are mapped here
  // before either thread starts.
  struct Chunk {
    std::span<vectors::BrdfInput> inputs;
    std::vector<uint8_t> category;
    size_t n = 0;
    std::span<const float> outputs;
  };
  std::array<Chunk, 3> chunk;
  for (unsigned k = 0; k < 3; ++k) {
    const std::span<float> floats = s.program->mapInputSlot(k, req.chunk * vectors::kInputFloats);
    chunk[k].inputs = {reinterpret_cast<vectors::BrdfInput*>(floats.data()), req.chunk};
    chunk[k].category.resize(req.chunk);
  }
  std::mutex mutex;
  std::condition_variable changed;
  uint64_t produced = 0, ran = 0, judged = 0;
  std::optional<uint64_t> end;  // the number of chunks, once the producer reached the end
  bool stop = false;            // a stage failed: the others give up
  std::exception_ptr failure;
  double deviceNs = 0;
  double generationSeconds = 0;  // the producer's, off the critical path
  auto fail = [&] {
    std::lock_guard lock(mutex);
    if (!failure) failure = std::current_exception();
    stop = true;
    changed.notify_all();
  };
  std::thread producer([&] {
    try {
      for (uint64_t k = 0;; ++k) {
        {
          std::unique_lock lock(mutex);
          changed.wait(lock, [&] { return stop || k < judged + 3; });
          if (stop) return;
        }
        Chunk& c = chunk[k % 3];
        const auto generationStart = std::chrono::steady_clock::now();
        const size_t n = stream.next(c.inputs, c.category);
        prepare(c.inputs, n);
        generationSeconds += secondsSince(generationStart);
        std::lock_guard lock(mutex);
        c.n = n;
        if (n == 0) end = k;
        produced = k + 1;
        changed.notify_all();
        if (n == 0) return;
      }
    } catch (...) {
      fail();
    }
  });
  std::thread device([&] {
    try {
      for (uint64_t k = 0;; ++k) {
        {
          std::unique_lock lock(mutex);
          changed.wait(lock, [&] { return stop || k < produced; });
          if (stop || (end && k >= *end)) return;
        }
        Chunk& c = chunk[k % 3];
        double ns = 0;
        const auto out = s.program->runMappedSlot(k % 3, static_cast<uint32_t>(c.n), c.n * vectors::kOutputFloats, ns);
        std::lock_guard lock(mutex);
        if (ns > 0) deviceNs += ns;
        c.outputs = out;
        ran = k + 1;
        changed.notify_all();
      }
    } catch (...) {
      fail();
    }
  });
  uint64_t done = 0;
  try {
    for (uint64_t k = 0;; ++k) {
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return stop || k < ran || (end && k >= *end); });
        if (stop || k >= ran) break;  // a failure, or the end
      }
      Chunk& c = chunk[k % 3];
      judgeAll(c.inputs.first(c.n), std::span<const uint8_t>(c.category.data(), c.n), c.outputs.data());
      done += c.n;
      {
        std::lock_guard lock(mutex);
        judged = k + 1;
        changed.notify_all();
      }
      if (progress) progress(done, total);
    }
  } catch (...) {
    fail();
  }
  producer.join();
  addGenerationSeconds(generationSeconds);
  device.join();
  if (failure) std::rethrow_exception(failure);
  s.result.deviceSeconds += deviceNs * 1e-9;
}

void holdToOwnInclude(CheckRequest& req, const CheckResult& own, bool lenient) {
  req.warnIsFail = !lenient && own.total.warn == 0 && own.total.fail == 0;
  std::map<std::string, uint64_t> unstable;
  for (const auto& t : own.categories) {
    unstable[t.category] = t.unstable;
    req.ownUnstableTerms[t.category] = t.unstableTerms;
  }
  req.ownUnstable = std::move(unstable);
  req.lenientStability = lenient;
}

// One path: the vectors are generated straight into the device's input memory and judged
// where the device wrote its outputs, so the harness copies nothing (docs/performance.md);
// generation, the device and the judge overlap (PathRun::processStream).
CheckResult runCheck(const CheckRequest& req, backends::Backend& backend, const ProgressFn& progress) {
  PathRun path(req, backend);
  path.processStream(progress);
  return path.finish();
}

CrossResult runCross(const std::vector<CheckRequest>& requests, const std::vector<backends::Backend*>& backends,
                     const ProgressFn& progress) {
  CrossResult out;
  if (requests.empty()) return out;
  const CheckRequest& first = requests.front();
  const ref::Format format = ref::formatOf(first.precision);
  std::vector<PathRun> paths;
  for (size_t p = 0; p < requests.size(); ++p) paths.emplace_back(requests[p], *backends[p]);
  std::vector<std::vector<float>> outputs(paths.size(), std::vector<float>(first.chunk * vectors::kOutputFloats));
  std::vector<double> worst(vectors::categories().size(), 0.0);
  streamChunks(first, progress, [&](auto inputs, auto categories) {
    for (size_t p = 0; p < paths.size(); ++p) paths[p].process(inputs, categories, outputs[p]);
    for (size_t i = 0; i < inputs.size(); ++i)
      for (size_t a = 0; a < paths.size(); ++a)
        for (size_t b = a + 1; b < paths.size(); ++b)
          for (uint32_t c = 0; c < vectors::kOutputFloats; ++c) {
            const float x = outputs[a][i * 3 + c], y = outputs[b][i * 3 + c];
            if (!std::isfinite(x) || !std::isfinite(y)) continue;
            worst[categories[i]] = std::max(worst[categories[i]], ref::ulpDistance(x, y, format));
          }
  });
  double all = 0;
  for (size_t c : first.selection.categories) {
    out.maxDisagreementUlps.emplace_back(std::string(vectors::categories()[c].name), worst[c]);
    all = std::max(all, worst[c]);
  }
  out.maxDisagreementUlps.emplace_back("all", all);
  for (auto& p : paths) out.paths.push_back(p.finish());
  return out;
}

}  // namespace brdfgen::conformance
