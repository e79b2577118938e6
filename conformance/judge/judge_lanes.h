// The judge's interval evaluation several vectors at a time (model/lanes/): eight
// where the CPU has AVX-512 (judge_lanes_avx512.cpp), four where it has AVX2
// (judge_lanes_avx2.cpp), chosen at run time (judge_lanes.cpp): the bounds are those of
// Interval<F> one vector at a time, bit for bit (test_interval_lanes.cpp), only sooner.
// verdict.cpp's judgeBatch is the caller.
#pragma once
#include <array>
#include <cstddef>

#include "conformance/vectors/vectors.h"
#include "model/terms.h"
#include "model/variant_key.h"

// Declared here rather than included: judge_lanes_impl.h must be the first to define the
// model's templates in its units, so that they are compiled for their instruction set there.
namespace brdfgen::ref {
enum class Format;
template <Format F>
struct Interval;
struct Spelling;
}  // namespace brdfgen::ref

namespace brdfgen::conformance::judge_lanes {

// The widest batch any build evaluates.
constexpr int kMaxLanes = 8;

// How many vectors at a time this CPU evaluates: 8 (AVX-512: F, DQ, VL, BW), 4 (AVX2), or 0
// (neither: the judge evaluates one vector at a time). BRDFGEN_LANES=4 or 0 in the environment
// caps it (to compare the widths, or to judge one at a time), read once.
int lanes();
// Whether this CPU runs any lanes: lanes() > 0.
bool available();

// brdf_direct's result (terms = false) or the term probe's (D, G|V, F.x) as intervals, for
// in[0..lanes()-1], with the key's own spelling or another (model/equivalence.h), in the spec tier;
// and, where model is not null, the double model's value of each (the key's own spelling, as
// verdict.cpp evaluates it), bit for bit. Requires available(); in the tier interval.h's tLooseness
// names (the spec's at 0, the warn tier's above), as Interval<F>'s.
// Where device is not null too, the summary of each vector's three device values
// (device[k * stride + c]) against its intervals and model value: the fields of verdict.cpp's
// Judgement that judgeGiven computes one vector at a time, computed on the lanes with the same
// double operations in the same order (the same bits: test_interval_lanes.cpp compares
// judgeBatch with judge(), every field).
struct Summary {
  double relError, ulpError, resolution;
  double margin;  // of the key's own intervals (marginOf)
  bool inside;    // the device values lie in the key's own intervals (inside)
  bool modelNonFinite, deviceNonFinite, unbounded;
};
template <ref::Format F>
void intervals(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, bool terms,
               const ref::Spelling& spelling, bool workflowF0, std::array<ref::Interval<F>, 3>* out,
               std::array<double, 3>* model = nullptr, const float* device = nullptr, size_t stride = 3,
               Summary* summary = nullptr);

// verdict.cpp's blendHullOf for in[0..lanes()-1]: the hull of every form of the key's blends
// (model/blend_spellings.h) with the spelling, in the tier tLooseness names, bit for bit.
template <ref::Format F>
void blendHull(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, const ref::Spelling& spelling,
               bool workflowF0, std::array<ref::Interval<F>, 3>* out);

// The filter (model/lanes/bracket.h) for in[0..lanes()-1] and their device values
// (device[k * stride + c]): whether the brackets certify, without computing the intervals, that
// every channel's device value lies inside the key's own interval; a bound on the margin the
// full judge would report there; the error figures and the double model's value, bit for bit
// those of intervals()' Summary and model. Requires available() and looseness 0.
struct Certificate {
  bool inside;
  double marginBound;
  double relError, ulpError;
  std::array<double, 3> model;
};
template <ref::Format F>
void certify(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, bool workflowF0,
             const float* device, size_t stride, Certificate* out);

}  // namespace brdfgen::conformance::judge_lanes
