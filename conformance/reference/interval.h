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
#pragma once
#include <algorithm>
#include <cmath>

#include "conformance/reference/format.h"
#include "conformance/reference/math.h"

namespace brdfgen::ref {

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
    Interval r;
    r.nan = maybeNan || std::isnan(a) || std::isnan(b);
    if (std::isnan(a)) a = -kInf;
    if (std::isnan(b)) b = kInf;
    r.lo = roundDown(aExact ? a : std::nextafter(a, -kInf), F);
    r.hi = roundUp(bExact ? b : std::nextafter(b, kInf), F);
    if (tLooseness > 0) {
      if (std::isfinite(r.lo)) r.lo -= tLooseness * quantum(r.lo, F);
      if (std::isfinite(r.hi)) r.hi += tLooseness * quantum(r.hi, F);
    }
    r.flushable();
    return r;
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
struct Bounds {
  double lo = kInf, hi = -kInf;
  bool loExact = true, hiExact = true, nan = false;
};
inline Bounds productCorners(double a, double b, double c, double d) {
  Bounds r;
  const double xs[4][2] = {{a, c}, {a, d}, {b, c}, {b, d}};
  for (const auto& xy : xs) {
    const double p = xy[0] * xy[1];
    if (std::isnan(p)) { r.nan = true; continue; }
    const bool exact = std::isinf(p) || std::fma(xy[0], xy[1], -p) == 0.0;
    if (p < r.lo || (p == r.lo && !exact)) { r.lo = p; r.loExact = exact; }
    if (p > r.hi || (p == r.hi && !exact)) { r.hi = p; r.hiExact = exact; }
  }
  if (r.lo > r.hi) { r.lo = -kInf; r.hi = kInf; }
  return r;
}
// Exact iff the double sum has no rounding error (Knuth's TwoSum).
inline bool sumExact(double a, double b, double s) {
  if (!std::isfinite(s)) return true;
  const double bb = s - a;
  return (a - (s - bb)) + (b - bb) == 0.0;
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
  return Interval<F>::rounded(lo, hi, nan, interval_detail::sumExact(a.lo, b.lo, lo),
                              interval_detail::sumExact(a.hi, b.hi, hi));
}
template <Format F> Interval<F> operator-(const Interval<F>& a, const Interval<F>& b) { return a + (-b); }

template <Format F> Interval<F> operator*(const Interval<F>& a, const Interval<F>& b) {
  interval_detail::Bounds p = interval_detail::productCorners(a.lo, a.hi, b.lo, b.hi);
  bool nan = a.nan || b.nan || p.nan;
  // 0 * inf inside the operands (not only at corners)
  if ((a.contains(0) && (std::isinf(b.lo) || std::isinf(b.hi))) ||
      (b.contains(0) && (std::isinf(a.lo) || std::isinf(a.hi))))
    nan = true;
  return Interval<F>::rounded(p.lo, p.hi, nan, p.loExact, p.hiExact);
}

template <Format F> Interval<F> operator/(const Interval<F>& a, const Interval<F>& b) {
  bool nan = a.nan || b.nan;
  double lo, hi;
  if (b.lo <= 0 && b.hi >= 0) {
    // The divisor may be zero (or flushed to it): the quotient may be anything, and 0/0 NaN.
    if (a.contains(0) || b.lo == 0 || b.hi == 0) nan = nan || a.contains(0);
    lo = -kInf; hi = kInf;
    if (b.lo == 0 && b.hi > 0 && a.lo >= 0) lo = 0;       // [+, +] / [0, +]
    if (b.lo == 0 && b.hi > 0 && a.hi <= 0) hi = 0;
    if (b.hi == 0 && b.lo < 0 && a.lo >= 0) hi = 0;
    if (b.hi == 0 && b.lo < 0 && a.hi <= 0) lo = 0;
    if (b.lo == 0 && b.hi == 0) { lo = -kInf; hi = kInf; nan = true; }
    return Interval<F>::exact(lo, hi, nan);
  }
  interval_detail::corners(a.lo, a.hi, b.lo, b.hi, [](double x, double y) { return x / y; }, lo, hi, nan);
  Interval<F> r = Interval<F>::rounded(lo, hi, nan);
  // 2.5 ULP inside the divisor's specified range; outside it the spec gives no bound.
  const double range = F == Format::fp32 ? 0x1p126 : 0x1p14;
  const double bmin = std::min(std::fabs(b.lo), std::fabs(b.hi)), bmax = std::max(std::fabs(b.lo), std::fabs(b.hi));
  if (bmin < 1.0 / range || bmax > range) return Interval<F>::exact(-kInf, kInf, r.nan);
  interval_detail::widenUlps(r.lo, r.hi, 2.5, F);
  r.flushable();
  return r;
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
template <Format F> Interval<F> inversesqrtSpec(const Interval<F>& x) {
  bool nan = x.nan || x.lo < 0;
  double lo = x.hi <= 0 ? kInf : 1.0 / std::sqrt(x.hi);
  double hi = x.lo <= 0 ? kInf : 1.0 / std::sqrt(x.lo);
  if (x.hi < 0) return Interval<F>::exact(-kInf, kInf, true);
  Interval<F> r = Interval<F>::rounded(lo, hi, nan);
  interval_detail::widenUlps(r.lo, r.hi, 2.0, F);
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

template <Format F> Interval<F> exp2(const Interval<F>& x) {
  Interval<F> r = Interval<F>::rounded(std::exp2(x.lo), std::exp2(x.hi), x.nan);
  const double ax = std::max(std::fabs(x.lo), std::fabs(x.hi));
  const double ulps = (F == Format::fp32 ? 3.0 : 1.0) + 2.0 * ax;
  interval_detail::widenUlps(r.lo, r.hi, std::isfinite(ulps) ? ulps : 0, F);
  if (!std::isfinite(ulps)) { r.lo = 0; r.hi = kInf; }
  r.lo = std::max(r.lo, 0.0);
  r.flushable();
  return r;
}
template <Format F> Interval<F> exp(const Interval<F>& x) {
  Interval<F> r = Interval<F>::rounded(std::exp(x.lo), std::exp(x.hi), x.nan);
  const double ax = std::max(std::fabs(x.lo), std::fabs(x.hi));
  interval_detail::widenUlps(r.lo, r.hi, (F == Format::fp32 ? 3.0 : 1.0) + 2.0 * ax, F);
  r.lo = std::max(r.lo, 0.0);
  r.flushable();
  return r;
}

namespace interval_detail {
template <Format F, class Log>
Interval<F> logSpec(const Interval<F>& x, Log f, double scale) {
  if (x.hi < 0) return Interval<F>::exact(-kInf, kInf, true);
  bool nan = x.nan || x.lo < 0;
  const double a = std::max(x.lo, 0.0), b = x.hi;
  double lo = a == 0 ? -kInf : f(a), hi = b == 0 ? -kInf : f(b);
  Interval<F> r = Interval<F>::rounded(lo, hi, nan);
  // Near 1 the spec bounds the absolute error (2^-21 fp32, 2^-7 fp16) for log2; log's
  // absolute bound is the same scaled by ln 2 — we take log2's, which is the larger.
  const double absErr = (F == Format::fp32 ? 0x1p-21 : 0x1p-7) * scale * (1.0 + tLooseness);
  auto widen = [&](double& bound, double at, double dir) {
    if (!std::isfinite(bound)) return;
    if (at >= 0.5 && at <= 2.0) bound += dir * absErr;
    else bound += dir * 3.0 * (1.0 + tLooseness) * quantum(bound, F);
  };
  widen(r.lo, a, -1.0);
  widen(r.hi, b, +1.0);
  // An interval spanning [0.5, 2] keeps the larger of both bounds at each end.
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

template <Format F> Interval<F> mix(const Interval<F>& a, const Interval<F>& b, const Interval<F>& t) {
  return a * (1.0 - t) + b * t;
}

// dot: products and sums in any order, possibly fused. Bound it as the exact sum widened
// by the worst-case rounding of a 3-term sum in either rounding direction:
// |error| <= 3 u sum|a_i b_i| with u = 2^(1 - digits), plus flush-to-zero of each product.
template <Format F> Interval<F> dot(const Vec3<Interval<F>>& a, const Vec3<Interval<F>>& b) {
  Interval<F> p[3];
  const Interval<F>* ax[3] = {&a.x, &a.y, &a.z};
  const Interval<F>* bx[3] = {&b.x, &b.y, &b.z};
  double lo = 0, hi = 0, mag = 0;
  bool nan = false;
  for (int i = 0; i < 3; ++i) {
    double plo, phi;
    bool pn = ax[i]->nan || bx[i]->nan;
    interval_detail::corners(ax[i]->lo, ax[i]->hi, bx[i]->lo, bx[i]->hi,
                             [](double x, double y) { return x * y; }, plo, phi, pn);
    nan = nan || pn;
    lo += plo; hi += phi;
    mag += std::max(std::fabs(plo), std::fabs(phi));
  }
  if (std::isnan(lo) || std::isnan(hi)) return Interval<F>::exact(-kInf, kInf, true);
  const double u = std::ldexp(1.0, 1 - traits(F).digits);
  const double err = (3.0 * u * mag + 3.0 * traits(F).minNormal()) * (1.0 + tLooseness);
  return Interval<F>::rounded(lo - err, hi + err, nan);
}

using Interval32 = Interval<Format::fp32>;
using Interval16 = Interval<Format::fp16>;

}  // namespace brdfgen::ref
