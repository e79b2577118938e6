// `compare`: several BRDF variants side by side, one language and precision, one device.
// For each variant, kept apart:
//   implementation error  device vs the variant's own CPU reference (conformance::runCheck)
//   model error           the variant's reference vs the ground truth (model_error.h)
//   run time              the compute-bound timing kernel (timing_kernel.h), Program::time,
//                         variants interleaved across rounds, relative to a baseline
//   static cost           SPIR-V instructions after spirv-opt -O, and compile time
// Reports: report.h. Method and definitions: docs/compare.md.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "conformance/backends/backend.h"
#include "conformance/check/check.h"
#include "conformance/compare/model_error.h"
#include "conformance/properties/properties.h"
#include "conformance/vectors/vectors.h"
#include "gen/compiler.h"
#include "model/syntax.h"
#include "model/variant_key.h"

namespace brdfgen::compare {

struct Variant {
  std::string label;  // the preset's name, or "v1", "v2", ... for other keys
  VariantKey key;
  bool preset = false;
  std::string description;  // the preset's, or empty
};

// A key under its preset's name when one matches, else under `fallbackLabel`.
Variant variantOf(const VariantKey& key, const std::string& fallbackLabel);
std::vector<Variant> presetVariants();  // every preset, in presets() order
// One preset name or variant key per line; '#' starts a comment; blank lines are skipped.
// Throws UserError "SOURCE:LINE: problem" on a bad line, and for a file with no entries.
std::vector<Variant> parseVariantsList(std::string_view text, const std::string& source);
std::vector<Variant> readVariantsFile(const std::string& path);  // UserError when unreadable
// Drops repeated keys (the first one wins) and numbers the unnamed ones v1, v2, ...
std::vector<Variant> uniqueVariants(std::vector<Variant> variants);

// The clock the run times are ranked and reported relative by: the device's timestamps
// (Program::time), or, on a CPU device, the process's CPU time over the same calls (time its
// threads sat preempted by other processes is not in it: steadier on a shared machine).
// automatic: cpu on a CPU device (lavapipe), device elsewhere. Both are always reported.
enum class RankClock { automatic, device, cpu };

// The property points compare measures: a subset of the standard ones, ~0.5 s a variant.
conformance::PropertyPoints comparePropertyPoints();

struct CompareRequest {
  std::vector<Variant> variants;
  std::string baseline;  // a variant's label or a preset's name; empty: the first variant
  Language lang = Language::glsl;
  Precision precision = Precision::fp32;
  vectors::Selection selection = [] {
    auto s = vectors::defaultSelection();
    s.randomCount = 20000;
    return s;
  }();
  bool implementation = true;    // run the check on the device
  int rounds = 21;               // timing rounds (variants interleaved, order rotated)
  int repeats = 3;               // dispatches per variant per round
  double targetDispatchMs = 10;  // the invocation count is set so the baseline takes about this
  uint32_t invocations = 0;      // fixed count instead (0: calibrate to targetDispatchMs)
  int compileRepeats = 5;        // static cost: the median of this many emit + compile runs
  RankClock clock = RankClock::automatic;
};

struct StaticCost {
  InstructionCounts counts;  // check kernel (one brdf_direct call) after spirv-opt -O
  double emitMs = 0, compileMs = 0, validateMs = 0, optimizeMs = 0;  // medians
  double emitCompileValidateMs() const { return emitMs + compileMs + validateMs; }
};
// The variant's check kernel emitted, compiled, validated and optimized `repeats` times (the
// times are medians; the counts come from the first).
StaticCost staticCost(const Variant& v, Language lang, Precision prec, int repeats);

struct Timing {
  std::vector<double> samples;       // ns per dispatch, every round
  std::vector<double> roundMedians;  // ns, one per round
  double medianNs = 0, q1Ns = 0, q3Ns = 0;
  double nsPerEvaluation = 0, evaluationsPerSecond = 0;
  // Against the baseline round by round (the two measured within one round, moments apart,
  // so load that drifts between rounds cancels): the median over rounds of this round's
  // time / the baseline's, and its quartiles; the time is the round's median device time, or
  // its CPU time (CompareRequest::clock).
  double relative = 0, relativeQ1 = 0, relativeQ3 = 0;
  double relativeNet = 0;  // the same of (t - null) / (baseline - null): the BRDF's own cost
  // CPU devices (lavapipe) only: process CPU time per dispatch (every driver thread), median
  // over rounds. Unlike the timestamps it does not count time the threads sat preempted, so it
  // shows whether a shared machine's load moved the ranking. 0 elsewhere.
  std::vector<double> cpuRoundNs;
  double cpuMedianNs = 0;
  double iqrRelative() const { return medianNs > 0 ? (q3Ns - q1Ns) / medianNs : 0; }
};

struct VariantResult {
  Variant variant;
  Findings findings;
  ModelError model;
  std::vector<AlbedoError> albedo;  // furnace, dielectric
  std::optional<conformance::CheckResult> implementation;
  // The physical properties on the device (with the implementation check; kPropertyPoints).
  std::vector<conformance::PropertyRow> properties;
  StaticCost cost;
  Timing timing;
  bool pareto = false;  // on the front of (relative run time, model error)
  int rank = 0;         // by relative run time, 1 = fastest
  // Run-time tier: variants whose Q1-Q3 (of `relative`) overlap the tier's so far share one;
  // within a tier the ranking is not resolved by this run.
  int tier = 0;
  bool tied = false;  // shares its tier
};

struct CompareResult {
  backends::DeviceInfo device;
  std::string lang, precision;
  uint64_t vectors = 0, seed = 0;
  int rounds = 0, repeats = 0;
  uint32_t invocations = 0, evaluationsPerInvocation = 0;
  bool deviceTimed = true;              // timestamp queries; false: host wall clock per call
  RankClock clock = RankClock::device;  // what `relative`, the ranks and the tiers were measured by (resolved)
  size_t baseline = 0;                  // index into variants
  std::vector<VariantResult> variants;
  Timing null;               // the null BRDF: the kernel's own cost
  int roundsAgreeing = 0;    // rounds whose own run-time ranking equals the overall one (by `relative`)
  double pairsAgreeing = 1;  // of (round, pair of variants): the fraction ordered as the overall ranking
  double wallSeconds = 0;
};

// The model error the plot and the Pareto front use: mean relative error of the total
// radiance over the headline vectors (ModelError::totalHeadline: the random category).
double modelErrorMetric(const VariantResult& v);

// Indices of the points no other point beats on both coordinates (lower is better),
// sorted by the first coordinate.
std::vector<size_t> paretoFront(const std::vector<std::pair<double, double>>& points);

using ProgressFn = std::function<void(const std::string& phase, uint64_t done, uint64_t total)>;

// Throws UserError for an empty selection, an unknown baseline, or a device that cannot
// run the precision.
CompareResult runCompare(const CompareRequest& request, backends::Backend& backend, const ProgressFn& progress = {});

}  // namespace brdfgen::compare
