// Interval<F>: the set of values a device meeting the Vulkan precision requirements may
// produce for an expression in format F — the tolerance model, in the spirit of the
// Khronos CTS builtin-precision tests. Every operation takes the exact image of its
// operand intervals (computed in double and nudged outward by one double ULP so double
// rounding can never pull a bound inward), then widens it by the error the spec allows
// ("Precision and Operation of SPIR-V Instructions"):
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
#pragma once
#include <algorithm>
#include <cmath>

#include "conformance/tests/oracle/format.h"
#include "model/math.h"

namespace brdfgen::oracle {
using ref::Vec3;

// The looser bound of the two-tier verdict: with looseness k, every operation may be off
// by k more ULPs than the spec allows and every ULP allowance is multiplied by (1 + k).
// 0 is the spec itself. Set it with LoosenessScope, per thread.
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

template <Format F>
struct Interval {
  double lo = 0, hi = 0;
  bool nan = false;  // a conforming device may return NaN

  Interval() = default;
  // A literal or input: the format value(s) nearest to it, either direction.
  Interval(double v) {  // NOLINT: implicit, so template literals read naturally
    if (std::isnan(v)) { lo = -kInf; hi = kInf; nan = true; return; }
    lo = roundDown(v, F);
    hi = roundUp(v, F);
    flushable();
  }
  static Interval exact(double a, double b, bool maybeNan = false) {
    Interval r;
    r.lo = a; r.hi = b; r.nan = maybeNan;
    return r;
  }
  // [a, b] rounded outward into the format, then widened for flush-to-zero. A bound that
  // the double computation may have rounded (inexact) is first nudged one double ULP
  // outward, so double rounding can never pull it inward.
  static Interval rounded(double a, double b, bool maybeNan, bool aExact = false,
                          bool bExact = false) {
    return roundedSigned(a, aExact ? 0 : -1, b, bExact ? 0 : 1, maybeNan);
  }
  // The same where the direction of each bound's double rounding is known: aErr and bErr
  // are the sign of (exact value - double value), e.g. from TwoSum or an fma. A bound is
  // nudged only when the exact value lies outward of it, so a correctly rounded operation
  // on format values admits exactly the two format neighbours of its exact result.
  static Interval roundedSigned(double a, int aErr, double b, int bErr, bool maybeNan) {
    Interval r;
    r.nan = maybeNan || std::isnan(a) || std::isnan(b);
    if (std::isnan(a)) { a = -kInf; aErr = 0; }
    if (std::isnan(b)) { b = kInf; bErr = 0; }
    r.lo = roundDown(aErr < 0 ? nextDown(a) : a, F);
    r.hi = roundUp(bErr > 0 ? nextUp(b) : b, F);
    if (tLooseness > 0) {
      if (std::isfinite(r.lo)) r.lo -= tLooseness * quantum(r.lo, F);
      if (std::isfinite(r.hi)) r.hi += tLooseness * quantum(r.hi, F);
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
  static Interval withinUlps(double a, int aErr, double b, int bErr, double k, bool maybeNan) {
    Interval r;
    r.nan = maybeNan || std::isnan(a) || std::isnan(b);
    if (std::isnan(a)) { a = -kInf; aErr = 0; }
    if (std::isnan(b)) { b = kInf; bErr = 0; }
    const double kk = k * (1.0 + tLooseness) + tLooseness;
    r.lo = lowerWithin(a, aErr < 0, kk);
    r.hi = upperWithin(b, bErr > 0, kk);
    r.flushable();
    return r;
  }
  // Smallest format value >= x - k ULP(x) (-inf past the range). The ULP is taken at x
  // before the nudge: a nudge across a power of two must not halve it.
  static double lowerWithin(double x, bool nudge, double k) {
    const double mx = traits(F).maxFinite;
    double y = x;
    for (int i = 0; nudge && i < 4; ++i) y = nextDown(y);
    if (std::isinf(y)) return y;
    if (y > mx) return mx;
    y -= k * quantum(x, F);
    return y < -mx ? -kInf : roundUp(y, F);
  }
  // Largest format value <= x + k ULP(x) (+inf past the range).
  static double upperWithin(double x, bool nudge, double k) {
    const double mx = traits(F).maxFinite;
    double y = x;
    for (int i = 0; nudge && i < 4; ++i) y = nextUp(y);
    if (std::isinf(y)) return y;
    if (y < -mx) return -mx;
    y += k * quantum(x, F);
    return y > mx ? kInf : roundDown(y, F);
  }
  void flushable() {
    const double mn = traits(F).minNormal();
    if (lo < mn && hi > -mn) { lo = std::min(lo, 0.0); hi = std::max(hi, 0.0); }
  }
  bool contains(double x) const {
    if (std::isnan(x)) return nan;
    return x >= lo && x <= hi;
  }
  bool finite() const { return std::isfinite(lo) && std::isfinite(hi) && !nan; }
  bool anything() const { return lo == -kInf && hi == kInf; }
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
  void take(double p, int err) {
    if (std::isnan(p)) { nan = true; return; }
    if (p < lo || (p == lo && err < loErr)) { lo = p; loErr = err; }
    if (p > hi || (p == hi && err > hiErr)) { hi = p; hiErr = err; }
  }
  void finish() {
    if (lo > hi) { lo = -kInf; hi = kInf; loErr = hiErr = 0; }
  }
};
inline int sign(double x) { return (x > 0) - (x < 0); }
inline Bounds productCorners(double a, double b, double c, double d) {
  Bounds r;
  const double xs[4][2] = {{a, c}, {a, d}, {b, c}, {b, d}};
  for (const auto& xy : xs) {
    const double p = xy[0] * xy[1];
    // fma recovers the product's rounding error exactly (no double underflow at format magnitudes)
    r.take(p, std::isfinite(p) ? sign(std::fma(xy[0], xy[1], -p)) : 0);
  }
  r.finish();
  return r;
}
// The sign of the double sum's rounding error, (a + b) - s exactly (Knuth's TwoSum).
inline int sumError(double a, double b, double s) {
  if (!std::isfinite(s)) return 0;
  const double bb = s - a;
  return sign((a - (s - bb)) + (b - bb));
}
inline bool sumExact(double a, double b, double s) { return sumError(a, b, s) == 0; }
// Quotient corners, with the sign of each quotient's error from its remainder.
inline Bounds quotientCorners(double a, double b, double c, double d) {
  Bounds r;
  const double xs[4][2] = {{a, c}, {a, d}, {b, c}, {b, d}};
  for (const auto& xy : xs) {
    const double q = xy[0] / xy[1];
    // x / y - q = -(q y - x) / y
    const int err = std::isfinite(q) && std::isfinite(xy[0]) && std::isfinite(xy[1])
                        ? -sign(std::fma(q, xy[1], -xy[0])) * sign(xy[1])
                        : 0;
    r.take(q, err);
  }
  r.finish();
  return r;
}
template <class Fn>
void corners(double a, double b, double c, double d, Fn f, double& lo, double& hi, bool& nan) {
  const double v[4] = {f(a, c), f(a, d), f(b, c), f(b, d)};
  lo = kInf; hi = -kInf;
  for (double x : v) {
    if (std::isnan(x)) { nan = true; continue; }
    lo = std::min(lo, x); hi = std::max(hi, x);
  }
  if (lo > hi) { lo = -kInf; hi = kInf; }
}
// Widen [lo, hi] by k ULPs of the format at each bound.
inline void widenUlps(double& lo, double& hi, double k, Format f) {
  k *= 1.0 + tLooseness;
  if (std::isfinite(lo)) lo -= k * quantum(lo, f);
  if (std::isfinite(hi)) hi += k * quantum(hi, f);
}
}  // namespace interval_detail

template <Format F> Interval<F> operator-(const Interval<F>& a) { return Interval<F>::exact(-a.hi, -a.lo, a.nan); }

template <Format F> Interval<F> operator+(const Interval<F>& a, const Interval<F>& b) {
  bool nan = a.nan || b.nan ||
             (a.hi == kInf && b.lo == -kInf) || (a.lo == -kInf && b.hi == kInf);
  double lo = a.lo + b.lo, hi = a.hi + b.hi;
  if (std::isnan(lo)) lo = -kInf;
  if (std::isnan(hi)) hi = kInf;
  return Interval<F>::roundedSigned(lo, interval_detail::sumError(a.lo, b.lo, lo), hi,
                                    interval_detail::sumError(a.hi, b.hi, hi), nan);
}
template <Format F> Interval<F> operator-(const Interval<F>& a, const Interval<F>& b) { return a + (-b); }

template <Format F> Interval<F> operator*(const Interval<F>& a, const Interval<F>& b) {
  interval_detail::Bounds p = interval_detail::productCorners(a.lo, a.hi, b.lo, b.hi);
  bool nan = a.nan || b.nan || p.nan;
  // 0 * inf inside the operands (not only at corners)
  if ((a.contains(0) && (std::isinf(b.lo) || std::isinf(b.hi))) ||
      (b.contains(0) && (std::isinf(a.lo) || std::isinf(a.hi))))
    nan = true;
  return Interval<F>::roundedSigned(p.lo, p.loErr, p.hi, p.hiErr, nan);
}

template <Format F> Interval<F> operator/(const Interval<F>& a, const Interval<F>& b) {
  bool nan = a.nan || b.nan;
  if (b.lo <= 0 && b.hi >= 0) {
    // The divisor may be zero (or flushed to it): outside the divisor range below, so the
    // quotient may be anything; 0/0 may be NaN (x/0 for x != 0 is an infinity, not NaN).
    nan = nan || a.contains(0);
    double lo = -kInf, hi = kInf;
    if (b.lo == 0 && b.hi > 0 && a.lo >= 0) lo = 0;       // [+, +] / [0, +]
    if (b.lo == 0 && b.hi > 0 && a.hi <= 0) hi = 0;
    if (b.hi == 0 && b.lo < 0 && a.lo >= 0) hi = 0;
    if (b.hi == 0 && b.lo < 0 && a.hi <= 0) lo = 0;
    if (b.lo == 0 && b.hi == 0) { lo = -kInf; hi = kInf; }  // the sign of the zero is not tracked
    return Interval<F>::exact(lo, hi, nan);
  }
  const interval_detail::Bounds q = interval_detail::quotientCorners(a.lo, a.hi, b.lo, b.hi);
  nan = nan || q.nan;
  // 2.5 ULP inside the divisor's specified range; outside it the spec gives no bound.
  const double range = F == Format::fp32 ? 0x1p126 : 0x1p14;
  const double bmin = std::min(std::fabs(b.lo), std::fabs(b.hi)), bmax = std::max(std::fabs(b.lo), std::fabs(b.hi));
  if (bmin < 1.0 / range || bmax > range) return Interval<F>::exact(-kInf, kInf, nan);
  return Interval<F>::withinUlps(q.lo, q.loErr, q.hi, q.hiErr, 2.5, nan);
}

// Mixed with literals: the literal is rounded to the format first, as the compiler does.
template <Format F> Interval<F> operator+(const Interval<F>& a, double b) { return a + Interval<F>(b); }
template <Format F> Interval<F> operator+(double a, const Interval<F>& b) { return Interval<F>(a) + b; }
template <Format F> Interval<F> operator-(const Interval<F>& a, double b) { return a - Interval<F>(b); }
template <Format F> Interval<F> operator-(double a, const Interval<F>& b) { return Interval<F>(a) - b; }
template <Format F> Interval<F> operator*(const Interval<F>& a, double b) { return a * Interval<F>(b); }
template <Format F> Interval<F> operator*(double a, const Interval<F>& b) { return Interval<F>(a) * b; }
template <Format F> Interval<F> operator/(const Interval<F>& a, double b) { return a / Interval<F>(b); }
template <Format F> Interval<F> operator/(double a, const Interval<F>& b) { return Interval<F>(a) / b; }

// ---- exact functions ----------------------------------------------------------------
// FMax/FMin of a NaN is undefined (GLSL.std.450): any value, or NaN.
template <Format F> Interval<F> max(const Interval<F>& a, const Interval<F>& b) {
  if (a.nan || b.nan) return Interval<F>::exact(-kInf, kInf, true);
  return Interval<F>::exact(std::max(a.lo, b.lo), std::max(a.hi, b.hi));
}
template <Format F> Interval<F> min(const Interval<F>& a, const Interval<F>& b) {
  if (a.nan || b.nan) return Interval<F>::exact(-kInf, kInf, true);
  return Interval<F>::exact(std::min(a.lo, b.lo), std::min(a.hi, b.hi));
}
template <Format F> Interval<F> max(const Interval<F>& a, double b) { return max(a, Interval<F>(b)); }
template <Format F> Interval<F> min(const Interval<F>& a, double b) { return min(a, Interval<F>(b)); }
template <Format F> Interval<F> clamp(const Interval<F>& x, const Interval<F>& lo, const Interval<F>& hi) {
  return min(max(x, lo), hi);
}
// clamp of a NaN is undefined; a device may return anything in [0, 1] or NaN — keep the flag.
template <Format F> Interval<F> saturate(const Interval<F>& x) {
  Interval<F> r = Interval<F>::exact(std::clamp(x.lo, 0.0, 1.0), std::clamp(x.hi, 0.0, 1.0), x.nan);
  if (x.nan) { r.lo = 0; r.hi = 1; }
  return r;
}
template <Format F> Interval<F> abs(const Interval<F>& x) {
  if (x.lo >= 0) return x;
  if (x.hi <= 0) return -x;
  return Interval<F>::exact(0, std::max(-x.lo, x.hi), x.nan);
}

// ---- transcendental functions ----------------------------------------------------------
// inversesqrt: 2 ULP; IEEE at the ends: inversesqrt(0) = +inf, inversesqrt(+inf) = 0.
template <Format F> Interval<F> inversesqrtSpec(const Interval<F>& x) {
  if (x.hi < 0) return Interval<F>::exact(-kInf, kInf, true);
  const bool nan = x.nan || x.lo < 0;
  auto at = [](double t, int& err) {
    err = (t <= 0 || std::isinf(t)) ? 0 : 1;  // 1: two double roundings, direction unknown
    return t <= 0 ? kInf : std::isinf(t) ? 0.0 : 1.0 / std::sqrt(t);
  };
  int loErr, hiErr;
  const double lo = at(x.hi, loErr), hi = at(std::max(x.lo, 0.0), hiErr);
  Interval<F> r = Interval<F>::withinUlps(lo, -loErr, hi, hiErr, 2.0, nan);
  r.lo = std::max(r.lo, 0.0);
  return r;
}
template <Format F> Interval<F> rsqrt(const Interval<F>& x) { return inversesqrtSpec(x); }
template <Format F> Interval<F> sqrt(const Interval<F>& x) {
  Interval<F> r = Interval<F>(1.0) / inversesqrtSpec(x);
  // sqrt(0) = 0 exactly under 1/inversesqrt(0) = 1/inf = 0
  if (x.contains(0)) r.lo = std::min(r.lo, 0.0);
  return r;
}

namespace interval_detail {
// exp2, exp: (3 + 2|x|) ULP (fp32), (1 + 2|x|) ULP (fp16), the allowance taken at each x:
// the lower bound is reached at x.lo; the upper at x.hi, or at x.lo where the result
// underflows (near 0 an ULP is the subnormal spacing, while 2|x| keeps growing).
// exp(-inf) = 0 and exp(+inf) = +inf exactly (IEEE); an interval reaching -inf also holds
// every finite x down to -max, whose allowance is (3 + 2 max) subnormal spacings.
template <Format F, class Exp>
Interval<F> expSpec(const Interval<F>& x, Exp f) {
  const double mx = traits(F).maxFinite;
  auto ulps = [](double t) { return (F == Format::fp32 ? 3.0 : 1.0) + 2.0 * std::fabs(t); };
  auto lowerAt = [&](double t) {
    if (t == -kInf) return 0.0;
    if (t == kInf) return kInf;
    return Interval<F>::withinUlps(f(t), -1, f(t), 1, ulps(t), false).lo;
  };
  auto upperAt = [&](double t) {
    if (t == -kInf) return 0.0;
    if (t == kInf) return kInf;
    return Interval<F>::withinUlps(f(t), -1, f(t), 1, ulps(t), false).hi;
  };
  Interval<F> r;
  r.nan = x.nan;
  r.lo = std::max(lowerAt(x.lo), 0.0);
  r.hi = std::max(upperAt(x.hi), upperAt(x.lo == -kInf && x.hi > -kInf ? -mx : x.lo));
  r.flushable();
  return r;
}
}  // namespace interval_detail

template <Format F> Interval<F> exp2(const Interval<F>& x) {
  return interval_detail::expSpec(x, [](double t) { return std::exp2(t); });
}
template <Format F> Interval<F> exp(const Interval<F>& x) {
  return interval_detail::expSpec(x, [](double t) { return std::exp(t); });
}

namespace interval_detail {
// log2, log: 3 ULP outside [0.5, 2]; absolute error 2^-21 (fp32) / 2^-7 (fp16) inside
// (the spec states the same absolute bound for log and log2; `scale` multiplies it).
// The allowance jumps at 0.5 and 2 (the absolute bound is the wider), so the lower
// bound is the lesser of its values at x.lo and at 0.5, the upper the greater of its
// values at x.hi and at 2. IEEE at the ends: log(0) = -inf, log(+inf) = +inf exactly.
template <Format F, class Log>
Interval<F> logSpec(const Interval<F>& x, Log f, double scale) {
  if (x.hi < 0) return Interval<F>::exact(-kInf, kInf, true);
  const bool nan = x.nan || x.lo < 0;
  const double absErr = (F == Format::fp32 ? 0x1p-21 : 0x1p-7) * scale * (1.0 + tLooseness);
  auto inside = [](double t) { return t >= 0.5 && t <= 2.0; };
  auto lowerAt = [&](double t) {
    if (t <= 0) return -kInf;
    if (std::isinf(t)) return kInf;
    if (!inside(t)) return Interval<F>::withinUlps(f(t), -1, f(t), 1, 3.0, false).lo;
    const double y = nextDown(nextDown(f(t))) - absErr;
    return roundUp(y - tLooseness * quantum(y, F), F);
  };
  auto upperAt = [&](double t) {
    if (t <= 0) return -kInf;
    if (std::isinf(t)) return kInf;
    if (!inside(t)) return Interval<F>::withinUlps(f(t), -1, f(t), 1, 3.0, false).hi;
    const double y = nextUp(nextUp(f(t))) + absErr;
    return roundDown(y + tLooseness * quantum(y, F), F);
  };
  const double a = std::max(x.lo, 0.0), b = x.hi;
  Interval<F> r;
  r.nan = nan;
  r.lo = lowerAt(a);
  if (a < 0.5 && b >= 0.5) r.lo = std::min(r.lo, lowerAt(0.5));
  r.hi = upperAt(b);
  if (a <= 2.0 && b > 2.0) r.hi = std::max(r.hi, upperAt(2.0));
  r.flushable();
  return r;
}
}  // namespace interval_detail

template <Format F> Interval<F> log2(const Interval<F>& x) {
  return interval_detail::logSpec(x, [](double v) { return std::log2(v); }, 1.0);
}
template <Format F> Interval<F> log(const Interval<F>& x) {
  return interval_detail::logSpec(x, [](double v) { return std::log(v); }, 1.0);
}
// pow: inherited from exp2(y * log2(x)); undefined for x < 0, and for x = 0 with y <= 0.
template <Format F> Interval<F> pow(const Interval<F>& x, const Interval<F>& y) {
  return exp2(y * log2(x));
}
template <Format F> Interval<F> pow(const Interval<F>& x, double y) { return pow(x, Interval<F>(y)); }

// ---- alternatives ----------------------------------------------------------------------
// Where implementations lower a builtin in more than one way, the allowed set is the hull of
// the alternatives' intervals (VK-GL-CTS's `alternatives(...)` node). hull() is that node.
template <Format F> Interval<F> hull(const Interval<F>& a, const Interval<F>& b) {
  return Interval<F>::exact(std::min(a.lo, b.lo), std::max(a.hi, b.hi), a.nan || b.nan);
}
template <Format F> Vec3<Interval<F>> hull(const Vec3<Interval<F>>& a, const Vec3<Interval<F>>& b) {
  return {hull(a.x, b.x), hull(a.y, b.y), hull(a.z, b.z)};
}

// mix (FMix): the spec inherits its precision from "x * (1 - a) + y * a"; compilers also
// emit x + (y - x) * a (lavapipe's LLVM does, and so does a fused fma(y - x, a, x), whose
// single rounding lies inside the unfused form's interval). The CTS accepts both
// (glsBuiltinPrecisionTests.cpp, Mix: alternatives(x * (1 - a) + y * a, x + (y - x) * a)).
template <Format F> Interval<F> mix(const Interval<F>& a, const Interval<F>& b, const Interval<F>& t) {
  return hull(a * (1.0 - t) + b * t, a + (b - a) * t);
}

// normalize: the spec inherits it from x / length(x) = x / sqrt(dot(x, x)); drivers emit
// x * inversesqrt(dot(x, x)) (lavapipe, most GPU compilers). Both are admitted. length and
// distance have one definition each (sqrt(dot(x, x)), length(x - y)); reflect is
// i - 2 dot(n, i) n in either association (the CTS's alternatives) but no template calls it;
// smoothstep is not in the template vocabulary (docs/tolerance.md, "Alternatives").
template <Format F> Vec3<Interval<F>> normalize(const Vec3<Interval<F>>& x) {
  return hull(x / length(x), x * rsqrt(dot(x, x)));
}

// dot: products and sums in any order, possibly fused. Bound it as the exact sum widened
// by the worst-case rounding of a 3-term sum in either rounding direction:
// |error| <= 3 u sum|a_i b_i| with u = 2^(1 - digits); plus, for flush-to-zero, the
// magnitude (at most the smallest normal) of each product and of the one partial sum
// (of some two products) whose range reaches the subnormal range, and a subnormal spacing
// for each of the five roundings (where the relative bound does not hold).
template <Format F> Interval<F> dot(const Vec3<Interval<F>>& a, const Vec3<Interval<F>>& b) {
  const Interval<F>* ax[3] = {&a.x, &a.y, &a.z};
  const Interval<F>* bx[3] = {&b.x, &b.y, &b.z};
  double lo = 0, hi = 0, mag = 0, plo[3], phi[3];
  bool nan = false;
  for (int i = 0; i < 3; ++i) {
    bool pn = ax[i]->nan || bx[i]->nan ||
              (ax[i]->contains(0) && (std::isinf(bx[i]->lo) || std::isinf(bx[i]->hi))) ||
              (bx[i]->contains(0) && (std::isinf(ax[i]->lo) || std::isinf(ax[i]->hi)));
    interval_detail::corners(ax[i]->lo, ax[i]->hi, bx[i]->lo, bx[i]->hi,
                             [](double x, double y) { return x * y; }, plo[i], phi[i], pn);
    nan = nan || pn;
    lo += plo[i]; hi += phi[i];
    mag += std::max(std::fabs(plo[i]), std::fabs(phi[i]));
  }
  if (std::isnan(lo) || std::isnan(hi)) return Interval<F>::exact(-kInf, kInf, true);
  // a value in [l, h] that may be flushed loses at most min(mn, its magnitude)
  const double mn = traits(F).minNormal();
  auto flushLoss = [mn](double l, double h) {
    return l < mn && h > -mn ? std::min(mn, std::max(std::fabs(l), std::fabs(h))) : 0.0;
  };
  double flush = 0, pair = 0;
  for (int i = 0; i < 3; ++i) {
    flush += flushLoss(plo[i], phi[i]);
    pair = std::max(pair, flushLoss(plo[i] + plo[(i + 1) % 3], phi[i] + phi[(i + 1) % 3]));
  }
  const double u = std::ldexp(1.0, 1 - traits(F).digits);
  const double err = (3.0 * u * mag + flush + pair + 5.0 * traits(F).minSubnormal()) * (1.0 + tLooseness);
  return Interval<F>::rounded(lo - err, hi + err, nan);
}

using Interval32 = Interval<Format::fp32>;
using Interval16 = Interval<Format::fp16>;

}  // namespace brdfgen::oracle
