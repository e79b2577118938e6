// `check`: one variant, one language and precision, one device — every vector through
// the device and the reference, judged and tallied per category.
#pragma once
#include <array>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "conformance/backends/backend.h"
#include "conformance/judge/verdict.h"
#include "conformance/kernel/kernel.h"
#include "conformance/variant_under_test.h"
#include "conformance/vectors/vectors.h"
#include "model/syntax.h"
#include "model/variant_key.h"

namespace brdfgen::conformance {

// The variant under test, and how to check it.
struct CheckRequest : VariantUnderTest {
  Api api = Api::vulkan;
  Stage stage = Stage::compute;  // fragment: the same vectors through a fragment shader (Vulkan only)
  vectors::Selection selection = vectors::defaultSelection();
  size_t chunk = 1 << 16;    // vectors per dispatch
  size_t keepFailures = 8;   // first failures kept with their inputs
  size_t keepSamples = 256;  // failing and passing vectors kept for explainFailures
  // Include mode (docs/tolerance.md): the key's equivalent spellings are admitted too, and
  // a warning counts as a failure when the preset's own include ran without one.
  bool equivalentSpellings = false;
  bool warnIsFail = false;
  bool strictDomain = false;    // judge stress vectors (outside the contract) for conformance too
  bool requireStable = false;   // in-contract device non-finite where the model is finite fails
  bool workflowInputs = false;  // f0 = mix(0.04, albedo, metalness) in every vector, and in the model
  // Judge every vector with its full interval: no filter (judgeBatchFiltered), and the resolution
  // over every vector rather than over the resolution sample (kResolutionPrefix, kResolutionStride).
  bool fullJudge = false;
  // Include mode, stability: the preset's own include's unstable in-contract vectors per
  // category on these vectors (holdToOwnInclude). More on the user's include, beyond
  // kStabilityAllowance, fails the check (a finding only with lenientStability).
  std::optional<std::map<std::string, uint64_t>> ownUnstable;
  std::map<std::string, std::map<std::string, uint64_t>> ownUnstableTerms;  // per category, per term
  bool lenientStability = false;
};

// How many more unstable vectors than the preset's own include a category may have before
// the include is less stable (docs/tolerance.md, "Stability"): two spellings of one function
// part on a vector only where an intermediate lies within a rounding of the format's overflow
// or flush threshold, which a category's vector grid meets at most once; a second vector is a
// pattern (the textbook GGX D in fp16: 42 of 60 roughness-zero vectors).
constexpr uint64_t kStabilityAllowance = 1;

// Relative half-widths of the intervals, binned by quarter octaves, for the median and the
// 99th percentile without storing them.
struct ResolutionHistogram {
  static constexpr int kMinExp = -40, kBinsPerOctave = 4, kBins = 50 * kBinsPerOctave + 2;
  std::array<uint64_t, kBins> bins{};  // [0]: below 2^kMinExp (or 0); [kBins-1]: unbounded
  uint64_t count = 0;
  void add(double relHalfWidth);
  static int binOf(double relHalfWidth);  // the bin add() counts a finite value in
  void merge(const ResolutionHistogram& o);
  double quantile(double q) const;  // the upper edge of the bin; NaN when empty
};

// The filtered judge decides most vectors without their interval, so it cannot report their
// resolution (the interval's relative half-width). The resolution is then taken over a fixed
// sample, the same whatever the device returns: the first kResolutionPrefix vectors of each
// category and every kResolutionStride-th after them, which the filter leaves to the full judge.
// So a category of at most kResolutionPrefix vectors (check's default random count among them)
// reports exactly what the full judge reports; --full-judge takes every vector.
constexpr uint64_t kResolutionPrefix = uint64_t{1} << 17, kResolutionStride = 16;
// The vectors the filter is asked about before check judges whether it pays for itself.
constexpr uint64_t kFilterTrial = uint64_t{1} << 16;
inline bool inResolutionSample(uint64_t indexInCategory) {
  return indexInCategory < kResolutionPrefix || indexInCategory % kResolutionStride == 0;
}

struct CategoryTally {
  std::string category;
  uint64_t vectors = 0, pass = 0, warn = 0, fail = 0;
  uint64_t deviceNonFinite = 0;  // device NaN/inf (a failure where the spec forbids it)
  uint64_t modelNonFinite = 0;   // the model itself is NaN/inf: a finding about the model
  uint64_t unbounded = 0;        // vectors where the spec allows any result
  double maxRelError = 0, sumRelError = 0, maxUlpError = 0;
  double meanRelError() const { return vectors ? sumRelError / static_cast<double>(vectors) : 0; }
  bool stress = false;                            // outside the contract's domain: judged for robustness
  uint64_t findings = 0;                          // stress: non-finite / NaN / negative where the model is not
  uint64_t unstable = 0;                          // in contract: device non-finite where the model is finite
  uint64_t warnAsFail = 0;                        // include mode: warnings counted as failures
  std::map<std::string, uint64_t> unstableTerms;  // the term that overflows, per unstable vector
  std::map<std::string, uint64_t> spellings;      // vectors admitted only by another spelling
  double maxMargin = 0;                           // over vectors with a finite interval (<= 1: all inside)
  uint64_t marginVectors = 0;
  ResolutionHistogram resolution;
  uint64_t certified = 0;                // vectors the filter decided (no interval computed)
  uint64_t outsideResolutionSample = 0;  // vectors the resolution is not taken over (inResolutionSample)
};

struct Failure {
  std::string category;
  uint64_t index = 0;
  vectors::BrdfInput input{};
  Judgement judgement;
};

// A judged vector kept for explanation (conformance/check/explain.h): its input as the device saw
// it, the device's output and its category.
struct Sample {
  std::string category;
  vectors::BrdfInput input{};
  std::array<float, 3> device{};
};

// A category where the include returns NaN/inf (the model finite) on more vectors than the
// preset's own include, beyond kStabilityAllowance.
struct StabilityRegression {
  std::string category;
  std::string term;  // the term whose unstable count grew most over the own include's (verdict.h's unstableTerm)
  uint64_t vectors = 0, own = 0;
};

struct CheckResult {
  std::string label, key, lang, precision;
  backends::DeviceInfo device;
  std::vector<CategoryTally> categories;  // in-contract vectors, in selection order
  CategoryTally total;
  std::vector<CategoryTally> stressCategories;  // stress vectors, in selection order
  CategoryTally stressTotal;
  bool strictDomain = false, requireStable = false, warnIsFail = false, equivalentSpellings = false;
  bool workflowInputs = false;
  std::vector<StabilityRegression> stabilityRegressions;  // include mode (CheckRequest::ownUnstable)
  bool lenientStability = false;                          // they are findings, not failures
  std::vector<Failure> failures;                          // the first keepFailures, in order
  std::vector<Sample> failSamples, passSamples;           // the first kSamples failing / passing in-contract vectors
  double wallSeconds = 0, deviceSeconds = 0;
  // Where the wall time went (`check --timing`): making and rounding the vectors, judging
  // them (wall, and the judging threads' own CPU time: not that of the generation and device
  // threads, which run beside the judge).
  double generationSeconds = 0, judgeSeconds = 0, judgeCpuSeconds = 0;
  // Of wallSeconds, the part before the first vector: the include emitted, the kernel compiled
  // and loaded onto the device (its pipeline), the judge set up. It does not grow with the
  // vectors; the rest of the wall is theirs (generated, run and judged, overlapped).
  double setupSeconds = 0;
  // The filter decided too few of the vectors it was asked about to pay for itself, and the
  // rest were judged in full (the same results: only the time changes).
  bool filterTurnedOff = false;
  bool passed() const {
    return total.fail == 0 && (!strictDomain || stressTotal.fail == 0) && (!requireStable || total.unstable == 0) &&
           (lenientStability || stabilityRegressions.empty());
  }
};

// Include mode against `own`, the preset's own include's run on the same vectors and device:
// a warning fails where it had none, and more unstable vectors than it had in a category fail,
// unless lenient (both then stay findings).
void holdToOwnInclude(CheckRequest& request, const CheckResult& own, bool lenient);

using ProgressFn = std::function<void(uint64_t done, uint64_t total)>;

// Runs the check. `progress(done, total)` is called after each chunk when set.
CheckResult runCheck(const CheckRequest& request, backends::Backend& backend, const ProgressFn& progress = {});

// One path through the suite (include -> kernel -> device), fed chunk by chunk, so several
// paths can run in lockstep over one vector stream and be compared vector by vector.
class PathRun {
 public:
  PathRun(const CheckRequest& request, backends::Backend& backend);
  ~PathRun();
  PathRun(PathRun&&) noexcept;
  // `inputs` are already rounded to the request's precision; fills `outputs` (3 per vector).
  void process(std::span<const vectors::BrdfInput> inputs, std::span<const uint8_t> categories,
               std::span<float> outputs);
  // The same without copies: room for n inputs in the device's own input memory (valid
  // until processMapped). Write them there, rounded to the request's precision, then
  // processMapped(n, ...) runs and judges them where the device wrote its outputs.
  std::span<vectors::BrdfInput> inputSpace(size_t n);
  void processMapped(size_t n, std::span<const uint8_t> categories);
  // The request's whole vector stream, pipelined where the program has several buffer
  // slots (Program::slots): a producer thread generates and rounds chunk k+2 into the
  // device's input memory while a device thread runs chunk k+1 and this thread judges
  // chunk k where the device wrote it, in order, so the result is the serial loop's.
  void processStream(const ProgressFn& progress = {});
  // Time the caller spent making and rounding the inputs (CheckResult::generationSeconds).
  void addGenerationSeconds(double seconds);
  CheckResult finish();

 private:
  void judgeAll(std::span<const vectors::BrdfInput> inputs, std::span<const uint8_t> categories, const float* outputs);
  struct State;
  std::unique_ptr<State> s_;
};

// Several paths (same precision) over one stream, plus how far apart the paths land.
struct CrossResult {
  std::vector<CheckResult> paths;
  // Per category (selection order, then "all"): the largest difference between any two
  // paths on one vector, in format spacings, and where both were finite.
  std::vector<std::pair<std::string, double>> maxDisagreementUlps;
};
CrossResult runCross(const std::vector<CheckRequest>& requests, const std::vector<backends::Backend*>& backends,
                     const ProgressFn& progress = {});

}  // namespace brdfgen::conformance
