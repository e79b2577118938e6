// The judge's interval evaluation four vectors at a time (model/interval_lanes.h), compiled
// for AVX2 and chosen at run time: the bounds are those of Interval<F> one vector at a time,
// bit for bit (test_interval_lanes.cpp), only sooner. verdict.cpp's judgeBatch is the caller.
#pragma once
#include <array>

#include "conformance/vectors/vectors.h"
#include "model/terms.h"
#include "model/variant_key.h"

// Declared here rather than included: judge_lanes.cpp must be the first to define the model's
// templates in its unit, so that they are compiled for AVX2 there (see the file).
namespace brdfgen::ref {
enum class Format;
template <Format F>
struct Interval;
struct Spelling;
}  // namespace brdfgen::ref

namespace brdfgen::conformance::judge_lanes {

constexpr int kLanes = 4;

// Whether this CPU runs the lanes (AVX2); the judge evaluates one vector at a time elsewhere.
bool available();

// brdf_direct's result (terms = false) or the term probe's (D, G|V, F.x) as intervals, for
// in[0..3], with the key's own spelling or another (model/equivalence.h), in the spec tier.
// Requires available() and interval.h's looseness at 0.
template <ref::Format F>
void intervals(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, bool terms,
               const ref::Spelling& spelling, bool workflowF0, std::array<ref::Interval<F>, 3>* out);

// For the tests (test_interval_lanes.cpp): one operation of model/interval_lanes.h on four lanes,
// as compiled here, so that the tests check the code the judge runs. Binary operations take a
// and b, unary ones a; dot, length and normalize take the vectors (a, b, a) and (b, b, a) and
// normalize returns its y; sumError and quotientError return, in out[k].lo, the sign the lanes
// give for the double operands a[k].lo, b[k].lo (with sum or quotient a.lo + b.lo, a.lo / b.lo)
// and out[k].hi = 1 where the lanes leave that sign to the scalar path.
enum class TestOp {
  add,
  sub,
  mul,
  div,
  neg,
  max,
  min,
  saturate,
  abs,
  rsqrt,
  sqrt,
  exp2,
  exp,
  log2,
  log,
  pow,
  mix,
  hull,
  dot,
  length,
  normalize,
  literal,
  of,
  sumError,
  quotientError
};
template <ref::Format F>
void operationForTest(TestOp op, const ref::Interval<F>* a, const ref::Interval<F>* b, ref::Interval<F>* out);

}  // namespace brdfgen::conformance::judge_lanes
