// Interval<F> (model/interval.h): the type and its outward roundings into the format, + - * / as
// the exact image of their operand intervals with the direction of each double rounding
// recovered, the exact functions (max, min, clamp, saturate, abs) and the alternatives' hull and
// mix.
#pragma once
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "model/format.h"
#include "model/math.h"
#include "model/precision.h"

namespace brdfgen::ref {

// The looser bound of the two-tier verdict: with looseness k, every operation may be off
// by k more ULPs than the spec allows and every ULP allowance is multiplied by (1 + k).
// 0 is the spec itself; warnLooseness(F) (precision.h) is the warn tier. Set it with
// LoosenessScope, per thread.
inline thread_local double tLooseness = 0;
class LoosenessScope {
 public:
  explicit LoosenessScope(double k) : saved_(tLooseness) { tLooseness = k; }
  ~LoosenessScope() { tLooseness = saved_; }
  LoosenessScope(const LoosenessScope&) = delete;
  LoosenessScope& operator=(const LoosenessScope&) = delete;

 private:
  double saved_;
};

namespace interval_detail {
BRDFGEN_INLINE int sign(double x) { return (x > 0) - (x < 0); }

// At most 26 significant bits (the low 27 of the significand field are zero): a format
// value (fp32: 24, fp16: 11) is, and so is a bound widened by the warn tier's few ULPs.
BRDFGEN_INLINE bool shortSignificand(double x) { return (std::bit_cast<uint64_t>(x) & ((uint64_t{1} << 27) - 1)) == 0; }

// sign(x * y - p) exactly, p = x * y rounded. Two short significands multiply exactly in
// double (26 + 26 <= 53 bits) unless the product left the normal range, so the error is
// 0 there without the fma (a libm call on a build without FMA instructions).
BRDFGEN_INLINE int productError(double x, double y, double p) {
#if defined(__FMA__)
  return sign(std::fma(x, y, -p));
#else
  if (shortSignificand(x) && shortSignificand(y) && (std::fabs(p) > 0x1p-1022 || x == 0 || y == 0)) [[likely]]
    return 0;
  return sign(std::fma(x, y, -p));
#endif
}

// sign(q * y - x) exactly, q = x / y rounded. With y short, split q = qh + ql (qh: q's top
// 26 bits, ql the rest, both exact): qh y and ql y are exact, qh y is within a factor 2 of
// x so qh y - x is exact (Sterbenz), and the sign of (qh y - x) + ql y rounded is that of
// the exact sum. Far from over- and underflow only; elsewhere the fma.
BRDFGEN_INLINE int remainderSign(double q, double y, double x) {
#if defined(__FMA__)
  return sign(std::fma(q, y, -x));
#else
  if (x == 0) return 0;  // q = 0: q y - x = 0 exactly
  const double ax = std::fabs(x), aq = std::fabs(q);
  if (shortSignificand(y) && ax >= 0x1p-900 && ax <= 0x1p900 && aq >= 0x1p-900 && aq <= 0x1p900) [[likely]] {
    const double qh = std::bit_cast<double>(std::bit_cast<uint64_t>(q) & ~((uint64_t{1} << 27) - 1));
    const double ql = q - qh;
    return sign((qh * y - x) + ql * y);
  }
  return sign(std::fma(q, y, -x));
#endif
}

// nextDown applied n times (the nudge of a bound a library function may have rounded more
// than once): one step of the bit pattern, away from the edges of the double range.
BRDFGEN_INLINE double nextDownTimes(double x, int n) {
  const double ax = std::fabs(x);
  if (ax >= 0x1p-1000 && ax <= 0x1p1000) [[likely]] {
    const uint64_t b = std::bit_cast<uint64_t>(x);
    return std::bit_cast<double>(static_cast<int64_t>(b) < 0 ? b + n : b - n);
  }
  for (int i = 0; i < n; ++i) x = nextDown(x);
  return x;
}
BRDFGEN_INLINE double nextUpTimes(double x, int n) { return -nextDownTimes(-x, n); }
}  // namespace interval_detail

// Interval<F>: the set of values a device meeting the Vulkan precision requirements may
// produce for an expression in format F — the tolerance model, in the spirit of the
// Khronos CTS builtin-precision tests. Every operation takes the exact image of its
// operand intervals (computed in double, with the direction of each double rounding
// recovered exactly so that double rounding can never pull a bound inward), then widens
// it by the error the spec allows: precision(op, F), model/precision.h,
// the one table of allowances (docs/tolerance.md prints it):
//   + - * , conversions, min/max/clamp/abs : correctly rounded (either direction)
//   x / y        : 2.5 ULP (fp32 for |y| in [2^-126, 2^126]; fp16 for |y| in [2^-14, 2^14])
//   inversesqrt  : 2 ULP        sqrt : inherited from 1.0 / inversesqrt(x)
//   exp2, exp    : 3 + 2|x| ULP (fp32), 1 + 2|x| ULP (fp16)
//   log2, log    : 3 ULP outside [0.5, 2]; absolute 2^-21 (fp32) / 2^-7 (fp16) inside
//   pow(x, y)    : inherited from exp2(y * log2(x))
//   dot, length, normalize, mix : inherited from their expansion (math.h)
// Denormals may be flushed: any result touching the subnormal range also admits zero.
// NaN is tracked as a flag: the interval says whether a conforming device may return NaN.
// A "k ULP" bound admits the format values within k ULPs of the exact result (the ULP of
// the exact result's binade), no further (withinUlps); infinities follow IEEE 754
// (exp2(-inf) = 0, log2(0) = -inf, inversesqrt(0) = +inf exactly). docs/tolerance.md
// explains the model.
//
// Speed (docs/performance.md, "The judge"): the judge evaluates this for every vector, so
// every operation is forced inline (BRDFGEN_INLINE), the roundings are bit arithmetic or a
// float conversion with a directed correction (format.h), the double rounding errors of
// products and quotients are found without a libm fma call where the operands are short
// (every format value is: see productError), and the libm transcendentals are called once
// per distinct argument. The bounds are bit for bit those of the straightforward
// implementation this replaced (conformance/tests/oracle/, test_bound_identity.cpp).
template <Format F>
struct Interval {
  double lo = 0, hi = 0;
  bool nan = false;  // a conforming device may return NaN

  Interval() = default;
  // A literal or input: the format value(s) nearest to it, either direction.
  BRDFGEN_INLINE Interval(double v) {  // NOLINT: implicit, so template literals read naturally
    if (std::isnan(v)) [[unlikely]] {
      lo = -kInf;
      hi = kInf;
      nan = true;
      return;
    }
    lo = roundDown(v, F);
    hi = roundUp(v, F);
    flushable();
  }
  BRDFGEN_INLINE static Interval exact(double a, double b, bool maybeNan = false) {
    Interval r;
    r.lo = a;
    r.hi = b;
    r.nan = maybeNan;
    return r;
  }
  // Any value at all (the spec bounds nothing here), and NaN if maybeNan.
  BRDFGEN_INLINE static Interval unbounded(bool maybeNan) { return exact(-kInf, kInf, maybeNan); }
  // roundedSigned's and withinUlps' NaN bounds: a NaN lower (upper) bound becomes -inf (+inf),
  // exact; returns whether either was NaN (the interval may then be NaN).
  BRDFGEN_INLINE static bool nanBoundsToInfinities(double& a, int& aErr, double& b, int& bErr) {
    const bool aNan = std::isnan(a), bNan = std::isnan(b);
    if (aNan) [[unlikely]] {
      a = -kInf;
      aErr = 0;
    }
    if (bNan) [[unlikely]] {
      b = kInf;
      bErr = 0;
    }
    return aNan || bNan;
  }
  // [a, b] rounded outward into the format, then widened for flush-to-zero. A bound that
  // the double computation may have rounded (inexact) is first nudged one double ULP
  // outward, so double rounding can never pull it inward.
  BRDFGEN_INLINE static Interval rounded(double a, double b, bool maybeNan, bool aExact = false, bool bExact = false) {
    return roundedSigned(a, aExact ? 0 : -1, b, bExact ? 0 : 1, maybeNan);
  }
  // The same where the direction of each bound's double rounding is known: aErr and bErr
  // are the sign of (exact value - double value), e.g. from TwoSum or an fma. A bound is
  // nudged only when the exact value lies outward of it, so a correctly rounded operation
  // on format values admits exactly the two format neighbours of its exact result.
  BRDFGEN_INLINE static Interval roundedSigned(double a, int aErr, double b, int bErr, bool maybeNan) {
    Interval r;
    const bool nanBound = nanBoundsToInfinities(a, aErr, b, bErr);  // (always: it replaces them)
    r.nan = maybeNan || nanBound;
    r.lo = roundDown(aErr < 0 ? nextDown(a) : a, F);
    r.hi = roundUp(bErr > 0 ? nextUp(b) : b, F);
    if (const double k = tLooseness; k > 0) [[unlikely]] {
      if (std::isfinite(r.lo)) r.lo -= k * quantum(r.lo, F);
      if (std::isfinite(r.hi)) r.hi += k * quantum(r.hi, F);
    }
    r.flushable();
    return r;
  }
  // The format values within k ULPs of [a, b], for the functions the spec bounds in ULPs:
  // a bound's ULP is that of the exact value's binade, and a format value farther than k
  // of them is rejected. a and b approximate the exact bounds in double; aErr/bErr as in
  // roundedSigned (a bound whose exact value lies outward is nudged a few double ULPs, as
  // library functions may round more than once; pass -1/+1 when the direction is
  // unknown). An exact value beyond the format's range admits infinity (round to nearest)
  // and max (toward zero); an infinite bound that is exact (aErr/bErr 0) is an IEEE
  // infinity and stays one.
  BRDFGEN_INLINE static Interval withinUlps(double a, int aErr, double b, int bErr, double k, bool maybeNan) {
    Interval r;
    const bool nanBound = nanBoundsToInfinities(a, aErr, b, bErr);  // (always: it replaces them)
    r.nan = maybeNan || nanBound;
    const double L = tLooseness;
    const double kk = k * (1.0 + L) + L;
    r.lo = lowerWithin(a, aErr < 0, kk);
    r.hi = upperWithin(b, bErr > 0, kk);
    r.flushable();
    return r;
  }
  // Smallest format value >= x - k ULP(x) (-inf past the range). The ULP is taken at x
  // before the nudge: a nudge across a power of two must not halve it.
  BRDFGEN_INLINE static double lowerWithin(double x, bool nudge, double k) {
    const double mx = traits(F).maxFinite;
    double y = nudge ? interval_detail::nextDownTimes(x, 4) : x;
    if (std::isinf(y)) [[unlikely]]
      return y;
    if (y > mx) [[unlikely]]
      return mx;
    y -= k * quantum(x, F);
    return y < -mx ? -kInf : roundUp(y, F);
  }
  // Largest format value <= x + k ULP(x) (+inf past the range).
  BRDFGEN_INLINE static double upperWithin(double x, bool nudge, double k) {
    const double mx = traits(F).maxFinite;
    double y = nudge ? interval_detail::nextUpTimes(x, 4) : x;
    if (std::isinf(y)) [[unlikely]]
      return y;
    if (y < -mx) [[unlikely]]
      return -mx;
    y += k * quantum(x, F);
    return y > mx ? kInf : roundDown(y, F);
  }
  BRDFGEN_INLINE void flushable() {
    const double mn = traits(F).minNormal();
    const bool touches = lo < mn && hi > -mn;
    lo = touches ? std::min(lo, 0.0) : lo;
    hi = touches ? std::max(hi, 0.0) : hi;
  }
  BRDFGEN_INLINE bool contains(double x) const {
    if (std::isnan(x)) return nan;
    return x >= lo && x <= hi;
  }
  BRDFGEN_INLINE bool finite() const { return std::isfinite(lo) && std::isfinite(hi) && !nan; }
  BRDFGEN_INLINE bool anything() const { return lo == -kInf && hi == kInf; }
};

namespace interval_detail {
// Bounds of x*y over the corners of two intervals, NaN-aware, with whether each chosen
// bound is exact in double (fma recovers the product's rounding error).
// loErr/hiErr: the sign of (exact - double) of the chosen bound (see roundedSigned).
struct Bounds {
  double lo = kInf, hi = -kInf;
  int loErr = 0, hiErr = 0;
  bool nan = false;
  bool loExact() const { return loErr == 0; }
  bool hiExact() const { return hiErr == 0; }
  BRDFGEN_INLINE void take(double p, int err) {
    if (std::isnan(p)) {
      nan = true;
      return;
    }
    if (p < lo || (p == lo && err < loErr)) {
      lo = p;
      loErr = err;
    }
    if (p > hi || (p == hi && err > hiErr)) {
      hi = p;
      hiErr = err;
    }
  }
  BRDFGEN_INLINE void finish() {
    if (lo > hi) {
      lo = -kInf;
      hi = kInf;
      loErr = hiErr = 0;
    }
  }
};
BRDFGEN_INLINE Bounds productCorners(double a, double b, double c, double d) {
  Bounds r;
  // Both operands non-negative and finite (most of a BRDF): rounding is monotone, so the
  // corners a*c and b*d are the bounds, and among corners that round to the same double
  // the one with the extreme exact value also has the extreme error: the general rule's pick.
  if (a >= 0 && c >= 0 && b < kInf && d < kInf) [[likely]] {
    r.lo = a * c;
    r.hi = b * d;
    r.loErr = std::isfinite(r.lo) ? productError(a, c, r.lo) : 0;
    r.hiErr = std::isfinite(r.hi) ? productError(b, d, r.hi) : 0;
    return r;
  }
  const double xs[4][2] = {{a, c}, {a, d}, {b, c}, {b, d}};
  for (const auto& xy : xs) {
    const double p = xy[0] * xy[1];
    // the fma (or productError's exact shortcut) recovers the product's rounding error
    // (no double underflow at format magnitudes)
    r.take(p, std::isfinite(p) ? productError(xy[0], xy[1], p) : 0);
  }
  r.finish();
  return r;
}
// The sign of the double sum's rounding error, (a + b) - s exactly (Knuth's TwoSum).
BRDFGEN_INLINE int sumError(double a, double b, double s) {
  if (!std::isfinite(s)) [[unlikely]]
    return 0;
  const double bb = s - a;
  return sign((a - (s - bb)) + (b - bb));
}
BRDFGEN_INLINE bool sumExact(double a, double b, double s) { return sumError(a, b, s) == 0; }
// The sign of x / y's double rounding error from its remainder: x / y - q = -(q y - x) / y.
BRDFGEN_INLINE int quotientError(double x, double y, double q) {
  return std::isfinite(q) && std::isfinite(x) && std::isfinite(y) ? -remainderSign(q, y, x) * sign(y) : 0;
}
// Quotient corners, with the sign of each quotient's error from its remainder.
BRDFGEN_INLINE Bounds quotientCorners(double a, double b, double c, double d) {
  Bounds r;
  // Non-negative dividend over a positive finite divisor: a/d and b/c are the bounds (the
  // monotonicity argument of productCorners; inf/inf cannot occur).
  if (a >= 0 && c > 0 && d < kInf) [[likely]] {
    r.lo = a / d;
    r.hi = b / c;
    r.loErr = quotientError(a, d, r.lo);
    r.hiErr = quotientError(b, c, r.hi);
    return r;
  }
  const double xs[4][2] = {{a, c}, {a, d}, {b, c}, {b, d}};
  for (const auto& xy : xs) {
    const double q = xy[0] / xy[1];
    r.take(q, quotientError(xy[0], xy[1], q));
  }
  r.finish();
  return r;
}
template <class Fn>
BRDFGEN_INLINE void corners(double a, double b, double c, double d, Fn f, double& lo, double& hi, bool& nan) {
  const double v[4] = {f(a, c), f(a, d), f(b, c), f(b, d)};
  lo = kInf;
  hi = -kInf;
  for (double x : v) {
    if (std::isnan(x)) {
      nan = true;
      continue;
    }
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  if (lo > hi) {
    lo = -kInf;
    hi = kInf;
  }
}
// Widen [lo, hi] by k ULPs of the format at each bound.
BRDFGEN_INLINE void widenUlps(double& lo, double& hi, double k, Format f) {
  k *= 1.0 + tLooseness;
  if (std::isfinite(lo)) lo -= k * quantum(lo, f);
  if (std::isfinite(hi)) hi += k * quantum(hi, f);
}
// The format values within a ULP allowance of the exact f(t) (both bounds: flushable() of
// the pair decides each), t finite: f(t) is called once.
template <Format F>
BRDFGEN_INLINE Interval<F> withinUlpsAt(double ft, double k) {
  return Interval<F>::withinUlps(ft, -1, ft, 1, k, false);
}
}  // namespace interval_detail

template <Format F>
BRDFGEN_INLINE Interval<F> operator-(const Interval<F>& a) {
  return Interval<F>::exact(-a.hi, -a.lo, a.nan);
}

template <Format F>
BRDFGEN_INLINE Interval<F> operator+(const Interval<F>& a, const Interval<F>& b) {
  const bool nan = a.nan || b.nan || (a.hi == kInf && b.lo == -kInf) || (a.lo == -kInf && b.hi == kInf);
  double lo = a.lo + b.lo, hi = a.hi + b.hi;
  if (std::isnan(lo)) [[unlikely]]
    lo = -kInf;
  if (std::isnan(hi)) [[unlikely]]
    hi = kInf;
  return Interval<F>::roundedSigned(lo, interval_detail::sumError(a.lo, b.lo, lo), hi,
                                    interval_detail::sumError(a.hi, b.hi, hi), nan);
}
template <Format F>
BRDFGEN_INLINE Interval<F> operator-(const Interval<F>& a, const Interval<F>& b) {
  return a + (-b);
}

template <Format F>
BRDFGEN_INLINE Interval<F> operator*(const Interval<F>& a, const Interval<F>& b) {
  const interval_detail::Bounds p = interval_detail::productCorners(a.lo, a.hi, b.lo, b.hi);
  bool nan = a.nan || b.nan || p.nan;
  // 0 * inf inside the operands (not only at corners)
  if ((a.contains(0) && (std::isinf(b.lo) || std::isinf(b.hi))) ||
      (b.contains(0) && (std::isinf(a.lo) || std::isinf(a.hi))))
    nan = true;
  return Interval<F>::roundedSigned(p.lo, p.loErr, p.hi, p.hiErr, nan);
}

template <Format F>
BRDFGEN_INLINE Interval<F> operator/(const Interval<F>& a, const Interval<F>& b) {
  bool nan = a.nan || b.nan;
  if (b.lo <= 0 && b.hi >= 0) [[unlikely]] {
    // The divisor may be zero (or flushed to it): outside the divisor range below, so the
    // quotient may be anything; 0/0 may be NaN (x/0 for x != 0 is an infinity, not NaN).
    nan = nan || a.contains(0);
    double lo = -kInf, hi = kInf;
    if (b.lo == 0 && b.hi > 0 && a.lo >= 0) lo = 0;  // [+, +] / [0, +]
    if (b.lo == 0 && b.hi > 0 && a.hi <= 0) hi = 0;
    if (b.hi == 0 && b.lo < 0 && a.lo >= 0) hi = 0;
    if (b.hi == 0 && b.lo < 0 && a.hi <= 0) lo = 0;
    if (b.lo == 0 && b.hi == 0) {
      lo = -kInf;
      hi = kInf;
    }  // the sign of the zero is not tracked
    return Interval<F>::exact(lo, hi, nan);
  }
  const interval_detail::Bounds q = interval_detail::quotientCorners(a.lo, a.hi, b.lo, b.hi);
  nan = nan || q.nan;
  // The ULP bound inside the divisor's specified range; outside it the spec gives no bound.
  constexpr Allowance p = precision(Op::division, F);
  constexpr double range = p.divisorMax();
  const double bmin = std::min(std::fabs(b.lo), std::fabs(b.hi)), bmax = std::max(std::fabs(b.lo), std::fabs(b.hi));
  if (bmin < 1.0 / range || bmax > range) [[unlikely]]
    return Interval<F>::unbounded(nan);
  return Interval<F>::withinUlps(q.lo, q.loErr, q.hi, q.hiErr, p.ulps, nan);
}

// Mixed with literals: the literal is rounded to the format first, as the compiler does.
template <Format F>
BRDFGEN_INLINE Interval<F> operator+(const Interval<F>& a, double b) {
  return a + Interval<F>(b);
}
template <Format F>
BRDFGEN_INLINE Interval<F> operator+(double a, const Interval<F>& b) {
  return Interval<F>(a) + b;
}
template <Format F>
BRDFGEN_INLINE Interval<F> operator-(const Interval<F>& a, double b) {
  return a - Interval<F>(b);
}
template <Format F>
BRDFGEN_INLINE Interval<F> operator-(double a, const Interval<F>& b) {
  return Interval<F>(a) - b;
}
template <Format F>
BRDFGEN_INLINE Interval<F> operator*(const Interval<F>& a, double b) {
  return a * Interval<F>(b);
}
template <Format F>
BRDFGEN_INLINE Interval<F> operator*(double a, const Interval<F>& b) {
  return Interval<F>(a) * b;
}
template <Format F>
BRDFGEN_INLINE Interval<F> operator/(const Interval<F>& a, double b) {
  return a / Interval<F>(b);
}
template <Format F>
BRDFGEN_INLINE Interval<F> operator/(double a, const Interval<F>& b) {
  return Interval<F>(a) / b;
}

// ---- exact functions ----------------------------------------------------------------
// FMax/FMin of a NaN is undefined (GLSL.std.450): any value, or NaN.
template <Format F>
BRDFGEN_INLINE Interval<F> max(const Interval<F>& a, const Interval<F>& b) {
  if (a.nan || b.nan) [[unlikely]]
    return Interval<F>::unbounded(true);
  return Interval<F>::exact(std::max(a.lo, b.lo), std::max(a.hi, b.hi));
}
template <Format F>
BRDFGEN_INLINE Interval<F> min(const Interval<F>& a, const Interval<F>& b) {
  if (a.nan || b.nan) [[unlikely]]
    return Interval<F>::unbounded(true);
  return Interval<F>::exact(std::min(a.lo, b.lo), std::min(a.hi, b.hi));
}
template <Format F>
BRDFGEN_INLINE Interval<F> max(const Interval<F>& a, double b) {
  return max(a, Interval<F>(b));
}
template <Format F>
BRDFGEN_INLINE Interval<F> min(const Interval<F>& a, double b) {
  return min(a, Interval<F>(b));
}
template <Format F>
BRDFGEN_INLINE Interval<F> clamp(const Interval<F>& x, const Interval<F>& lo, const Interval<F>& hi) {
  return min(max(x, lo), hi);
}
// clamp of a NaN is undefined; a device may return anything in [0, 1] or NaN — keep the flag.
template <Format F>
BRDFGEN_INLINE Interval<F> saturate(const Interval<F>& x) {
  Interval<F> r = Interval<F>::exact(std::clamp(x.lo, 0.0, 1.0), std::clamp(x.hi, 0.0, 1.0), x.nan);
  if (x.nan) {
    r.lo = 0;
    r.hi = 1;
  }
  return r;
}
template <Format F>
BRDFGEN_INLINE Interval<F> abs(const Interval<F>& x) {
  if (x.lo >= 0) return x;
  if (x.hi <= 0) return -x;
  return Interval<F>::exact(0, std::max(-x.lo, x.hi), x.nan);
}

// ---- alternatives ----------------------------------------------------------------------
// Where implementations lower a builtin in more than one way, the allowed set is the hull of
// the alternatives' intervals (VK-GL-CTS's `alternatives(...)` node). hull() is that node.
template <Format F>
BRDFGEN_INLINE Interval<F> hull(const Interval<F>& a, const Interval<F>& b) {
  return Interval<F>::exact(std::min(a.lo, b.lo), std::max(a.hi, b.hi), a.nan || b.nan);
}

// mix (FMix): the spec inherits its precision from "x * (1 - a) + y * a"; compilers also
// emit x + (y - x) * a (lavapipe's LLVM does, and so does a fused fma(y - x, a, x), whose
// single rounding lies inside the unfused form's interval). The CTS accepts both
// (glsBuiltinPrecisionTests.cpp, Mix: alternatives(x * (1 - a) + y * a, x + (y - x) * a)).
template <Format F>
BRDFGEN_INLINE Interval<F> mix(const Interval<F>& a, const Interval<F>& b, const Interval<F>& t) {
  return hull(a * (1.0 - t) + b * t, a + (b - a) * t);
}

using Interval32 = Interval<Format::fp32>;
using Interval16 = Interval<Format::fp16>;

}  // namespace brdfgen::ref
