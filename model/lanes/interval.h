// Lanes<F> (model/lanes/), the lanes form of model/interval/interval.h: BRDFGEN_LANES Interval<F>
// side by side, their outward roundings, + - * /, the exact functions, hull and mix, each giving
// lane for lane the bits of the scalar operation.
#pragma once
#include <cstdint>

#include "model/format.h"
#include "model/interval/interval.h"
#include "model/lanes/simd.h"
#include "model/math.h"
#include "model/precision.h"

namespace brdfgen::ref {
inline namespace BRDFGEN_LANES_NS {

namespace lanes {
// A sum the lanes leave to the scalar operation: a NaN sum (inf - inf), or one beyond the
// range where the scalar's TwoSum error is exact (a zero or infinite sum is exact too: TwoSum
// fails only near overflow), in two compares: NaN fails <= and is != inf. (Four lanes, where
// sumDown is TwoSum's own nudge, would need only the NaN test; the range sends a few more
// lanes to the scalar there, which gives the same bits.)
BRDFGEN_INLINE M sumLeftToScalar(D s) {
  const D ax = fabs(s);
  return ~(ax <= splat(0x1p900)) & (ax != splat(kInf));
}
// x + y rounded down and up, x * y rounded down and up: the scalar's nearest result nudged
// one double toward its error's sign (roundedSigned's nextDown/nextUp), computed by the
// directed instructions on eight lanes (an exact zero sum rounded down is -0 there, +0 in
// the scalar: rounded to the format both are +0) and from the error signs on four. Exact
// where the scalar's error is: sumLeftToScalar and the products' withinExact say where not.
// (Up: rounded up; the error sign's nudge where the instructions have no direction)
template <bool Up>
BRDFGEN_INLINE D nudged(D r, M err) {
  return Up ? select(err > 0, nextUp(r), r) : select(err < 0, nextDown(r), r);
}
template <bool Up>
BRDFGEN_INLINE D sumOutward(D x, D y) {
#if BRDFGEN_LANES_DIRECTED
  return Up ? addUp(x, y) : addDown(x, y);
#else
  const D s = x + y;
  return nudged<Up>(s, sumError(x, y, s));
#endif
}
// (on four lanes products keep the corners' error path, whose exact shortcut needs no fma:
// this serves the test there)
template <bool Up>
BRDFGEN_INLINE D productOutward(D x, D y) {
#if BRDFGEN_LANES_DIRECTED
  return Up ? mulUp(x, y) : mulDown(x, y);
#else
  const D p = x * y;
  M err;
  for (int k = 0; k < N; ++k) err[k] = interval_detail::productError(x[k], y[k], p[k]);
  return nudged<Up>(p, err);
#endif
}
BRDFGEN_INLINE D sumDown(D x, D y) { return sumOutward<false>(x, y); }
BRDFGEN_INLINE D sumUp(D x, D y) { return sumOutward<true>(x, y); }
BRDFGEN_INLINE D productDown(D x, D y) { return productOutward<false>(x, y); }
BRDFGEN_INLINE D productUp(D x, D y) { return productOutward<true>(x, y); }
}  // namespace lanes

// Lanes<F>: four (or eight) Interval<F> side by side, one per vector of a batch, so that the judge evaluates
// a term's interval operations for four (eight) vectors at once (structure of arrays: the four lower
// bounds in one register, the four upper bounds in another). Every operation gives, lane for
// lane, the bits Interval<F> gives (model/interval.h): the common path of each operation is
// the scalar one written on the lanes, with the same double operations in the same order
// (so the same roundings), or a shortcut argued where it stands to give the same bits (the
// directed instructions for an error sign's nudge, a product's or quotient's known extreme
// corners instead of all four), and a lane whose operands leave that path (a NaN flag where the
// path assumes none, a divisor that may be 0, an operand that needs the fma) is computed by
// the scalar operation itself. test_interval_lanes.cpp compares the two, lane by lane.
// The operations here are forced inline; the vocabulary's vector operations and the term
// functions are left to the compiler's inlining heuristics (some stay out of line:
// docs/performance.md). In the warn tier (interval/interval.h's tLooseness above 0) they widen
// as Interval<F>'s do: roundedSigned's quanta (loosen), withinUlps' ULPs (loosened), logSpec's
// absolute error and dot's error term; test_interval_lanes.cpp compares both tiers.
template <Format F>
struct Lanes {
  lanes::D lo{}, hi{};
  lanes::M nan{};  // -1 where a conforming device may return NaN

  Lanes() = default;
  // A literal: the same interval in every lane.
  BRDFGEN_INLINE Lanes(double v) {  // NOLINT: implicit, as Interval<F>'s
    const Interval<F> x(v);
    lo = lanes::splat(x.lo);
    hi = lanes::splat(x.hi);
    nan = lanes::splatM(x.nan ? -1 : 0);
  }
  // Four inputs, each rounded to the format as Interval<F>(double) rounds it.
  BRDFGEN_INLINE static Lanes of(lanes::D v) {
    Lanes r;
    const lanes::M isNan = lanes::isnan(v);
    r.lo = lanes::select(isNan, lanes::splat(-kInf), lanes::roundDown<F>(v));
    r.hi = lanes::select(isNan, lanes::splat(kInf), lanes::roundUp<F>(v));
    r.nan = isNan;
    r.flushable();
    return r;
  }
  BRDFGEN_INLINE static Lanes exact(lanes::D a, lanes::D b, lanes::M maybeNan) {
    Lanes r;
    r.lo = a;
    r.hi = b;
    r.nan = maybeNan;
    return r;
  }
  BRDFGEN_INLINE Interval<F> lane(int k) const { return Interval<F>::exact(lo[k], hi[k], nan[k] != 0); }
  BRDFGEN_INLINE void set(int k, const Interval<F>& x) {
    lo[k] = x.lo;
    hi[k] = x.hi;
    nan[k] = x.nan ? -1 : 0;
  }
  BRDFGEN_INLINE void flushable() {
    const lanes::D mn = lanes::splat(traits(F).minNormal()), zero = lanes::splat(0.0);
    const lanes::M touches = (lo < mn) & (hi > -mn);
    lo = lanes::select(touches, lanes::stdMin(lo, zero), lo);
    hi = lanes::select(touches, lanes::stdMax(hi, zero), hi);
  }
  // Interval<F>::roundedSigned with bounds that are not NaN (the lanes' callers make none).
  BRDFGEN_INLINE static Lanes roundedSigned(lanes::D a, lanes::M aErr, lanes::D b, lanes::M bErr, lanes::M maybeNan) {
    Lanes r;
    r.nan = maybeNan;
    r.lo = lanes::roundDown<F>(lanes::select(aErr < 0, lanes::nextDown(a), a));
    r.hi = lanes::roundUp<F>(lanes::select(bErr > 0, lanes::nextUp(b), b));
    r.loosen();
    r.flushable();
    return r;
  }
  // roundedSigned's result from bounds already rounded outward in double (lo down, hi up).
  BRDFGEN_INLINE static Lanes rounded(lanes::D down, lanes::D up, lanes::M maybeNan) {
    Lanes r;
    r.nan = maybeNan;
    r.lo = lanes::roundDown<F>(down);
    r.hi = lanes::roundUp<F>(up);
    r.loosen();
    r.flushable();
    return r;
  }
  // roundedSigned's warn tier (tLooseness k > 0): each finite bound k quanta of its own outward,
  // before the flush. (Nothing at the spec tier, k = 0.)
  BRDFGEN_INLINE void loosen() {
    if (const double k = tLooseness; k > 0) [[unlikely]] {
      lo = lanes::select(lanes::isfinite(lo), lo - lanes::splat(k) * lanes::quantum<F>(lo), lo);
      hi = lanes::select(lanes::isfinite(hi), hi + lanes::splat(k) * lanes::quantum<F>(hi), hi);
    }
  }
  // withinUlps' allowance in the warn tier: k (1 + L) + L ULPs (k itself at the spec tier), for
  // one k (a double) or one per lane (lanes::D: the scalars broadcast).
  template <class K>
  BRDFGEN_INLINE static K loosened(K k) {
    const double L = tLooseness;
    return L > 0 ? k * (1.0 + L) + L : k;
  }
  // Interval<F>::withinUlps's lowerWithin/upperWithin where the nudge stays away from the
  // ends of the double range (interval_detail::nextDownTimes' bit step); `far` marks the
  // lanes where it does not, for the caller to compute with the scalar operation.
  template <class K>
  BRDFGEN_INLINE static lanes::D lowerWithin(lanes::D x, lanes::M nudge, K k, lanes::M& far) {
    const double mx = traits(F).maxFinite;
    const lanes::D ax = lanes::fabs(x);
    far |= nudge & ~((ax >= lanes::splat(0x1p-1000)) & (ax <= lanes::splat(0x1p1000)));
    const lanes::M b = lanes::asM(x);
    lanes::D y = lanes::select(nudge, lanes::asD(lanes::stepDown(b, 4)), x);
    const lanes::M inf = lanes::isinf(y), above = y > lanes::splat(mx);
    y -= k * lanes::quantum<F>(x);
    const lanes::D r = lanes::select(y < lanes::splat(-mx), lanes::splat(-kInf), lanes::roundUp<F>(y));
    return lanes::select(inf, lanes::select(nudge, lanes::asD(lanes::stepDown(b, 4)), x),
                         lanes::select(above, lanes::splat(mx), r));
  }
  template <class K>
  BRDFGEN_INLINE static lanes::D upperWithin(lanes::D x, lanes::M nudge, K k, lanes::M& far) {
    const double mx = traits(F).maxFinite;
    const lanes::D ax = lanes::fabs(x);
    far |= nudge & ~((ax >= lanes::splat(0x1p-1000)) & (ax <= lanes::splat(0x1p1000)));
    // nextUpTimes(x, 4) = -nextDownTimes(-x, 4)
    const lanes::M b = lanes::asM(-x);
    const lanes::D stepped = -lanes::asD(lanes::stepDown(b, 4));
    lanes::D y = lanes::select(nudge, stepped, x);
    const lanes::M inf = lanes::isinf(y), below = y < lanes::splat(-mx);
    const lanes::D yInf = y;
    y += k * lanes::quantum<F>(x);
    const lanes::D r = lanes::select(y > lanes::splat(mx), lanes::splat(kInf), lanes::roundDown<F>(y));
    return lanes::select(inf, yInf, lanes::select(below, lanes::splat(-mx), r));
  }
  template <class K>
  BRDFGEN_INLINE static Lanes withinUlps(lanes::D a, lanes::M aErr, lanes::D b, lanes::M bErr, K k, lanes::M maybeNan,
                                         lanes::M& far) {
    Lanes r;
    r.nan = maybeNan;
    const K kk = loosened(k);
    r.lo = lowerWithin(a, aErr < 0, kk, far);
    r.hi = upperWithin(b, bErr > 0, kk, far);
    r.flushable();
    return r;
  }
};

namespace lanes {
// The lanes in `slow` computed by the scalar operation instead: out of line and cold, so that
// the common path of every operation (inlined into the terms) stays small. The operands and the
// result travel by value, copied only on the cold path: taken by reference (a lambda capturing
// them, say), they would have an address passed out of line, and so live in memory on the
// common path too, every intermediate interval stored and loaded again (a third of a term's
// instructions were such moves). op(x, ...) is the scalar operation on the operands' lane k.
template <Format F>
BRDFGEN_INLINE Interval<F> laneOf(const Lanes<F>& x, int k) {
  return x.lane(k);
}
template <Format F>
BRDFGEN_INLINE Vec3<Interval<F>> laneOf(const Vec3<Lanes<F>>& x, int k) {
  return {x.x.lane(k), x.y.lane(k), x.z.lane(k)};
}
template <Format F, class Op, class... A>
[[gnu::noinline, gnu::cold]] Lanes<F> scalarLanes(M slow, Lanes<F> r, Op op, A... operands) {
  for (int k = 0; k < N; ++k)
    if (slow[k]) r.set(k, op(laneOf(operands, k)...));
  return r;
}
template <Format F, class Op, class... A>
BRDFGEN_INLINE void scalarIn(M slow, Lanes<F>& r, Op op, const A&... operands) {
  if (any(slow)) [[unlikely]]
    r = scalarLanes(slow, r, op, operands...);
}
template <Format F>
BRDFGEN_INLINE M containsZero(const Lanes<F>& a) {
  return (splat(0.0) >= a.lo) & (splat(0.0) <= a.hi);
}
}  // namespace lanes

template <Format F>
BRDFGEN_INLINE Lanes<F> operator-(const Lanes<F>& a) {
  return Lanes<F>::exact(-a.hi, -a.lo, a.nan);
}

template <Format F>
BRDFGEN_INLINE Lanes<F> operator+(const Lanes<F>& a, const Lanes<F>& b) {
  using namespace lanes;
  const D inf = splat(kInf);
  const M nan = a.nan | b.nan | ((a.hi == inf) & (b.lo == -inf)) | ((a.lo == -inf) & (b.hi == inf));
  const D lo = sumDown(a.lo, b.lo), hi = sumUp(a.hi, b.hi);
  // a NaN sum (inf - inf) takes the scalar path, as a sum beyond TwoSum's exact range does
  const M slow = sumLeftToScalar(lo) | sumLeftToScalar(hi);
  Lanes<F> r = Lanes<F>::rounded(lo, hi, nan);
  scalarIn(
      slow, r, [](const Interval<F>& x, const Interval<F>& y) { return x + y; }, a, b);
  return r;
}
template <Format F>
BRDFGEN_INLINE Lanes<F> operator-(const Lanes<F>& a, const Lanes<F>& b) {
  return a + (-b);
}

namespace lanes {
// interval_detail::Bounds on the lanes: the extreme corners and the signs of their errors.
// (Initialized by none(), not by member initializers: a class's implicit constructor is not
// compiled for the pragma target of judge_lanes.cpp, and could not inline splat.)
struct Bounds {
  D lo, hi;
  M loErr, hiErr, nan;
  BRDFGEN_INLINE static Bounds none() { return {splat(kInf), splat(-kInf), splatM(0), splatM(0), splatM(0)}; }
  // Bounds::take, lane by lane: a NaN corner sets the flag; a tie keeps the corner whose
  // exact value lies farther out.
  BRDFGEN_INLINE void take(D p, M err) {
    const M isNan = lanes::isnan(p);
    nan |= isNan;
    const M lower = ~isNan & ((p < lo) | ((p == lo) & (err < loErr)));
    const M upper = ~isNan & ((p > hi) | ((p == hi) & (err > hiErr)));
    lo = select(lower, p, lo);
    loErr = select(lower, err, loErr);
    hi = select(upper, p, hi);
    hiErr = select(upper, err, hiErr);
  }
  BRDFGEN_INLINE void finish() {
    const M empty = lo > hi;
    lo = select(empty, splat(-kInf), lo);
    hi = select(empty, splat(kInf), hi);
    loErr = select(empty, splatM(0), loErr);
    hiErr = select(empty, splatM(0), hiErr);
  }
};
// productError's exact shortcut (both factors short, the product normal or a factor zero:
// the error is 0) where it applies; `slow` marks the lanes that need its fma.
BRDFGEN_INLINE M productError(D x, D y, D p, M& slow) {
  const D zero = splat(0.0);
  const M finite = isfinite(p);
#if defined(__FMA__)
  slow |= finite;  // the fma's sign: the scalar path
#else
  const M exact =
      shortSignificand(x) & shortSignificand(y) & ((fabs(p) > splat(0x1p-1022)) | (x == zero) | (y == zero));
  slow |= finite & ~exact;
#endif
  return splatM(0);
}
// interval_detail::quotientError through remainderSign's split where it applies; `slow` marks
// the lanes that need its fma.
BRDFGEN_INLINE M quotientError(D x, D y, D q, M& slow) {
  const D zero = splat(0.0);
  const M finite = isfinite(q) & isfinite(x) & isfinite(y);
  const D ax = fabs(x), aq = fabs(q);
  const M inRange = shortSignificand(y) & (ax >= splat(0x1p-900)) & (ax <= splat(0x1p900)) & (aq >= splat(0x1p-900)) &
                    (aq <= splat(0x1p900));
  const D qh = asD(asM(q) & splatM(~((int64_t{1} << 27) - 1)));
  const D ql = q - qh;
  const M rs = select(x == zero, splatM(0), sign((qh * y - x) + ql * y));
#if defined(__FMA__)
  slow |= finite & (x != zero);
#else
  slow |= finite & (x != zero) & ~inRange;
#endif
  return select(finite, -rs * sign(y), splatM(0));
}
// The sign of quotientError where withinExact holds for x and q (x non-zero) and all are
// finite: -1 where the exact x / y lies below q = x / y rounded, +1 above; on eight lanes from
// the remainder q y - x, which the fma gives exactly there (the remainder of a quotient rounded
// to nearest is a double when nothing underflows: with |x| and |q| in [2^-900, 2^900] its
// quantum is at least 2^-1005), as the scalar's remainderSign; on four from quotientError.
// `slow` marks the lanes outside that range. (The fma is written with its rounding in the
// instruction, {rn-sae}: the exact remainder is the same in every rounding, and that form tells
// it from a contracted a * b + c, which cmake/check_lanes_object.cmake refuses.)
BRDFGEN_INLINE M quotientErrorOutward(D x, D y, D q, M& slow) {
#if BRDFGEN_LANES_DIRECTED
  const M finite = isfinite(q) & isfinite(x) & isfinite(y);
  slow |= finite & (x != splat(0.0)) & ~(withinExact(x) & withinExact(q));
  const D remainder = (D)_mm512_maskz_fmsub_round_pd(__mmask8(0xff), (__m512d)q, (__m512d)y, (__m512d)x,
                                                     _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  return select(finite, -sign(remainder) * sign(y), splatM(0));
#else
  return quotientError(x, y, q, slow);
#endif
}

// productCorners / quotientCorners on the lanes: the corners xs under op with their error
// signs (error(x, y, result, slow)). Where `monotone` holds the bounds are the corners loCorner
// and hiCorner (the scalar common path); elsewhere the extremes taken as Bounds::take does. Both
// are computed where the lanes differ, and each lane takes its own, as the scalar branch would.
template <class Op, class Err>
BRDFGEN_INLINE Bounds cornerBounds(const D (&xs)[4][2], int loCorner, int hiCorner, M monotone, Op op, Err error,
                                   M& slow) {
  Bounds m = Bounds::none();
  M monotoneSlow = splatM(0);
  m.lo = op(xs[loCorner][0], xs[loCorner][1]);
  m.hi = op(xs[hiCorner][0], xs[hiCorner][1]);
  m.loErr = error(xs[loCorner][0], xs[loCorner][1], m.lo, monotoneSlow);
  m.hiErr = error(xs[hiCorner][0], xs[hiCorner][1], m.hi, monotoneSlow);
  if (all(monotone)) [[likely]] {
    slow |= monotoneSlow;
    return m;
  }
  Bounds p = Bounds::none();
  M cornerSlow = splatM(0);
  for (const auto& xy : xs) {
    const D c = op(xy[0], xy[1]);
    p.take(c, error(xy[0], xy[1], c, cornerSlow));
  }
  p.finish();
  p.lo = select(monotone, m.lo, p.lo);
  p.hi = select(monotone, m.hi, p.hi);
  p.loErr = select(monotone, m.loErr, p.loErr);
  p.hiErr = select(monotone, m.hiErr, p.hiErr);
  p.nan = select(monotone, splatM(0), p.nan);
  slow |= select(monotone, monotoneSlow, cornerSlow);
  return p;
}
}  // namespace lanes

template <Format F>
BRDFGEN_INLINE Lanes<F> operator*(const Lanes<F>& a, const Lanes<F>& b) {
  using namespace lanes;
  // productCorners: where both operands are non-negative and finite the bounds are a.lo b.lo
  // and a.hi b.hi (its common path); elsewhere the four corners, taken as Bounds::take does.
  // Both are computed and each lane takes its own, as the scalar branch would.
  const D zero = splat(0.0), inf = splat(kInf);
  M slow = splatM(0);
  const M monotone = (a.lo >= zero) & (b.lo >= zero) & (a.hi < inf) & (b.hi < inf);
  // Both operands finite and each of one sign (lo >= 0 or hi <= 0), on every lane: the extreme
  // corners are known, the lower one rounded down and the upper one up. Where both are
  // non-negative that is productCorners' common path (a.lo b.lo, a.hi b.hi); elsewhere its
  // four-corner loop keeps the smallest (value, error sign) pair, which is the corner whose
  // exact product is smallest (rounding is monotone, and of two corners rounding to one value
  // the exact smaller has the error sign no larger), and so the largest: a.lo b.hi and a.hi b.lo
  // for a <= 0 <= b, and so on. (A zero product's sign differs between corners, but the format
  // rounding makes every zero +0.)
  const M aUp = a.lo >= zero, bUp = b.lo >= zero;
  const M definite =
      (aUp | (a.hi <= zero)) & (bUp | (b.hi <= zero)) & (a.lo > -inf) & (a.hi < inf) & (b.lo > -inf) & (b.hi < inf);
  if (all(definite)) [[likely]] {
    const D loA = select(bUp, a.lo, a.hi), loB = select(aUp, b.lo, b.hi);
    const D hiA = select(bUp, a.hi, a.lo), hiB = select(aUp, b.hi, b.lo);
#if BRDFGEN_LANES_DIRECTED
    const D lo = productDown(loA, loB), hi = productUp(hiA, hiB);
    // a product of non-zero factors outside withinExact (underflow): the scalar path
    slow = ((loA != zero) & (loB != zero) & ~withinExact(lo)) | ((hiA != zero) & (hiB != zero) & ~withinExact(hi));
    Lanes<F> r = Lanes<F>::rounded(lo, hi, a.nan | b.nan);
#else
    // (four lanes: the two corners' nearest products and their error signs, as the common path
    // below computes them, exact products of short significands or the scalar path)
    const D lo = loA * loB, hi = hiA * hiB;
    const M loErr = productError(loA, loB, lo, slow), hiErr = productError(hiA, hiB, hi, slow);
    Lanes<F> r = Lanes<F>::roundedSigned(lo, loErr, hi, hiErr, a.nan | b.nan);
#endif
    scalarIn(
        slow, r, [](const Interval<F>& x, const Interval<F>& y) { return x * y; }, a, b);
    return r;
  }
  const D xs[4][2] = {{a.lo, b.lo}, {a.lo, b.hi}, {a.hi, b.lo}, {a.hi, b.hi}};
  const Bounds p = cornerBounds(
      xs, 0, 3, monotone, [](D x, D y) BRDFGEN_LAMBDA_INLINE { return x * y; },
      [](D x, D y, D r, M& s) BRDFGEN_LAMBDA_INLINE { return productError(x, y, r, s); }, slow);
  const M nan = a.nan | b.nan | p.nan | (containsZero(a) & (isinf(b.lo) | isinf(b.hi))) |
                (containsZero(b) & (isinf(a.lo) | isinf(a.hi)));
  Lanes<F> r = Lanes<F>::roundedSigned(p.lo, p.loErr, p.hi, p.hiErr, nan);
  scalarIn(
      slow, r, [](const Interval<F>& x, const Interval<F>& y) { return x * y; }, a, b);
  return r;
}

template <Format F>
BRDFGEN_INLINE Lanes<F> operator/(const Lanes<F>& a, const Lanes<F>& b) {
  using namespace lanes;
  // Interval<F>'s operator/: a divisor that may be 0 takes the scalar path; otherwise
  // quotientCorners (its monotone common path, a non-negative dividend over a positive finite
  // divisor, or the four corners), the divisor range and withinUlps, lane by lane.
  const D zero = splat(0.0), inf = splat(kInf);
  M slow = (b.lo <= zero) & (b.hi >= zero);
  constexpr Allowance p = precision(Op::division, F);
  auto quotient = [](D x, D y) BRDFGEN_LAMBDA_INLINE { return x / y; };
  auto error = [](D x, D y, D r, M& s) BRDFGEN_LAMBDA_INLINE { return quotientErrorOutward(x, y, r, s); };
  Bounds q;
  // A positive finite divisor and a finite dividend, on every lane: the extreme corners are
  // known (x / y grows with x, and with y it falls where x >= 0 and grows where x < 0), so each
  // bound is one quotient, a.lo / (a.lo >= 0 ? b.hi : b.lo) and a.hi / (a.hi >= 0 ? b.lo : b.hi).
  // That is quotientCorners' pick: its common path where a.lo >= 0, and elsewhere its four
  // corners' smallest (largest) (value, error sign) pair, which is the corner whose exact
  // quotient is smallest (largest), as for the product's sign-definite corners. No corner is
  // NaN there. (A zero bound may be -0 here and +0 in the loop's pick, or the reverse:
  // withinUlps moves every zero bound k > 0 quanta, so the bits after it are the same.)
  static_assert(p.ulps > 0);
  if (all((b.lo > zero) & (b.hi < inf) & (a.lo > -inf) & (a.hi < inf))) [[likely]] {
    const D loB = select(a.lo >= zero, b.hi, b.lo), hiB = select(a.hi >= zero, b.lo, b.hi);
    q.lo = quotient(a.lo, loB);
    q.hi = quotient(a.hi, hiB);
    q.loErr = error(a.lo, loB, q.lo, slow);
    q.hiErr = error(a.hi, hiB, q.hi, slow);
    q.nan = splatM(0);
  } else {
    const M monotone = (a.lo >= zero) & (b.lo > zero) & (b.hi < inf);
    const D xs[4][2] = {{a.lo, b.lo}, {a.lo, b.hi}, {a.hi, b.lo}, {a.hi, b.hi}};
    q = cornerBounds(xs, 1, 2, monotone, quotient, error, slow);
  }
  const M nan = a.nan | b.nan | q.nan;
  // the ULP bound inside the divisor's specified range; outside it the spec gives no bound
  constexpr double range = p.divisorMax();
  const D bmin = stdMin(fabs(b.lo), fabs(b.hi)), bmax = stdMax(fabs(b.lo), fabs(b.hi));
  const M unbounded = (bmin < splat(1.0 / range)) | (bmax > splat(range));
  M far = splatM(0);
  Lanes<F> r = Lanes<F>::withinUlps(q.lo, q.loErr, q.hi, q.hiErr, p.ulps, nan, far);
  r.lo = select(unbounded, splat(-kInf), r.lo);
  r.hi = select(unbounded, splat(kInf), r.hi);
  // (withinUlps' far nudges do not matter where the result is unbounded)
  scalarIn(
      slow | (far & ~unbounded), r, [](const Interval<F>& x, const Interval<F>& y) { return x / y; }, a, b);
  return r;
}

template <Format F>
BRDFGEN_INLINE Lanes<F> operator+(const Lanes<F>& a, double b) {
  return a + Lanes<F>(b);
}
template <Format F>
BRDFGEN_INLINE Lanes<F> operator+(double a, const Lanes<F>& b) {
  return Lanes<F>(a) + b;
}
template <Format F>
BRDFGEN_INLINE Lanes<F> operator-(const Lanes<F>& a, double b) {
  return a - Lanes<F>(b);
}
template <Format F>
BRDFGEN_INLINE Lanes<F> operator-(double a, const Lanes<F>& b) {
  return Lanes<F>(a) - b;
}
template <Format F>
BRDFGEN_INLINE Lanes<F> operator*(const Lanes<F>& a, double b) {
  return a * Lanes<F>(b);
}
template <Format F>
BRDFGEN_INLINE Lanes<F> operator*(double a, const Lanes<F>& b) {
  return Lanes<F>(a) * b;
}
template <Format F>
BRDFGEN_INLINE Lanes<F> operator/(const Lanes<F>& a, double b) {
  return a / Lanes<F>(b);
}
template <Format F>
BRDFGEN_INLINE Lanes<F> operator/(double a, const Lanes<F>& b) {
  return Lanes<F>(a) / b;
}

// ---- exact functions (Interval<F>'s, lane by lane) --------------------------------------
template <Format F>
BRDFGEN_INLINE Lanes<F> max(const Lanes<F>& a, const Lanes<F>& b) {
  using namespace lanes;
  const M nan = a.nan | b.nan;
  return Lanes<F>::exact(select(nan, splat(-kInf), stdMax(a.lo, b.lo)), select(nan, splat(kInf), stdMax(a.hi, b.hi)),
                         nan);
}
template <Format F>
BRDFGEN_INLINE Lanes<F> min(const Lanes<F>& a, const Lanes<F>& b) {
  using namespace lanes;
  const M nan = a.nan | b.nan;
  return Lanes<F>::exact(select(nan, splat(-kInf), stdMin(a.lo, b.lo)), select(nan, splat(kInf), stdMin(a.hi, b.hi)),
                         nan);
}
template <Format F>
BRDFGEN_INLINE Lanes<F> max(const Lanes<F>& a, double b) {
  return max(a, Lanes<F>(b));
}
template <Format F>
BRDFGEN_INLINE Lanes<F> min(const Lanes<F>& a, double b) {
  return min(a, Lanes<F>(b));
}
template <Format F>
BRDFGEN_INLINE Lanes<F> clamp(const Lanes<F>& x, const Lanes<F>& lo, const Lanes<F>& hi) {
  return min(max(x, lo), hi);
}
template <Format F>
BRDFGEN_INLINE Lanes<F> saturate(const Lanes<F>& x) {
  using namespace lanes;
  // std::clamp(v, 0, 1) = v < 0 ? 0 : 1 < v ? 1 : v
  auto clamp01 = [](D v) { return select(v < splat(0.0), splat(0.0), select(splat(1.0) < v, splat(1.0), v)); };
  return Lanes<F>::exact(select(x.nan, splat(0.0), clamp01(x.lo)), select(x.nan, splat(1.0), clamp01(x.hi)), x.nan);
}
template <Format F>
BRDFGEN_INLINE Lanes<F> abs(const Lanes<F>& x) {
  using namespace lanes;
  const M nonNegative = x.lo >= splat(0.0), nonPositive = x.hi <= splat(0.0);
  const D straddleHi = stdMax(-x.lo, x.hi);
  const D lo = select(nonNegative, x.lo, select(nonPositive, -x.hi, splat(0.0)));
  const D hi = select(nonNegative, x.hi, select(nonPositive, -x.lo, straddleHi));
  return Lanes<F>::exact(lo, hi, x.nan);
}

// ---- alternatives (Interval<F>'s) -------------------------------------------------------
template <Format F>
BRDFGEN_INLINE Lanes<F> hull(const Lanes<F>& a, const Lanes<F>& b) {
  return Lanes<F>::exact(lanes::stdMin(a.lo, b.lo), lanes::stdMax(a.hi, b.hi), a.nan | b.nan);
}
template <Format F>
BRDFGEN_INLINE Lanes<F> mix(const Lanes<F>& a, const Lanes<F>& b, const Lanes<F>& t) {
  return hull(a * (1.0 - t) + b * t, a + (b - a) * t);
}

}  // namespace BRDFGEN_LANES_NS
}  // namespace brdfgen::ref
