// The judge's hooks for the tests and benchmarks (test_interval_lanes.cpp, bench_main.cpp), kept
// out of the judge's own headers: the lanes' widths forced, one lanes operation or summary as
// compiled for its instruction set, and the scalar summary the lanes must equal bit for bit.
#pragma once
#include <array>

#include "conformance/judge/judge_lanes.h"

namespace brdfgen::conformance::judge_lanes {

// The widths this CPU can run, widest first (the tests compare each with Interval<F>).
std::array<int, 2> widthsForTest();
// Sets lanes() for this process (a width this CPU runs, or 0) and returns the previous one.
int useLanesForTest(int width);

// For the tests (test_interval_lanes.cpp): one operation of model/lanes/ on `width` lanes
// (one of widthsForTest()), as compiled there, so that the tests check the code the judge runs. Binary operations take a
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
  quotientError,
  // the outward roundings the operators use in place of the error signs (lo: rounded down,
  // hi: up), lanes::sumDown/sumUp and productDown/productUp, and the quotient's error sign the
  // operators use, lanes::quotientErrorOutward (on eight lanes from the fma remainder)
  sumOutward,
  productOutward,
  quotientErrorOutward,
  // the double model's pow on the lanes (RealLanes, which keeps its last call's operands and
  // result) at a.lo and b.lo: out's lo and hi are the double
  realPow
};
// For the tests: the lanes' Summary of `width` vectors (one of widthsForTest()) from given
// intervals iv[k], model values model[k] and device values device[3 k .. 3 k + 2].
template <ref::Format F>
void summarizeForTest(int width, const std::array<ref::Interval<F>, 3>* iv, const std::array<double, 3>* model,
                      const float* device, Summary* out);
// For the tests: the brackets (model/lanes/bracket.h) of brdf_direct for the lanes() vectors at
// in, their inner radii scaled by innerScale (1: as the filter uses them).
struct BracketForTest {
  double m[3], r[3], R[3];
  bool bad[3];
};
template <ref::Format F>
void bracketsForTest(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, bool workflowF0,
                     double innerScale, BracketForTest* out);
// pow(x, y) on brackets (model/lanes/bracket.h), lanes() at a time: lane k's base is the bracket
// of the interval x[k] about the model value mx[k] (r and R its distances to the nearer and the
// farther bound), y a literal; out[k]'s first channel holds the result.
template <ref::Format F>
void bracketPowForTest(const ref::Interval<F>* x, const double* mx, double y, BracketForTest* out);
template <ref::Format F>
void operationForTest(int width, TestOp op, const ref::Interval<F>* a, const ref::Interval<F>* b,
                      ref::Interval<F>* out);

}  // namespace brdfgen::conformance::judge_lanes

namespace brdfgen::conformance {

// The fields judge() computes from one vector's
// intervals, model value and device values (judge_lanes.h's Summary), one vector at a time,
// which the lanes' summary must equal bit for bit.
template <ref::Format F>
judge_lanes::Summary summaryForTest(const std::array<ref::Interval<F>, 3>& iv, const std::array<double, 3>& model,
                                    const float device[3]);

}  // namespace brdfgen::conformance
