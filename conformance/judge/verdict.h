// Judging one device result against the reference: the model's value (double) and the
// interval a conforming device may return (Interval<F>), tiered pass / warn / fail.
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "conformance/judge/judge_lanes.h"
#include "conformance/vectors/vectors.h"
#include "model/equivalence.h"
#include "model/format.h"
#include "model/precision.h"
#include "model/terms.h"
#include "model/variant_key.h"

namespace brdfgen::conformance {

enum class Verdict : uint8_t { pass, warn, fail };

// Looseness of the warn tier: ref::warnLooseness (model/precision.h, the
// one precision table) is its only source; these names are kept for the callers.
using ref::warnLooseness;
constexpr double kWarnLooseness = ref::warnLooseness(ref::Format::fp32);
constexpr double kWarnLoosenessFp16 = ref::warnLooseness(ref::Format::fp16);

struct Judgement {
  Verdict verdict = Verdict::pass;
  int spelling = -1;             // the JudgeSetup alternative that admitted it; -1: the key's own
  bool deviceNonFinite = false;  // the device returned NaN or inf in some channel
  bool modelNonFinite = false;   // the model itself (double) is NaN or inf here: a finding
  bool unbounded = false;        // the spec allows any result here (e.g. a divisor may be 0)
  double relError = 0;           // max over channels |dev - ref| / max(max|ref|, min normal)
  double ulpError = 0;           // max over channels, in format spacings
  std::array<double, 3> reference{}, device{}, lo{}, hi{};
  std::array<bool, 3> admitsNan{};  // per channel: the spec allows NaN here
  // Distance of the device value from the admitting interval's centre in half-widths
  // (max over channels with a finite interval; <= 1 inside). NaN when no channel has one.
  double margin = std::numeric_limits<double>::quiet_NaN();
  // The interval's relative half-width at the largest channel: the smallest relative
  // change of the result this vector can detect (inf: unbounded; NaN: the result is 0).
  double resolution = std::numeric_limits<double>::quiet_NaN();
  // The filter decided it (judgeBatch's marginCap): a pass, with the key's own spelling, whose
  // interval was not computed. lo, hi, margin and resolution are NaN then; the margin the
  // full judge would report is at most marginBound.
  bool certified = false;
  double marginBound = std::numeric_limits<double>::quiet_NaN();
};

// Whether a judgement says nothing about whether the device computes the judged key: its
// interval admits anything, or its own model is NaN or inf (identify, explain).
inline bool admitsAnything(const Judgement& j) { return j.unbounded || j.modelNonFinite; }

// One spelling of the judged key (model/equivalence.h): the key it is written as, its plan,
// whether v.h is computed as l.h, where on the domain it is the key's function (the judge
// admits it only on vectors inside every condition), and whether its blends may be spelled
// any of their ways (the hull of model/blend_spellings.h's forms).
struct Spelling {
  std::string label;
  VariantKey key;
  TermPlan plan;
  bool halfAngleFromL = false;
  bool hammonMix = false;
  bool cosineMaxZero = false;
  std::vector<Equivalence::Holds> holds;
  bool blends = false;
};

// Everything the judge needs besides the vector: the key, its plan, the format, whether f0
// comes from the include's own metallic workflow, and (include mode) the alternative
// spellings whose intervals are also admitted. `blendSpellings` adds, to the key's own
// spelling and to each equivalent one, the same with its blends spelled any of their ways
// (check --include; identify, which judges every key, does without).
struct JudgeSetup {
  VariantKey key;  // resolved
  TermPlan plan;
  ref::Format format = ref::Format::fp32;
  bool workflowF0 = false;  // f0 = mix(0.04, albedo, metalness), computed by the include
  std::vector<Spelling> alternatives;
};
JudgeSetup judgeSetup(const VariantKey& resolvedKey, ref::Format format, bool equivalentSpellings,
                      bool workflowF0 = false, bool blendSpellings = false);

Judgement judge(const JudgeSetup& setup, const vectors::BrdfInput& input, const float device[3]);

// judge() of every input (the device's values for inputs[i] at device + i * stride), into
// out[0, inputs.size()): the same judgements, four vectors at a time where the CPU has AVX2
// (conformance/judge/judge_lanes.h: the intervals are the same, bit for bit), which is how check
// judges.
void judgeBatch(const JudgeSetup& setup, std::span<const vectors::BrdfInput> inputs, const float* device, size_t stride,
                Judgement* out);

// The same, filtered (check's judge): where the CPU has lanes, a vector i with marginCap[i] >= 0
// is first put to the filter (model/lanes/bracket.h), which decides it without its interval where
// it certifies that the device value is inside and that the full judge's margin would be at most
// marginCap[i] (a Judgement with `certified` set: the same verdict, spelling, flags, error figures,
// reference and device values as the full judge's). Every other vector (marginCap[i] < 0, or one
// the filter cannot decide) is judged in full, as judgeBatch does, bit for bit. `certified`, where
// not null, is increased by the number the filter decided.
void judgeBatchFiltered(const JudgeSetup& setup, std::span<const vectors::BrdfInput> inputs, const float* device,
                        size_t stride, const double* marginCap, Judgement* out, uint64_t* certified = nullptr);

// The contract's domain: unit n, v, l (|x| within 2 ULPs of 1 in the format: what a
// shader's normalize may return), roughness and metalness in [0, 1], albedo and f0 in
// [0, 1]^3. Outside it a vector is a stress vector (docs/tolerance.md, "Domain").
bool inContract(const vectors::BrdfInput& input, ref::Format format);

// The first local of brdf_direct, in evaluation order, whose interval reaches an infinity
// or NaN while the model's value of it is finite: the term that overflows or cancels on
// this vector ("" when none does). `spelling` is the judgement's (Judgement::spelling): the
// locals are those of the alternative that admitted the device's value, -1 the key's own.
std::string unstableTerm(const JudgeSetup& setup, const vectors::BrdfInput& input, int spelling = -1);

// Evaluates the reference for one input (already rounded to the format) and judges `device`.
Judgement judge(const TermPlan& plan, const VariantKey& key, ref::Format format, const vectors::BrdfInput& input,
                const float device[3]);

// The same for the term probe's output (D, G|V, F.x): see conformance/properties/term_probe.h.
Judgement judgeTerms(const TermPlan& plan, const VariantKey& key, ref::Format format, const vectors::BrdfInput& input,
                     const float device[3]);

// judgeTerms() of every input, judge_lanes::lanes() at a time where the CPU has lanes (the same
// judgements, bit for bit, as judgeBatch's are judge()'s).
void judgeTermsBatch(const TermPlan& plan, const VariantKey& key, ref::Format format,
                     std::span<const vectors::BrdfInput> inputs, const float* device, size_t stride, Judgement* out);
// judge(plan, key, format, ...) of every input, the same way.
void judgeBatch(const TermPlan& plan, const VariantKey& key, ref::Format format,
                std::span<const vectors::BrdfInput> inputs, const float* device, size_t stride, Judgement* out);

// The model's value alone.
std::array<double, 3> referenceValue(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput& input);

// Rounds every field of the record to the format, as the host does before upload.
vectors::BrdfInput roundInput(const vectors::BrdfInput& in, ref::Format format);

}  // namespace brdfgen::conformance
