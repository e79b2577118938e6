// Bracket<F> (model/lanes/): the filtered judge's certificate, evaluated through the same term
// templates as the model and the intervals. Each value carries, lane by lane,
//   m    the double model's value, bit for bit (RealLanes' operations: the model is free here),
//   r    an inner radius: [m - r, m + r] lies inside the interval Interval<F> computes, and
//   R    an outer radius: that interval lies inside [m - R, m + R],
//   bad  where neither is claimed (the interval may be unbounded, NaN, overflow or underflow).
// So a device value within r of m is inside the full judge's interval without computing it
// (Shewchuk's filter: a cheap certified test first, the exact one only where it cannot decide),
// and R bounds the margin the full judge would report. Every rule below is an argument about
// the exact range of the operation over its operands' intervals (which the interval encloses,
// rounded outward, and widened by the spec's allowance) and is written beside the rule. Each
// rule's own double roundings are covered by settle()'s relative slack of 2^-40 (r down, R up),
// and the model's own rounding error by |m - exact| <= 2^-44 |m| (one rounding, or a faithful
// library function's error, is 2^-52). The rules assume the spec tier (looseness 0). Where a
// rule would need a case it does not argue (a divisor near 0, a logarithm's argument near 0,
// an exponential near underflow or overflow, a NaN), the lane is `bad` and the full judge
// decides it. conformance/tests/test_filter.cpp checks m - r >= lo, hi <= m + R and the rest
// against Interval<F> on every preset and category, and that a looser inner rule fails it.
#pragma once
#include <cmath>

#include "model/format.h"
#include "model/lanes/real.h"
#include "model/lanes/simd.h"
#include "model/precision.h"

namespace brdfgen::ref {
inline namespace BRDFGEN_LANES_NS {

namespace bracket_detail {
// The rules below read these allowances; a change to their kind must revisit the rules.
static_assert(precision(Op::arithmetic, Format::fp32).kind == Allowance::Kind::correctlyRounded &&
              precision(Op::arithmetic, Format::fp16).kind == Allowance::Kind::correctlyRounded);
static_assert(precision(Op::division, Format::fp32).kind == Allowance::Kind::ulps &&
              precision(Op::division, Format::fp16).kind == Allowance::Kind::ulps);
static_assert(precision(Op::inversesqrt, Format::fp32).kind == Allowance::Kind::ulps &&
              precision(Op::inversesqrt, Format::fp16).kind == Allowance::Kind::ulps);
static_assert(precision(Op::exp, Format::fp32).kind == Allowance::Kind::ulps &&
              precision(Op::exp, Format::fp16).kind == Allowance::Kind::ulps);
static_assert(precision(Op::log, Format::fp32).absoluteFrom == 0.5 && precision(Op::log, Format::fp32).absoluteTo == 2);
static_assert(precision(Op::log, Format::fp16).absoluteFrom == 0.5 && precision(Op::log, Format::fp16).absoluteTo == 2);
}  // namespace bracket_detail

// Test hook: the inner radius scaled by this (1 in use): test_filter.cpp's mutant sets 4 and
// requires the containment test to fail.
inline thread_local double tBracketInnerScale = 1;

template <Format F>
struct Bracket {
  lanes::D m{}, r{}, R{};
  lanes::M bad{};

  Bracket() = default;
  // A literal: the model's double; the interval is the format values either side of it. (The same
  // as of()'s, on one double: the rounding, the flush and the range, taken once rather than per lane.)
  BRDFGEN_INLINE Bracket(double v) {  // NOLINT: implicit, as the other vocabularies' literals
    const double mn = traits(F).minNormal(), av = v < 0 ? -v : v;
    double e = v - roundDown(v, F);
    if (const double up = roundUp(v, F) - v; up > e) e = up;
    if (av < e + mn && av > e) e = av;  // flushable's widening to 0 (flushAndRange)
    m = lanes::splat(v);
    r = lanes::splat(0.0);
    R = lanes::splat(e);
    bad = lanes::splatM(v == v && av + e < traits(F).maxFinite ? 0 : -1);
  }
  // An input, rounded to the format as Interval<F>(double) rounds it.
  BRDFGEN_INLINE static Bracket of(lanes::D x) {
    // (without settle()'s slack for the model's rounding, which an input has not: r is 0, R exact)
    Bracket b = exact(x, lanes::splat(0.0), roundingOf(x), lanes::splatM(0));
    b.flushAndRange();
    return b;
  }
  BRDFGEN_INLINE static Bracket make(lanes::D m, lanes::D r, lanes::D R, lanes::M bad) {
    Bracket b = exact(m, r, R, bad);
    b.settle();
    return b;
  }
  // The same for an exact operation (max, min, clamp, abs):
  // the model's value is not rounded, the radii are selects and minima of the operands' (no
  // rounding either), and the bounds are the operands' (no new flush or overflow): nothing to settle.
  BRDFGEN_INLINE static Bracket exact(lanes::D m, lanes::D r, lanes::D R, lanes::M bad) {
    Bracket b;
    b.m = m;
    b.r = r;
    b.R = R;
    b.bad = bad;
    return b;
  }
  BRDFGEN_INLINE RealLanes real() const { return RealLanes::of(m); }

  // How far the format's roundings of x, down and up (Interval<F>(x)'s bounds), lie from it.
  BRDFGEN_INLINE static lanes::D roundingOf(lanes::D x) {
    using namespace lanes;
    return stdMax(x - roundDown<F>(x), roundUp<F>(x) - x);
  }
  // The format's unit u = 2^(1 - digits): a value's quantum is at most u |x| (normal) or the
  // subnormal spacing; qU is that bound, with room for its own rounding.
  BRDFGEN_INLINE static lanes::D qU(lanes::D x) {
    using namespace lanes;
    return stdMax(fabs(x) * splat(unit() * (1 + 0x1p-30)), splat(traits(F).minSubnormal()));
  }
  // The quantum at a magnitude no larger than the value's: a lower bound of its quantum
  // (quantum is non-decreasing in |x|).
  BRDFGEN_INLINE static lanes::D qAtLeast(lanes::D magnitude) {
    using namespace lanes;
    return lanes::quantum<F>(stdMax(magnitude, splat(0.0)));
  }
  // What an allowance of k ULPs at each bound leaves certain, inward and outward, for a bound
  // whose magnitude lies in [lo, hi]: the bound moves k quanta of its own magnitude outward and
  // is rounded back inward to the format, which takes at most a quantum of the moved bound's
  // magnitude (<= hi (1 + (k + 1) u), a binade above the bound's where it crosses one).
  BRDFGEN_INLINE static lanes::D inwardCredit(lanes::D k, lanes::D lo, lanes::D hi) {
    using namespace lanes;
    const D moved = hi * (splat(1.0) + (k + splat(1.0)) * splat(unit()));
    return stdMax(splat(0.0), k * qAtLeast(lo) - qU(moved));
  }
  BRDFGEN_INLINE static lanes::D outwardWidth(lanes::D k, lanes::D hi) {
    using namespace lanes;
    return (k + splat(1.0)) * qU(hi * (splat(1.0) + (k + splat(1.0)) * splat(unit())));
  }
  static constexpr double unit() {
    double r = 1;
    for (int i = 1; i < traits(F).digits; ++i) r /= 2;
    return r;
  }
  // The slack of every rule (see the header), the flush of a result that may reach the
  // subnormal range (Interval<F>::flushable widens such an interval to 0), and the lanes no rule
  // covers (a bound that may round to infinity: beyond the largest finite).
  BRDFGEN_INLINE void settle() {
    using namespace lanes;
    const D am = fabs(m);
    r = stdMax(splat(0.0), r * splat((1 - 0x1p-40) * tBracketInnerScale) - am * splat(0x1p-44));
    R = R * splat(1 + 0x1p-40) + am * splat(0x1p-44);
    flushAndRange();
  }
  // Interval<F>::flushable's widening to 0 where the interval may reach the subnormal range: the
  // interval, within [m - R, m + R], is then within [min(m - R, 0), max(m + R, 0)], so within
  // max(R, |m|) of m (0 lies |m| from it; this was R + |m| + the least normal, which doubled the
  // radius of a positive value whose interval may reach near 0: fp16's D at its peak); and `bad`
  // where a bound may round to infinity (NaN or infinite m or R fail the comparison too).
  BRDFGEN_INLINE void flushAndRange() {
    using namespace lanes;
    const D am = fabs(m);
    R = select(am < R + splat(traits(F).minNormal()), stdMax(R, am), R);
    bad |= ~(am + R < splat(traits(F).maxFinite));
  }
};

// ---- + - * / ---------------------------------------------------------------------------
// -x: exact.
template <Format F>
BRDFGEN_INLINE Bracket<F> operator-(const Bracket<F>& a) {
  Bracket<F> r = a;  // (exact: nothing to settle)
  r.m = -a.m;
  return r;
}
// a + b: the exact sum over the operands' intervals holds [ma + mb -+ (ra + rb)] and lies in
// [ma + mb -+ (Ra + Rb)]; rounding outward adds at most a quantum of the larger bound.
template <Format F>
BRDFGEN_INLINE Bracket<F> operator+(const Bracket<F>& a, const Bracket<F>& b) {
  using namespace lanes;
  const D m = a.m + b.m, R = a.R + b.R;
  return Bracket<F>::make(m, a.r + b.r, R + Bracket<F>::qU(fabs(m) + R), a.bad | b.bad);
}
template <Format F>
BRDFGEN_INLINE Bracket<F> operator-(const Bracket<F>& a, const Bracket<F>& b) {
  return a + (-b);
}
// a * b: at the corners (ma +- ra)(mb +- rb) chosen by sign the product reaches
// ma mb +- (|mb| ra + |ma| rb - ra rb); it stays within |ma| Rb + |mb| Ra + Ra Rb of ma mb.
template <Format F>
BRDFGEN_INLINE Bracket<F> operator*(const Bracket<F>& a, const Bracket<F>& b) {
  using namespace lanes;
  const D m = a.m * b.m, am = fabs(a.m), bm = fabs(b.m);
  const D inner = stdMax(splat(0.0), bm * a.r + am * b.r - a.r * b.r);
  const D outer = am * b.R + bm * a.R + a.R * b.R;
  return Bracket<F>::make(m, inner, outer + Bracket<F>::qU(fabs(m) + outer), a.bad | b.bad);
}
// a / b: only where b's interval keeps within the divisor range the spec bounds (else the
// interval is unbounded) and within half of |mb| of it. The quotient over the operands' intervals
// reaches q -+ (ra + |q| rb) / (|mb| + rb) and stays within (Ra + |q| Rb) / (|mb| - Rb);
// then the allowance of k ULPs at each bound (inwardCredit, outwardWidth).
template <Format F>
BRDFGEN_INLINE Bracket<F> operator/(const Bracket<F>& a, const Bracket<F>& b) {
  using namespace lanes;
  constexpr Allowance p = precision(Op::division, F);
  const D bm = fabs(b.m), q = a.m / b.m, aq = fabs(q), inv = splat(1.0) / bm;
  // (|ma| / |mb| is |q| to within its rounding, which the slack covers; 1 / (|mb| + rb) >=
  // (1 - rb / |mb|) / |mb|, and 1 / (|mb| - Rb) <= (1 + 2 Rb / |mb|) / |mb| for Rb <= |mb| / 2)
  const M bad = a.bad | b.bad | (bm - b.R <= splat(1.0 / p.divisorMax() * (1 + 0x1p-20))) |
                (bm + b.R >= splat(p.divisorMax() * (1 - 0x1p-20))) | (b.R * splat(2.0) >= bm);
  const D range = (a.r + aq * b.r) * inv * stdMax(splat(0.0), splat(1.0) - b.r * inv);
  const D outer = (a.R + aq * b.R) * inv * (splat(1.0) + splat(2.0) * b.R * inv);
  const D k = splat(p.ulps);
  const D inner = range + Bracket<F>::inwardCredit(k, aq - outer, aq + outer);
  return Bracket<F>::make(q, inner, outer + Bracket<F>::outwardWidth(k, aq + outer), bad);
}
#define BRDFGEN_BRACKET_WITH_DOUBLE(op)                                  \
  template <Format F>                                                    \
  BRDFGEN_INLINE Bracket<F> operator op(const Bracket<F>& a, double b) { \
    return a op Bracket<F>(b);                                           \
  }                                                                      \
  template <Format F>                                                    \
  BRDFGEN_INLINE Bracket<F> operator op(double a, const Bracket<F>& b) { \
    return Bracket<F>(a) op b;                                           \
  }
BRDFGEN_BRACKET_WITH_DOUBLE(+)
BRDFGEN_BRACKET_WITH_DOUBLE(-)
BRDFGEN_BRACKET_WITH_DOUBLE(*)
BRDFGEN_BRACKET_WITH_DOUBLE(/)
#undef BRDFGEN_BRACKET_WITH_DOUBLE

// ---- exact functions --------------------------------------------------------------------
// max(a, b): where one operand's interval lies wholly above the other's, the result's interval
// is that one's; elsewhere [max(lo_a, lo_b), max(hi_a, hi_b)] holds max(ma, mb) -+ min(ra, rb)
// and lies within max(Ra, Rb) of it. (The model's value is the library's fmax, RealLanes'.)
template <Format F>
BRDFGEN_INLINE Bracket<F> maxOrMin(const Bracket<F>& a, const Bracket<F>& b, lanes::D m, bool isMax) {
  using namespace lanes;
  const M aAbove = a.m - a.R > b.m + b.R, bAbove = b.m - b.R > a.m + a.R;
  const M aWins = isMax ? aAbove : bAbove, bWins = isMax ? bAbove : aAbove;
  const D inner = select(aWins, a.r, select(bWins, b.r, stdMin(a.r, b.r)));
  const D outer = select(aWins, a.R, select(bWins, b.R, stdMax(a.R, b.R)));
  return Bracket<F>::exact(m, inner, outer, a.bad | b.bad);
}
template <Format F>
BRDFGEN_INLINE Bracket<F> max(const Bracket<F>& a, const Bracket<F>& b) {
  return maxOrMin(a, b, max(a.real(), b.real()).v, true);
}
template <Format F>
BRDFGEN_INLINE Bracket<F> min(const Bracket<F>& a, const Bracket<F>& b) {
  return maxOrMin(a, b, min(a.real(), b.real()).v, false);
}
template <Format F>
BRDFGEN_INLINE Bracket<F> max(const Bracket<F>& a, double b) {
  return max(a, Bracket<F>(b));
}
template <Format F>
BRDFGEN_INLINE Bracket<F> min(const Bracket<F>& a, double b) {
  return min(a, Bracket<F>(b));
}
template <Format F>
BRDFGEN_INLINE Bracket<F> clamp(const Bracket<F>& x, const Bracket<F>& lo, const Bracket<F>& hi) {
  // the model's clamp (std::min(std::max(x, lo), hi), RealLanes'), the bounds' rules of max and min
  const Bracket<F> r = min(max(x, lo), hi);
  return Bracket<F>::exact(clamp(x.real(), lo.real(), hi.real()).v, r.r, r.R, r.bad);
}
// saturate: 1-Lipschitz, so within R of the model's value; [m -+ r] stays inside where it
// stays within [0, 1], which min(r, m, 1 - m) ensures.
template <Format F>
BRDFGEN_INLINE Bracket<F> saturate(const Bracket<F>& x) {
  using namespace lanes;
  const D m = saturate(x.real()).v;
  return Bracket<F>::make(m, stdMin(x.r, stdMin(m, splat(1.0) - m)), x.R, x.bad);
}
// abs: 1-Lipschitz; [|m| -+ min(r, |m|)] is inside [0, max(|lo|, |hi|)] where x's interval
// holds 0, and inside x's interval (or its negation) elsewhere.
template <Format F>
BRDFGEN_INLINE Bracket<F> abs(const Bracket<F>& x) {
  using namespace lanes;
  const D m = fabs(x.m);
  return Bracket<F>::exact(m, stdMin(x.r, m), x.R, x.bad);
}
// hull of two spellings of one value: either one's inner bracket is inside the hull, and the
// hull within the wider outer bracket, both taken about the first one's model value.
template <Format F>
BRDFGEN_INLINE Bracket<F> hullAbout(const Bracket<F>& a, const Bracket<F>& b) {
  using namespace lanes;
  const D shift = fabs(b.m - a.m);
  return Bracket<F>::make(a.m, stdMax(a.r, b.r - shift), stdMax(a.R, b.R + shift), a.bad | b.bad);
}
template <Format F>
BRDFGEN_INLINE Bracket<F> mix(const Bracket<F>& a, const Bracket<F>& b, const Bracket<F>& t) {
  // Interval<F>'s mix is the hull of its two lowerings; the model's is the first
  return hullAbout(a * (1.0 - t) + b * t, a + (b - a) * t);
}

// ---- square roots ------------------------------------------------------------------------
// inversesqrt(x), x's interval positive and within half of mx of it: t^-1/2 falls, so over
// [mx -+ rx] it reaches at least rx / 2 (mx + rx)^-3/2 either side of mx^-1/2, and over [mx -+ Rx]
// at most Rx / 2 (mx - Rx)^-3/2;
// then the allowance as the quotient's, and the result's lower bound is kept >= 0 (r <= m).
template <Format F>
BRDFGEN_INLINE Bracket<F> rsqrt(const Bracket<F>& x) {
  using namespace lanes;
  constexpr Allowance p = precision(Op::inversesqrt, F);
  const D m = rsqrt(x.real()).v;
  // (mx + r)^-1/2 >= m (1 - r m^2 / 2) and (mx - R)^-1/2 <= m (1 + R m^2) for R m^2 <= 1/2, m^2
  // being 1 / mx to within the model's roundings (the slack)
  const D m2 = m * m;
  const M bad = x.bad | (x.m - x.R <= splat(0.0)) | (x.R * m2 > splat(0.5));
  const D gHi = m * stdMax(splat(0.0), splat(1.0) - splat(0.5) * x.r * m2), gLo = m * (splat(1.0) + x.R * m2);
  const D range = splat(0.5) * x.r * gHi * gHi * gHi;
  const D outer = splat(0.5) * x.R * gLo * gLo * gLo;
  const D k = splat(p.ulps);
  const D inner = range + Bracket<F>::inwardCredit(k, m - outer, m + outer);
  return Bracket<F>::make(m, stdMin(inner, m), outer + Bracket<F>::outwardWidth(k, m + outer), bad);
}
// sqrt: Interval<F>'s is 1 / inversesqrt(x); the model's is the library's square root, within
// two double roundings of that quotient's model value (the difference moves the bracket).
template <Format F>
BRDFGEN_INLINE Bracket<F> sqrt(const Bracket<F>& x) {
  const Bracket<F> q = Bracket<F>(1.0) / rsqrt(x);
  const lanes::D m = sqrt(x.real()).v, shift = lanes::fabs(q.m - m);
  return Bracket<F>::make(m, q.r - shift, q.R + shift, q.bad);
}

// ---- exponentials and logarithms ------------------------------------------------------------
// exp2 / exp of x (f increasing, f' = c f with c = ln 2 or 1): over [mx -+ rx] f reaches
// f(mx) -+ c rx f(mx - rx) >= c rx m (1 - c rx); over [mx -+ Rx] it stays within
// f(mx) (e^(c Rx) - 1) <= m ((1 - c Rx / 8)^-8 - 1) (as (1 - y/8)^8 <= e^-y for y < 8; Rx <= 4
// here). The allowance, (ulps + perAbsX |t|) ULPs at each bound t, is credited at its least
// (|t| >= |mx| - Rx) inward and its most outward, in quanta that are subnormal spacings near 0
// (qAtLeast, qU): so Interval<F>'s upper bound taken at x.lo where the result underflows is
// within them too. The lower bound is kept >= 0 (r <= m).
// The rule about an exponent t whose exact value has |t| in [tLo, tHi] and whose interval holds
// [t -+ r] and lies in [t -+ R]; m is f(t), the model's value.
template <Format F>
BRDFGEN_INLINE Bracket<F> expRule(lanes::D tLo, lanes::D tHi, lanes::D r, lanes::D R, lanes::M bad, lanes::D m,
                                  double c) {
  using namespace lanes;
  constexpr Allowance p = precision(Op::exp, F);
  bad |= R > splat(4.0);
  const D range = splat(c) * r * m * stdMax(splat(0.0), splat(1.0) - splat(c) * r);
  const D z = splat(1.0) - splat(c / 8) * stdMin(R, splat(4.0)), z2 = z * z, z4 = z2 * z2;
  const D outer = m * (splat(1.0) / (z4 * z4) - splat(1.0));
  const D kLeast = splat(p.ulps) + splat(p.ulpsPerAbsX) * stdMax(splat(0.0), tLo - R);
  const D kMost = splat(p.ulps) + splat(p.ulpsPerAbsX) * (tHi + R);
  const D inner = range + Bracket<F>::inwardCredit(kLeast, m - outer, m + outer);
  return Bracket<F>::make(m, stdMin(inner, m), outer + Bracket<F>::outwardWidth(kMost, m + outer), bad);
}
template <Format F>
BRDFGEN_INLINE Bracket<F> expBracket(const Bracket<F>& x, lanes::D m, double c) {
  const lanes::D at = lanes::fabs(x.m);
  return expRule<F>(at, at, x.r, x.R, x.bad, m, c);
}
template <Format F>
BRDFGEN_INLINE Bracket<F> exp2(const Bracket<F>& x) {
  return expBracket(x, exp2(x.real()).v, 0.6931471805599453);
}
template <Format F>
BRDFGEN_INLINE Bracket<F> exp(const Bracket<F>& x) {
  return expBracket(x, exp(x.real()).v, 1.0);
}
// log2 / log of x, x's interval positive (f increasing, concave, f' = c / t with c = 1/ln 2 or
// 1): over [mx -+ rx] f reaches at least c rx / (mx + rx) either side; over [mx -+ Rx] it stays
// within c Rx / (mx - Rx). The allowance: an absolute error inside [0.5, 2] (less the quantum of
// the format's rounding back inward), 3 ULPs outside it (as the quotient's), the lesser of the two
// inward and the larger outward where the bound may fall in either.
// The rule with |f(mx)| known to lie in [amLo, amHi] (the exact value's magnitude): the
// result's radii about the exact f(mx), and where the rule does not hold.
template <Format F>
struct LogRadii {
  lanes::D r, R;
  lanes::M bad;
};
template <Format F>
BRDFGEN_INLINE LogRadii<F> logRule(const Bracket<F>& x, lanes::D amLo, lanes::D amHi, double c) {
  using namespace lanes;
  constexpr Allowance p = precision(Op::log, F);
  const D lower = x.m - x.R, upper = x.m + x.R;
  const M bad = x.bad | (lower <= splat(0.0));
  const D range = splat(c) * x.r / (x.m + x.r);
  const D outer = splat(c) * x.R / stdMax(lower, splat(0x1p-1000));
  const D absErr = splat(p.absolute());
  const D creditAbs = stdMax(splat(0.0), absErr - Bracket<F>::qU(amHi + outer + absErr));
  const D creditUlps = Bracket<F>::inwardCredit(splat(p.ulps), amLo - outer, amHi + outer);
  const M inside = (lower >= splat(p.absoluteFrom)) & (upper <= splat(p.absoluteTo));
  const M outside = (upper < splat(p.absoluteFrom)) | (lower > splat(p.absoluteTo));
  const D credit = select(inside, creditAbs, select(outside, creditUlps, stdMin(creditAbs, creditUlps)));
  const D widen =
      stdMax(absErr + Bracket<F>::qU(amHi + outer + absErr), Bracket<F>::outwardWidth(splat(p.ulps), amHi + outer));
  return {range + credit, outer + widen, bad};
}
template <Format F>
BRDFGEN_INLINE Bracket<F> logBracket(const Bracket<F>& x, lanes::D m, double c) {
  const lanes::D am = lanes::fabs(m);
  const LogRadii<F> l = logRule(x, am, am, c);
  return Bracket<F>::make(m, l.r, l.R, l.bad);
}
template <Format F>
BRDFGEN_INLINE Bracket<F> log2(const Bracket<F>& x) {
  return logBracket(x, log2(x.real()).v, 1.4426950408889634 * (1 + 0x1p-50));
}
template <Format F>
BRDFGEN_INLINE Bracket<F> log(const Bracket<F>& x) {
  return logBracket(x, log(x.real()).v, 1.0);
}
// pow(x, y) from the top of x's interval, X = mx + Rx, where pow's own rule (below) does not hold
// (x's interval may reach 0 or below, or y log2(x) is too wide for exp2's rule): for mx >= 0, y's
// interval positive (its least value y_lo >= my - Ry not so small that y log2(x) could be
// subnormal) and X below 1/2 (log2's allowance in ULPs up to it) and normal. Interval<F>'s log2 has the lower
// bound -inf (where x's interval reaches 0: log2(0) = -inf; below 0 it also admits NaN, which the
// bracket does not speak of: the filter decides finite device values only) or a finite one (x's
// lower bound in (0, X]), so y log2(x) is [t_lo, t_hi] with t_lo >= -inf and exp2 of it is
// [lo', hi'] with lo' >= 0 and hi' = max(u(t_hi), u(t_lo) or u(-max)), u(t) exp2's upper bound at
// t, the exact value plus (ulps + ulpsPerAbsX |t|) quanta. u is quasi-convex for t <= 0 (in the
// subnormal range 2^t + k(t) q falls, then rises; from the least normal up, 2^t outgrows the
// allowance's fall within each binade and the quantum doubles at each power of two), so over
// [-max, T], T >= t_hi, hi' <= max(u(-max), u(T)). So the inner radius is 0 (lo' may be m
// itself) and the outer radius bounds hi' (powFromTheTopOuter).
template <Format F>
BRDFGEN_INLINE lanes::M powFromTheTop(const Bracket<F>& x, const Bracket<F>& y) {
  using namespace lanes;
  const D X = x.m + x.R;
  return ~x.bad & ~y.bad & (x.m >= splat(0.0)) & (X >= splat(0x1p-1022)) &
         (X < splat(precision(Op::log, F).absoluteFrom)) & (y.m - y.R >= splat(0x1p-8));
}
// The bound of hi' above (the rule's lanes only). Each step is an upper bound of the interval's:
// - log2(X) <= L from X's bits (as pow's rule below); log2 at any b <= X is <= L < 0, and its
//   upper bound, within ulps + 1 quanta of |log2 b| >= 1 (the allowance, then rounding down to the
//   format), is <= L (1 - (ulps + 1) u) =: Lu, the double roundings within 2^-40;
// - the product's upper bound (at y's least value, log2's being negative), rounded up to the
//   format: <= y_lo Lu (1 - u) =: T < 0;
// - u(T) <= 2^T (1 + (k + 1) u) + (k + 1) qmin, k = ulps + ulpsPerAbsX |T|, with 2^T <= 2^trunc(T);
// - u(-max) <= (kmax + 1) qmin, kmax = ulps + ulpsPerAbsX max.
template <Format F>
BRDFGEN_INLINE lanes::D powFromTheTopOuter(const Bracket<F>& x, const Bracket<F>& y, lanes::D m) {
  using namespace lanes;
  constexpr Allowance lg = precision(Op::log, F), ex = precision(Op::exp, F);
  constexpr double u = Bracket<F>::unit(), qmin = traits(F).minSubnormal();
  const D X = x.m + x.R;
  const M xb = asM(X);
  const D e = __builtin_convertvector(((xb >> 52) & splatM(0x7ff)) - splatM(1023), D);
  const D s1 = asD((xb & splatM((int64_t{1} << 52) - 1)) | splatM(int64_t{1023} << 52)) - splat(1.0);
  const D L = e + stdMin(splat(1.0), s1 * splat(1.4426950408889634 * (1 + 0x1p-50)));
  const D Lu = L * splat((1 - (lg.ulps + 1) * u) * (1 - 0x1p-40));
  const D T = (y.m - y.R) * Lu * splat((1 - u) * (1 - 0x1p-40));
  // 2^trunc(T) >= 2^T (T < 0), the exponent kept >= -1022 (where 2^T is below every quantum)
  const M n = __builtin_convertvector(T, M);
  const D p2 = asD((select(n < splatM(-1022), splatM(-1022), n) + splatM(1023)) << 52);
  const D k = splat(ex.ulps + 1) + splat(ex.ulpsPerAbsX) * fabs(T);
  const D atT = p2 * (splat(1.0) + k * splat(u)) + k * splat(qmin);
  const D atMax = splat((ex.ulps + ex.ulpsPerAbsX * traits(F).maxFinite + 1) * qmin);
  return stdMax(stdMax(atT, atMax) * splat(1 + 0x1p-30), m);
}

// pow: Interval<F>'s is exp2(y * log2(x)), so the bracket is that expression's: log2's rule, the
// product's and exp2's, each about the exact value (so the model's pow, within an ULP of it, is
// the centre), with log2(mx) bounded from mx's bits rather than computed.
// (the last call's operands, bit for bit, and result, as RealLanes' pow keeps its: the same
// operands again, G_SchlickGGX's pow(r + 1, 2) for n.l after n.v, give the same result)
template <Format F>
BRDFGEN_INLINE Bracket<F> pow(const Bracket<F>& x, const Bracket<F>& y) {
  using namespace lanes;
  static thread_local M last[8];
  static thread_local Bracket<F> result;
  static thread_local bool valid;
  const M now[8] = {asM(x.m), asM(x.r), asM(x.R), x.bad, asM(y.m), asM(y.r), asM(y.R), y.bad};
  if (valid) {
    M same = splatM(-1);
    for (int i = 0; i < 8; ++i) same &= now[i] == last[i];
    if (all(same)) return result;
  }
  const D m = pow(x.real(), y.real()).v;
  // log2(mx) from mx's bits, without the library: mx = s 2^e with s in [1, 2), and
  // s - 1 <= log2(s) <= (s - 1) / ln 2 (the chord and the tangent of a concave function)
  const M xb = asM(x.m);
  const D e = __builtin_convertvector(((xb >> 52) & splatM(0x7ff)) - splatM(1023), D);
  const D s1 = asD((xb & splatM((int64_t{1} << 52) - 1)) | splatM(int64_t{1023} << 52)) - splat(1.0);
  const D lLo = e + s1, lHi = e + stdMin(splat(1.0), s1 * splat(1.4426950408889634 * (1 + 0x1p-50)));
  const D amLo = select(lLo >= splat(0.0), lLo, select(lHi <= splat(0.0), -lHi, splat(0.0)));
  const D amHi = stdMax(fabs(lLo), fabs(lHi));
  const LogRadii<F> l = logRule(x, amLo, amHi, 1.4426950408889634 * (1 + 0x1p-50));
  // t = y log2(x), the product's rule with |log2(mx)| bounded, about the exact product
  const D ay = fabs(y.m);
  const D rt = stdMax(splat(0.0), ay * l.r + amLo * y.r - l.r * y.r);
  D Rt = amHi * y.R + ay * l.R + l.R * y.R;
  Rt += Bracket<F>::qU(ay * amHi + Rt);
  // exp2's rule about the exact pow, within an ULP of the model's (the slack)
  // (mx not normal and positive: log2's rule leaves it, or the exponent bits mislead: bad)
  const M xNormal = x.m >= splat(0x1p-1022);
  result = expRule<F>(ay * amLo, ay * amHi, rt, Rt, l.bad | y.bad | ~xNormal, m, 0.6931471805599453);
  // Where that rule does not hold for a small base (1 - v.h with v.h near 1: in fp16 a quarter of
  // the random vectors, whose h carries a few fp16 roundings, have an interval reaching 0 or a
  // logarithm too wide for exp2's rule) and a positive constant exponent, the bound from the top
  // of the base's interval (powFromTheTop).
  const M top = result.bad & powFromTheTop(x, y);
  if (any(top)) {
    const Bracket<F> z = Bracket<F>::make(m, splat(0.0), powFromTheTopOuter(x, y, m), splatM(0));
    result.r = select(top, z.r, result.r);
    result.R = select(top, z.R, result.R);
    result.bad = select(top, z.bad, result.bad);
  }
  for (int i = 0; i < 8; ++i) last[i] = now[i];
  valid = true;
  return result;
}
template <Format F>
BRDFGEN_INLINE Bracket<F> pow(const Bracket<F>& x, double y) {
  return pow(x, Bracket<F>(y));
}

// ---- vectors -----------------------------------------------------------------------------
// dot: Interval<F>'s is the exact sum of the products' ranges widened by err >= 3 u sum |p_i|
// (and its flush terms), then rounded outward: the products' inner radii plus 3 u sum |m_i|
// inward; outward their outer radii, 3 u of the largest magnitudes, four smallest normals (the
// flush terms) and five subnormal spacings.
template <Format F>
BRDFGEN_INLINE Bracket<F> dot(const Vec3<Bracket<F>>& a, const Vec3<Bracket<F>>& b) {
  using namespace lanes;
  constexpr double u = Bracket<F>::unit();
  const Bracket<F>* ax[3] = {&a.x, &a.y, &a.z};
  const Bracket<F>* bx[3] = {&b.x, &b.y, &b.z};
  D inner = splat(0.0), outer = splat(0.0), mag = splat(0.0);
  M bad = splatM(0);
  for (int i = 0; i < 3; ++i) {
    const D am = fabs(ax[i]->m), bm = fabs(bx[i]->m);
    inner += stdMax(splat(0.0), bm * ax[i]->r + am * bx[i]->r - ax[i]->r * bx[i]->r);
    outer += am * bx[i]->R + bm * ax[i]->R + ax[i]->R * bx[i]->R;
    mag += am * bm;
    bad |= ax[i]->bad | bx[i]->bad;
  }
  const D m =
      dot(Vec3<RealLanes>(a.x.real(), a.y.real(), a.z.real()), Vec3<RealLanes>(b.x.real(), b.y.real(), b.z.real())).v;
  inner += splat(3 * u) * mag;
  outer += splat(3 * u) * (mag + outer) + splat(4 * traits(F).minNormal() + 5 * traits(F).minSubnormal());
  return Bracket<F>::make(m, inner, outer + Bracket<F>::qU(fabs(m) + outer), bad);
}
// normalize: Interval<F>'s is the hull of x / length(x) (the model's spelling) and
// x * inversesqrt(dot(x, x)).
template <Format F>
BRDFGEN_INLINE Vec3<Bracket<F>> normalize(const Vec3<Bracket<F>>& x) {
  const Bracket<F> d = dot(x, x), is = rsqrt(d), len = sqrt(d);
  return {hullAbout(x.x / len, x.x * is), hullAbout(x.y / len, x.y * is), hullAbout(x.z / len, x.z * is)};
}

}  // namespace BRDFGEN_LANES_NS
}  // namespace brdfgen::ref
