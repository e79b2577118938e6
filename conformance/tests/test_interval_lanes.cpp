// The lanes judge (model/lanes/, conformance/judge/judge_lanes.cpp) against Interval<F>
// one vector at a time: every operation lane by lane on awkward operands, the error signs the
// lanes compute in place of the scalar TwoSum and remainder, and judgeBatch against judge()
// field by field over every preset, format and vector category, with the include mode's
// spellings, the workflow inputs, device values that pass, warn and fail, and a count that is
// not a multiple of four. Bit for bit: Interval<F> is in turn the frozen oracle's
// (test_bound_identity.cpp), so the lanes are too.
//
// Each width the CPU runs is checked (eight lanes where it has AVX-512, four where it has AVX2:
// judge_lanes::widthsForTest()); on a CPU with neither these tests skip, and say so, because
// the judge never uses the lanes there.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "conformance/judge/judge_lanes.h"
#include "conformance/judge/test_hooks.h"
#include "conformance/judge/verdict.h"
#include "conformance/vectors/vectors.h"
#include "model/brdf_direct.h"
#include "model/equivalence.h"
#include "model/interval.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

using conformance::judge_lanes::TestOp;
using ref::Format;

#define SKIP_WITHOUT_LANES()                                                                         \
  if (!conformance::judge_lanes::available())                                                        \
  GTEST_SKIP() << "this CPU has no AVX2, so the judge evaluates one vector at a time and the lanes " \
                  "are never used here"

// fn(width) for each width this CPU runs, with judge_lanes::lanes() set to it.
template <class Fn>
void forEachWidth(Fn fn) {
  for (int width : conformance::judge_lanes::widthsForTest()) {
    if (width == 0) continue;
    SCOPED_TRACE(std::to_string(width) + " lanes");
    const int saved = conformance::judge_lanes::useLanesForTest(width);
    fn(width);
    conformance::judge_lanes::useLanesForTest(saved);
  }
}
constexpr int kMax = conformance::judge_lanes::kMaxLanes;

bool same(double a, double b) { return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b); }
template <Format F>
bool same(const ref::Interval<F>& a, const ref::Interval<F>& b) {
  return same(a.lo, b.lo) && same(a.hi, b.hi) && a.nan == b.nan;
}
template <Format F>
std::string show(const ref::Interval<F>& x) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%a, %a]%s", x.lo, x.hi, x.nan ? " nan" : "");
  return buf;
}

// An awkward bound for format F: signed zeros, subnormals, the format's edges, infinities,
// values of every binade, values near 1, doubles between format values.
double awkward(uint64_t i, uint64_t stream, Format f) {
  const uint64_t h = vectors::hash64(29, i, stream);
  const double mx = ref::traits(f).maxFinite, mn = ref::traits(f).minNormal(), ms = ref::traits(f).minSubnormal();
  const double special[] = {0.0, -0.0, 1.0, -1.0, 0.5,       2.0,        mx,  -mx,
                            mn,  -mn,  ms,  -ms,  ref::kInf, -ref::kInf, 3.0, 0.04};
  const double sign = (h >> 63) ? -1.0 : 1.0;
  switch (h % 6) {
    case 0: return special[(h >> 8) % std::size(special)];
    case 1:
      return ref::roundNearest(sign * std::ldexp(1.0 + ((h >> 10) & 0xfffff) * 0x1p-20, int((h >> 40) % 60) - 30), f);
    case 2: return ref::roundNearest(sign * (1.0 + (double((h >> 8) & 0xffff) - 32768) * 0x1p-16), f);
    case 3: return sign * std::ldexp(1.0 + ((h >> 8) & 0xfffffffffff) * 0x1p-44, int((h >> 52) % 40) - 20);
    case 4: return sign * ms * double((h >> 8) % 4096);
    default: return ref::roundNearest(double((h >> 8) & 0xffff) * 0x1p-14, f);  // non-negative: the common path
  }
}
template <Format F>
ref::Interval<F> awkwardInterval(uint64_t i, uint64_t stream) {
  const double x = awkward(i, 2 * stream, F), y = awkward(i, 2 * stream + 1, F);
  const uint64_t h = vectors::hash64(31, i, stream);
  if (h % 4 == 0) return ref::Interval<F>(x);  // a literal
  ref::Interval<F> r = ref::Interval<F>::exact(std::fmin(x, y), std::fmax(x, y), h % 13 == 0);
  if (h % 4 == 1) r = ref::Interval<F>(r.lo) + ref::Interval<F>(r.hi) * ref::Interval<F>(0.25);  // rounded bounds
  return r;
}

template <Format F>
ref::Interval<F> scalarOf(TestOp op, const ref::Interval<F>& a, const ref::Interval<F>& b) {
  using I = ref::Interval<F>;
  switch (op) {
    case TestOp::add: return a + b;
    case TestOp::sub: return a - b;
    case TestOp::mul: return a * b;
    case TestOp::div: return a / b;
    case TestOp::neg: return -a;
    case TestOp::max: return max(a, b);
    case TestOp::min: return min(a, b);
    case TestOp::saturate: return saturate(a);
    case TestOp::abs: return abs(a);
    case TestOp::rsqrt: return rsqrt(a);
    case TestOp::sqrt: return sqrt(a);
    case TestOp::exp2: return exp2(a);
    case TestOp::exp: return exp(a);
    case TestOp::log2: return log2(a);
    case TestOp::log: return log(a);
    case TestOp::pow: return pow(a, b);
    case TestOp::mix: return mix(a, b, a);
    case TestOp::hull: return hull(a, b);
    case TestOp::dot: return dot(ref::Vec3<I>(a, b, a), ref::Vec3<I>(b, b, a));
    case TestOp::length: return length(ref::Vec3<I>(a, b, a));
    case TestOp::normalize: return normalize(ref::Vec3<I>(a, b, a)).y;
    default: return I();
  }
}

// (in the tier `looseness` names: 0 the spec's, warnLooseness(F) the warn tier's, both sides
// under one LoosenessScope)
template <Format F>
void compareOperations(int width, uint64_t rounds, double looseness = 0) {
  const ref::LoosenessScope tier(looseness);
  const std::pair<TestOp, const char*> ops[] = {{TestOp::add, "+"},
                                                {TestOp::sub, "-"},
                                                {TestOp::mul, "*"},
                                                {TestOp::div, "/"},
                                                {TestOp::neg, "unary -"},
                                                {TestOp::max, "max"},
                                                {TestOp::min, "min"},
                                                {TestOp::saturate, "saturate"},
                                                {TestOp::abs, "abs"},
                                                {TestOp::rsqrt, "rsqrt"},
                                                {TestOp::sqrt, "sqrt"},
                                                {TestOp::exp2, "exp2"},
                                                {TestOp::exp, "exp"},
                                                {TestOp::log2, "log2"},
                                                {TestOp::log, "log"},
                                                {TestOp::pow, "pow"},
                                                {TestOp::mix, "mix"},
                                                {TestOp::hull, "hull"},
                                                {TestOp::dot, "dot"},
                                                {TestOp::length, "length"},
                                                {TestOp::normalize, "normalize"}};
  for (const auto& [op, name] : ops) {
    uint64_t checked = 0, mismatches = 0;
    std::string first;
    for (uint64_t i = 0; i < rounds; ++i) {
      ref::Interval<F> a[kMax], b[kMax], out[kMax];
      for (int k = 0; k < width; ++k) {
        a[k] = awkwardInterval<F>(width * i + k, 0);
        b[k] = awkwardInterval<F>(width * i + k, 1);
      }
      conformance::judge_lanes::operationForTest<F>(width, op, a, b, out);
      for (int k = 0; k < width; ++k) {
        const ref::Interval<F> s = scalarOf<F>(op, a[k], b[k]);
        ++checked;
        if (same(s, out[k])) continue;
        if (mismatches++ == 0)
          first = show(a[k]) + " " + name + " " + show(b[k]) + ": Interval " + show(s) + ", lanes " + show(out[k]);
      }
    }
    EXPECT_EQ(mismatches, 0u) << (F == Format::fp32 ? "fp32 " : "fp16 ") << name << " at looseness " << looseness
                              << ", first: " << first;
    EXPECT_EQ(checked, width * rounds);
  }
}

TEST(IntervalLanes, EveryOperationIsIntervalsLaneByLane) {
  SKIP_WITHOUT_LANES();
  forEachWidth([](int width) {
    compareOperations<Format::fp32>(width, 80000 / width);
    compareOperations<Format::fp16>(width, 80000 / width);
  });
}

// Operands on which every lane takes the lanes' sign-definite paths, which a batch of
// awkwardInterval operands reaches only when all its lanes happen to qualify: a finite and of one
// sign (lo >= 0 or hi <= 0), zero ends with either zero's sign included ([-0, +0], [-0, x],
// [x, -0], ...); b positive and finite (the quotient's two-corner path) or, for the product, of
// one sign too.
template <Format F>
ref::Interval<F> signDefinite(uint64_t i, uint64_t stream, bool positive) {
  const uint64_t h = vectors::hash64(41, i, stream);
  auto finite = [&](double v) { return std::isfinite(v) ? v : ref::traits(F).maxFinite; };
  double x = std::fabs(finite(awkward(i, 2 * stream, F))), y = std::fabs(finite(awkward(i, 2 * stream + 1, F)));
  if (positive) {
    if (x == 0) x = ref::traits(F).minSubnormal();
    if (y == 0) y = 1.0;
  } else {
    if (h % 5 == 0) x = (h >> 8) % 2 ? -0.0 : 0.0;  // a zero end, of either sign
    if (h % 7 == 0) y = (h >> 12) % 2 ? -0.0 : 0.0;
  }
  double lo = std::fabs(x) <= std::fabs(y) ? x : y, hi = std::fabs(x) <= std::fabs(y) ? y : x;
  if (!positive && (h >> 20) % 2) {  // the negative side: [-hi, -lo] (a zero end of either sign still)
    const double t = lo;
    lo = -hi;
    hi = -t;
  }
  return ref::Interval<F>::exact(lo, hi, false);
}
template <Format F>
void compareSignDefinite(int width, uint64_t rounds, double looseness = 0) {
  const ref::LoosenessScope tier(looseness);
  for (const auto op : {TestOp::mul, TestOp::div}) {
    uint64_t mismatches = 0;
    std::string first;
    for (uint64_t i = 0; i < rounds; ++i) {
      ref::Interval<F> a[kMax], b[kMax], out[kMax];
      for (int k = 0; k < width; ++k) {
        a[k] = signDefinite<F>(width * i + k, 0, false);
        b[k] = signDefinite<F>(width * i + k, 1, op == TestOp::div);
        ASSERT_TRUE(a[k].lo <= a[k].hi && (a[k].lo >= 0 || a[k].hi <= 0)) << show(a[k]);
      }
      conformance::judge_lanes::operationForTest<F>(width, op, a, b, out);
      for (int k = 0; k < width; ++k) {
        const ref::Interval<F> s = scalarOf<F>(op, a[k], b[k]);
        if (!same(s, out[k]) && mismatches++ == 0)
          first = show(a[k]) + (op == TestOp::mul ? " * " : " / ") + show(b[k]) + ": Interval " + show(s) + ", lanes " +
                  show(out[k]);
      }
    }
    EXPECT_EQ(mismatches, 0u) << (F == Format::fp32 ? "fp32" : "fp16") << ", first: " << first;
  }
}
TEST(IntervalLanes, SignDefiniteProductsAndQuotientsAreIntervals) {
  SKIP_WITHOUT_LANES();
  forEachWidth([](int width) {
    compareSignDefinite<Format::fp32>(width, 40000 / width);
    compareSignDefinite<Format::fp16>(width, 40000 / width);
  });
}

// The warn tier's operations (the judge's misses: verdict.cpp's judgeMissesOnLanes): every
// operation's looseness (roundedSigned's quanta, withinUlps' ULPs, logSpec's absolute error,
// dot's error term) as Interval<F>'s, bit for bit.
TEST(IntervalLanes, EveryOperationIsIntervalsLaneByLaneInTheWarnTier) {
  SKIP_WITHOUT_LANES();
  forEachWidth([](int width) {
    compareOperations<Format::fp32>(width, 40000 / width, ref::warnLooseness(Format::fp32));
    compareOperations<Format::fp16>(width, 40000 / width, ref::warnLooseness(Format::fp16));
    compareSignDefinite<Format::fp32>(width, 20000 / width, ref::warnLooseness(Format::fp32));
    compareSignDefinite<Format::fp16>(width, 20000 / width, ref::warnLooseness(Format::fp16));
  });
}

// Literals (one value in every lane) and inputs (four values): the format's rounding, NaN and
// the flush of subnormals, as Interval<F>(double) does them.
template <Format F>
void compareRoundings(int width) {
  uint64_t mismatches = 0;
  std::string first;
  for (uint64_t i = 0; i < 50000; ++i) {
    ref::Interval<F> a[kMax], b[kMax], out[kMax];
    for (int k = 0; k < width; ++k) {
      const uint64_t h = vectors::hash64(37, i, k);
      double v = awkward(i, k, F);
      if (h % 5 == 0) v = std::ldexp(double(h >> 11) * 0x1p-53, int(h % 300) - 150);  // any double
      if (h % 61 == 0) v = std::nan("");
      a[k] = ref::Interval<F>::exact(v, v);
    }
    conformance::judge_lanes::operationForTest<F>(width, TestOp::of, a, b, out);
    for (int k = 0; k < width; ++k)
      if (!same(out[k], ref::Interval<F>(a[k].lo)) && mismatches++ == 0)
        first = "of " + show(a[k]) + ": " + show(out[k]) + " vs " + show(ref::Interval<F>(a[k].lo));
    conformance::judge_lanes::operationForTest<F>(width, TestOp::literal, a, b, out);
    for (int k = 0; k < width; ++k)
      if (!same(out[k], ref::Interval<F>(a[0].lo)) && mismatches++ == 0)
        first = "literal " + show(a[0]) + ": " + show(out[k]);
  }
  EXPECT_EQ(mismatches, 0u) << first;
}

TEST(IntervalLanes, RoundingsOfLiteralsAndInputsAreIntervals) {
  SKIP_WITHOUT_LANES();
  forEachWidth([](int width) {
    compareRoundings<Format::fp32>(width);
    compareRoundings<Format::fp16>(width);
  });
}

// The signs of the double roundings' errors, on arbitrary doubles (where they are often not 0):
// the operations above see them only where a nudge moves a bound across a format value, which
// random operands rarely reach.
void errorSignsCase(int width) {
  uint64_t sums = 0, nonZeroSums = 0, quotients = 0, nonZeroQuotients = 0, mismatches = 0;
  std::string first;
  for (uint64_t i = 0; i < uint64_t(200000 / width); ++i) {
    ref::Interval32 a[kMax], b[kMax], out[kMax];
    double x[kMax], y[kMax];
    for (int k = 0; k < width; ++k) {
      const uint64_t h = vectors::hash64(41, width * i + k, 0), g = vectors::hash64(43, width * i + k, 0);
      x[k] = ((h >> 63) ? -1.0 : 1.0) * std::ldexp(1.0 + double(h >> 12) * 0x1p-52, int(h % 80) - 40);
      // a short divisor (a format value, as the judge's are) of either sign
      y[k] =
          static_cast<float>(((g >> 63) ? -1.0 : 1.0) * std::ldexp(1.0 + double(g >> 12) * 0x1p-52, int(g % 40) - 20));
      if (h % 23 == 0) x[k] = 0;
      a[k] = ref::Interval32::exact(x[k], x[k]);
      b[k] = ref::Interval32::exact(y[k], y[k]);
    }
    conformance::judge_lanes::operationForTest<Format::fp32>(width, TestOp::sumError, a, b, out);
    for (int k = 0; k < width; ++k) {
      const int s = ref::interval_detail::sumError(x[k], y[k], x[k] + y[k]);
      ++sums;
      nonZeroSums += s != 0;
      if (out[k].lo != s && mismatches++ == 0)
        first = "sumError(" + std::to_string(x[k]) + ", " + std::to_string(y[k]) + ")";
    }
    conformance::judge_lanes::operationForTest<Format::fp32>(width, TestOp::quotientError, a, b, out);
    for (int k = 0; k < width; ++k) {
      if (out[k].hi != 0) continue;  // left to the scalar path
      const int s = ref::interval_detail::quotientError(x[k], y[k], x[k] / y[k]);
      ++quotients;
      nonZeroQuotients += s != 0;
      if (out[k].lo != s && mismatches++ == 0)
        first = "quotientError(" + std::to_string(x[k]) + ", " + std::to_string(y[k]) + ")";
    }
  }
  EXPECT_EQ(mismatches, 0u) << first;
  // both signs occur, and the lanes decide nearly every quotient themselves
  EXPECT_GT(nonZeroSums, sums / 2);
  EXPECT_GT(nonZeroQuotients, quotients / 2);
  EXPECT_GT(quotients, 190000u);
}

TEST(IntervalLanes, ErrorSignsAreTheScalarOnes) {
  SKIP_WITHOUT_LANES();
  forEachWidth([](int width) { errorSignsCase(width); });
}

// The outward roundings the operators use (AVX-512's directed instructions on eight lanes):
// x + y and x * y rounded down and up are the scalar's nearest result nudged one double toward
// its error's sign, bit for bit (an exact zero sum rounded down may be -0 where the scalar's is
// +0: both round to the format's +0), and the quotient's error sign the operators use
// (quotientErrorOutward: on eight lanes from the fma remainder) is quotientError's, on full
// 53-bit dividends and divisors of both kinds.
void outwardCase(int width) {
  uint64_t sums = 0, inexactSums = 0, products = 0, inexactProducts = 0, quotients = 0, nonZeroQuotients = 0,
           mismatches = 0;
  std::string first;
  auto note = [&](const std::string& what) {
    if (mismatches++ == 0) first = what;
  };
  for (uint64_t i = 0; i < uint64_t(200000 / width); ++i) {
    ref::Interval32 a[kMax], b[kMax], out[kMax];
    double x[kMax], y[kMax];
    for (int k = 0; k < width; ++k) {
      const uint64_t h = vectors::hash64(53, width * i + k, 0), g = vectors::hash64(59, width * i + k, 0);
      x[k] = ((h >> 63) ? -1.0 : 1.0) * std::ldexp(1.0 + double(h >> 12) * 0x1p-52, int(h % 80) - 40);
      const double yy = ((g >> 63) ? -1.0 : 1.0) * std::ldexp(1.0 + double(g >> 12) * 0x1p-52, int(g % 40) - 20);
      y[k] = (g % 3 == 0) ? yy : static_cast<float>(yy);  // a long divisor, or a format value
      if (h % 23 == 0) x[k] = 0;
      if (h % 29 == 0) x[k] = -y[k];  // an exact zero sum
      a[k] = ref::Interval32::exact(x[k], x[k]);
      b[k] = ref::Interval32::exact(y[k], y[k]);
    }
    conformance::judge_lanes::operationForTest<Format::fp32>(width, TestOp::sumOutward, a, b, out);
    for (int k = 0; k < width; ++k) {
      const double sum = x[k] + y[k];
      const int e = ref::interval_detail::sumError(x[k], y[k], sum);
      const double lo = e < 0 ? ref::nextDown(sum) : sum, hi = e > 0 ? ref::nextUp(sum) : sum;
      ++sums;
      inexactSums += e != 0;
      if (!(same(out[k].lo, lo) || (lo == 0 && out[k].lo == 0)) || !same(out[k].hi, hi))
        note("sum " + show(a[k]) + " + " + show(b[k]) + ": lanes " + show(out[k]));
    }
    conformance::judge_lanes::operationForTest<Format::fp32>(width, TestOp::productOutward, a, b, out);
    for (int k = 0; k < width; ++k) {
      const double p = x[k] * y[k];
      const int e = ref::interval_detail::productError(x[k], y[k], p);
      ++products;
      inexactProducts += e != 0;
      if (!same(out[k].lo, e < 0 ? ref::nextDown(p) : p) || !same(out[k].hi, e > 0 ? ref::nextUp(p) : p))
        note("product " + show(a[k]) + " * " + show(b[k]) + ": lanes " + show(out[k]));
    }
    conformance::judge_lanes::operationForTest<Format::fp32>(width, TestOp::quotientErrorOutward, a, b, out);
    for (int k = 0; k < width; ++k) {
      if (out[k].hi != 0) continue;  // left to the scalar path
      const int e = ref::interval_detail::quotientError(x[k], y[k], x[k] / y[k]);
      ++quotients;
      nonZeroQuotients += e != 0;
      if (out[k].lo != e) note("quotient error " + show(a[k]) + " / " + show(b[k]));
    }
  }
  EXPECT_EQ(mismatches, 0u) << first;
  // the cases are the hard ones: most results inexact, both signs
  EXPECT_GT(inexactSums, sums / 2);
  EXPECT_GT(inexactProducts, products / 2);
  EXPECT_GT(nonZeroQuotients, quotients / 2);
  // the lanes decide the quotients with a format divisor themselves (four lanes: those only)
  EXPECT_GT(quotients, 120000u);
}

TEST(IntervalLanes, OutwardRoundingsAreTheScalarErrorSigns) {
  SKIP_WITHOUT_LANES();
  forEachWidth([](int width) { outwardCase(width); });
}

// RealLanes' pow keeps its last call's operands and result: a call with either operand
// changed (the same base to another power, another base to the same power, a -0 for a +0)
// computes again, and every result is std::pow's bits.
TEST(IntervalLanes, RealPowRemembersOnlyTheSameOperands) {
  SKIP_WITHOUT_LANES();
  forEachWidth([](int width) {
    const double bases[] = {1.5, 1.5, 0.3, -0.0, 0.0, 0.0, 2.0, 1.5};
    const double powers[] = {2.0, 5.0, 5.0, -1.0, -1.0, -1.0, 0.5, 2.0};
    size_t checked = 0;
    for (size_t c = 0; c < std::size(bases); ++c) {
      ref::Interval32 a[8], b[8], out[8];
      for (int k = 0; k < width; ++k) {
        // every lane its own base (k), so a lane's stale result shows
        a[k] = ref::Interval32::exact(bases[c] * (1 + k), bases[c] * (1 + k));
        b[k] = ref::Interval32::exact(powers[c], powers[c]);
      }
      conformance::judge_lanes::operationForTest<Format::fp32>(width, TestOp::realPow, a, b, out);
      for (int k = 0; k < width; ++k, ++checked)
        EXPECT_TRUE(same(out[k].lo, std::pow(a[k].lo, b[k].lo)))
            << "pow(" << a[k].lo << ", " << b[k].lo << ") call " << c << " lane " << k << ": " << out[k].lo;
    }
    EXPECT_EQ(checked, std::size(bases) * width);
  });
}

// The lanes' summary of the device values (judge_lanes::Summary: the errors, resolution, margin
// and containment judgeBatch takes from the lanes) against judge()'s one vector at a time, bit
// for bit, on made-up intervals, model values and device values that reach every branch:
// point intervals with the value off and on their centre, intervals centred on 0, unbounded
// and half-infinite ones, NaN flags, ties in |model| between channels, NaN and infinite model
// and device values. (The BRDF's own outputs reach few of these: JudgeBatchIsJudge... sees no
// point interval.)
template <Format F>
void summaryCase(int width) {
  const double values[] = {0.0, -0.0, 0.25, -0.25, 1.0, 3.0e-5, 1.0e-9, 0.7, -1.5, 65504.0};
  auto pick = [&](uint64_t h) { return values[h % std::size(values)]; };
  uint64_t mismatches = 0, points = 0, offCentre = 0, unbounded = 0, nanMargins = 0;
  std::string first;
  for (uint64_t i = 0; i < 20000; ++i) {
    std::array<ref::Interval<F>, 3> iv[8];
    std::array<double, 3> model[8];
    float device[24];
    for (int k = 0; k < width; ++k)
      for (int c = 0; c < 3; ++c) {
        const uint64_t h = vectors::hash64(61, i * 8 + k, c);
        const double a = pick(h >> 8), b = pick(h >> 16);
        const double lo = std::min(a, b), hi = std::max(a, b);
        switch (h % 8) {
          case 0: iv[k][c] = ref::Interval<F>::exact(a, a); break;  // a point
          case 1: iv[k][c] = ref::Interval<F>::exact(-ref::kInf, ref::kInf, (h >> 24) % 2); break;
          case 2: iv[k][c] = ref::Interval<F>::exact(-std::fabs(a), std::fabs(a)); break;  // centred on 0
          case 3: iv[k][c] = ref::Interval<F>::exact(lo, ref::kInf); break;
          default: iv[k][c] = ref::Interval<F>::exact(lo, hi, (h >> 24) % 5 == 0); break;
        }
        // the model: a value, its negation in another channel (a tie in |model|), NaN or inf
        const uint64_t g = h >> 32;
        model[k][c] = g % 11 == 0              ? std::nan("")
                      : g % 13 == 0            ? -ref::kInf
                      : (c == 1 && g % 3 == 0) ? -model[k][0]
                                               : pick(g >> 4);
        // the device: the centre, a bound, beyond it, a model value, NaN or inf
        const double centre = 0.5 * (iv[k][c].lo + iv[k][c].hi);
        const uint64_t e = g >> 12;
        double d = e % 6 == 0 ? centre : e % 6 == 1 ? iv[k][c].lo : e % 6 == 2 ? iv[k][c].hi + 0.125 : pick(e >> 4);
        if (e % 17 == 0) d = std::nan("");
        if (e % 19 == 0) d = ref::kInf;
        device[3 * k + c] = static_cast<float>(d);
        if (iv[k][c].lo == iv[k][c].hi) {
          ++points;
          offCentre += device[3 * k + c] != iv[k][c].lo;
        }
      }
    conformance::judge_lanes::Summary lanes[8];
    conformance::judge_lanes::summarizeForTest<F>(width, iv, model, device, lanes);
    for (int k = 0; k < width; ++k) {
      const auto one = conformance::summaryForTest<F>(iv[k], model[k], &device[3 * k]);
      const auto& l = lanes[k];
      auto sameOrBothNan = [](double x, double y) { return same(x, y) || (std::isnan(x) && std::isnan(y)); };
      const bool ok = sameOrBothNan(l.relError, one.relError) && sameOrBothNan(l.ulpError, one.ulpError) &&
                      sameOrBothNan(l.resolution, one.resolution) && sameOrBothNan(l.margin, one.margin) &&
                      l.inside == one.inside && l.modelNonFinite == one.modelNonFinite &&
                      l.deviceNonFinite == one.deviceNonFinite && l.unbounded == one.unbounded;
      unbounded += one.unbounded;
      nanMargins += std::isnan(one.margin);
      if (!ok && mismatches++ == 0)
        first = "case " + std::to_string(i) + " lane " + std::to_string(k) + ": lanes rel " +
                std::to_string(l.relError) + " ulp " + std::to_string(l.ulpError) + " res " +
                std::to_string(l.resolution) + " margin " + std::to_string(l.margin) + " inside " +
                std::to_string(l.inside) + "; one at a time rel " + std::to_string(one.relError) + " ulp " +
                std::to_string(one.ulpError) + " res " + std::to_string(one.resolution) + " margin " +
                std::to_string(one.margin) + " inside " + std::to_string(one.inside);
    }
  }
  EXPECT_EQ(mismatches, 0u) << first;
  // the cases reach the branches the BRDF's outputs do not
  EXPECT_GT(offCentre, 1000u);
  EXPECT_GT(points - offCentre, 1000u);
  EXPECT_GT(unbounded, 1000u);
  EXPECT_GT(nanMargins, 100u);
}

TEST(IntervalLanes, SummaryIsJudgesOneVectorAtATime) {
  SKIP_WITHOUT_LANES();
  forEachWidth([](int width) {
    summaryCase<Format::fp32>(width);
    summaryCase<Format::fp16>(width);
  });
}

// judgeBatch against judge(), every field.
bool sameJudgement(const conformance::Judgement& a, const conformance::Judgement& b, std::string* why) {
  auto sameOrBothNan = [](double x, double y) { return same(x, y) || (std::isnan(x) && std::isnan(y)); };
  bool ok = a.verdict == b.verdict && a.spelling == b.spelling && a.deviceNonFinite == b.deviceNonFinite &&
            a.modelNonFinite == b.modelNonFinite && a.unbounded == b.unbounded &&
            sameOrBothNan(a.relError, b.relError) && sameOrBothNan(a.ulpError, b.ulpError) &&
            sameOrBothNan(a.margin, b.margin) && sameOrBothNan(a.resolution, b.resolution);
  for (int c = 0; c < 3; ++c)
    ok = ok && same(a.lo[c], b.lo[c]) && same(a.hi[c], b.hi[c]) && a.admitsNan[c] == b.admitsNan[c] &&
         sameOrBothNan(a.reference[c], b.reference[c]) && sameOrBothNan(a.device[c], b.device[c]);
  if (!ok)
    *why = "judgeBatch [" + std::to_string(a.lo[0]) + ", " + std::to_string(a.hi[0]) + "] verdict " +
           std::to_string(int(a.verdict)) + ", judge [" + std::to_string(b.lo[0]) + ", " + std::to_string(b.hi[0]) +
           "] verdict " + std::to_string(int(b.verdict)) + "; model " +
           show(ref::Interval32::exact(a.reference[0], a.reference[1])) + " " +
           show(ref::Interval32::exact(a.reference[2], a.reference[2])) + " vs " +
           show(ref::Interval32::exact(b.reference[0], b.reference[1])) + " " +
           show(ref::Interval32::exact(b.reference[2], b.reference[2]));
  return ok;
}

// `perCategory` vectors of each category (the fixed ones up to their size) for every preset,
// format and mode; returns how many were judged.
uint64_t judgeBatchCase(int width, uint64_t perCategory) {
  uint64_t judged = 0, verdicts[3] = {}, mismatches = 0;
  std::string first;
  for (const auto& p : presets())
    for (Precision precision : {Precision::fp32, Precision::fp16})
      // the key alone; include mode (spellings); workflow inputs; the term probe's output
      // (judgeTermsBatch against judgeTerms); the plan-and-key form (judgeBatch against judge);
      // include mode as check --include runs it (spellings and the blends' spellings)
      for (int mode = 0; mode < 6; ++mode) {
        const ref::Format format = ref::formatOf(precision);
        const VariantKey key = resolvedFor(presetKey(p.name), precision);
        const conformance::JudgeSetup setup =
            conformance::judgeSetup(key, format, mode == 1 || mode == 5, mode == 2, mode == 5);
        std::vector<vectors::BrdfInput> in;
        for (const auto& c : vectors::categories()) {
          const uint64_t n = c.fixedCount ? std::min<uint64_t>(c.fixedCount, perCategory) : perCategory;
          for (uint64_t i = 0; i < n; ++i) in.push_back(conformance::roundInput(c.make(3 + mode, i), format));
        }
        in.resize(in.size() / width * width + 3);  // not a multiple of the width: the tail is judged one at a time
        // device values: the model's, rounded (pass), nudged a few spacings (warn or fail), NaN
        std::vector<float> device(3 * in.size());
        for (size_t i = 0; i < in.size(); ++i) {
          const auto m = conformance::referenceValue(setup.plan, setup.key, in[i]);
          for (int c = 0; c < 3; ++c) {
            float d = static_cast<float>(ref::roundNearest(m[c], format));
            const uint64_t h = vectors::hash64(47, i, c);
            if (h % 5 == 1) d *= 1.0f + float(h % 7) * 0x1p-10f;
            if (h % 5 == 2) d += float(h % 3) * 0x1p-12f;
            if (h % 97 == 3) d = std::nanf("");
            device[3 * i + c] = d;
          }
        }
        std::vector<conformance::Judgement> batch(in.size());
        if (mode == 3)
          conformance::judgeTermsBatch(setup.plan, setup.key, format, in, device.data(), 3, batch.data());
        else if (mode == 4)
          conformance::judgeBatch(setup.plan, setup.key, format, in, device.data(), 3, batch.data());
        else
          conformance::judgeBatch(setup, in, device.data(), 3, batch.data());
        for (size_t i = 0; i < in.size(); ++i) {
          const conformance::Judgement one =
              mode == 3   ? conformance::judgeTerms(setup.plan, setup.key, format, in[i], &device[3 * i])
              : mode == 4 ? conformance::judge(setup.plan, setup.key, format, in[i], &device[3 * i])
                          : conformance::judge(setup, in[i], &device[3 * i]);
          std::string why;
          if (!sameJudgement(batch[i], one, &why) && mismatches++ == 0)
            first = std::string(p.name) + " " + std::string(name(precision)) + " mode " + std::to_string(mode) +
                    " vector " + std::to_string(i) + ": " + why;
          ++judged;
          ++verdicts[int(one.verdict)];
        }
      }
  std::printf("%d lanes: judgeBatch = judge on %llu vectors (%llu pass, %llu warn, %llu fail)\n", width,
              (unsigned long long)judged, (unsigned long long)verdicts[0], (unsigned long long)verdicts[1],
              (unsigned long long)verdicts[2]);
  EXPECT_EQ(mismatches, 0u) << "first: " << first;
  // the test saw every tier
  EXPECT_GT(verdicts[0], 0u);
  EXPECT_GT(verdicts[1], 0u);
  EXPECT_GT(verdicts[2], 0u);
  return judged;
}

TEST(IntervalLanes, JudgeBatchIsJudgeOnEveryPresetFormatAndCategory) {
  SKIP_WITHOUT_LANES();
  forEachWidth([](int width) { EXPECT_GE(judgeBatchCase(width, 61), 35000u); });
}

// At full size (CTest IntervalLanes1e6, label full): more than 10^6 vectors.
TEST(IntervalLanesFull, DISABLED_JudgeBatchIsJudgeOn1e6Vectors) {
  SKIP_WITHOUT_LANES();
  forEachWidth([](int width) { EXPECT_GE(judgeBatchCase(width, 16000), 1000000u); });
}

void termProbeCase(int width);

// The term probe's output on the lanes (judge_lanes::intervals with terms), against
// brdf_terms on Interval<F>, and the double model's on RealLanes against brdf_terms on double.
TEST(IntervalLanes, TermProbeIntervalsAreIntervals) {
  SKIP_WITHOUT_LANES();
  forEachWidth([](int width) { termProbeCase(width); });
}

void termProbeCase(int width) {
  for (const auto& p : presets()) {
    const VariantKey key = resolvedFor(presetKey(p.name), Precision::fp32);
    const TermPlan plan = planFor(key);
    std::vector<vectors::BrdfInput> in;
    for (const auto& c : vectors::categories())
      for (uint64_t i = 0; i < 8 && (!c.fixedCount || i < c.fixedCount); ++i) in.push_back(c.make(9, i));
    in.resize(in.size() / width * width);
    for (size_t i = 0; i < in.size(); i += width) {
      std::array<ref::Interval32, 3> out[kMax];
      std::array<double, 3> model[kMax];
      conformance::judge_lanes::intervals<Format::fp32>(plan, key, &in[i], true, {}, false, out, model);
      for (int k = 0; k < width; ++k) {
        const vectors::BrdfInput& v = in[i + k];
        auto v3 = [](const float* f) { return ref::Vec3<ref::Interval32>(f[0], f[1], f[2]); };
        ref::Inputs<ref::Interval32> x{v3(v.n), v3(v.v), v3(v.l), v3(v.albedo), v.roughness, v.metalness, v3(v.f0)};
        const auto s = ref::brdf_terms(plan, key, x);
        EXPECT_TRUE(same(s.x, out[k][0]) && same(s.y, out[k][1]) && same(s.z, out[k][2]))
            << p.name << " vector " << i + k << ": D " << show(s.x) << " vs " << show(out[k][0]);
        // the double model's terms, on the lanes and one at a time
        auto d3 = [](const float* f) { return ref::Vec3<double>(f[0], f[1], f[2]); };
        ref::Inputs<double> y{d3(v.n), d3(v.v), d3(v.l), d3(v.albedo), v.roughness, v.metalness, d3(v.f0)};
        const auto m = ref::brdf_terms(plan, key, y);
        auto sameOrNan = [](double a, double b) { return same(a, b) || (std::isnan(a) && std::isnan(b)); };
        EXPECT_TRUE(sameOrNan(m.x, model[k][0]) && sameOrNan(m.y, model[k][1]) && sameOrNan(m.z, model[k][2]))
            << p.name << " vector " << i + k << ": model D " << m.x << " vs " << model[k][0];
      }
    }
  }
}

}  // namespace
}  // namespace brdfgen
