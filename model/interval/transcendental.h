// Interval<F>'s transcendental words (model/interval.h): inversesqrt and sqrt, exp2 and exp, log2
// and log, and pow, each the format values within the spec's allowance (precision(op, F),
// precision.h) of the exact function over the interval.
#pragma once
#include <algorithm>
#include <cmath>

#include "model/format.h"
#include "model/interval/interval.h"
#include "model/precision.h"

namespace brdfgen::ref {

// inversesqrt: 2 ULP; IEEE at the ends: inversesqrt(0) = +inf, inversesqrt(+inf) = 0.
template <Format F>
BRDFGEN_INLINE Interval<F> inversesqrtSpec(const Interval<F>& x) {
  if (x.hi < 0) [[unlikely]]
    return Interval<F>::unbounded(true);
  const bool nan = x.nan || x.lo < 0;
  auto at = [](double t, int& err) BRDFGEN_LAMBDA_INLINE {
    err = (t <= 0 || std::isinf(t)) ? 0 : 1;  // 1: two double roundings, direction unknown
    return t <= 0 ? kInf : std::isinf(t) ? 0.0 : 1.0 / std::sqrt(t);
  };
  int loErr, hiErr;
  const double lo = at(x.hi, loErr), hi = at(std::max(x.lo, 0.0), hiErr);
  Interval<F> r = Interval<F>::withinUlps(lo, -loErr, hi, hiErr, precision(Op::inversesqrt, F).ulps, nan);
  r.lo = std::max(r.lo, 0.0);
  return r;
}
template <Format F>
BRDFGEN_INLINE Interval<F> rsqrt(const Interval<F>& x) {
  return inversesqrtSpec(x);
}
template <Format F>
BRDFGEN_INLINE Interval<F> sqrt(const Interval<F>& x) {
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
BRDFGEN_INLINE Interval<F> expSpec(const Interval<F>& x, Exp f) {
  constexpr Allowance p = precision(Op::exp, F);
  const double mx = traits(F).maxFinite;
  // Both bounds of the allowance around f(t): withinUlps decides flushing on the pair.
  auto at = [&](double t)
                BRDFGEN_LAMBDA_INLINE { return withinUlpsAt<F>(f(t), p.ulps + p.ulpsPerAbsX * std::fabs(t)); };
  auto lowerAt = [&](double t, const Interval<F>& w) BRDFGEN_LAMBDA_INLINE {
    return t == -kInf ? 0.0 : t == kInf ? kInf : w.lo;
  };
  auto upperAt = [&](double t, const Interval<F>& w) BRDFGEN_LAMBDA_INLINE {
    return t == -kInf ? 0.0 : t == kInf ? kInf : w.hi;
  };
  // (a NaN bound, which no operation makes, is evaluated as the straightforward form did)
  const bool loFinite = x.lo != -kInf && x.lo != kInf, hiFinite = x.hi != -kInf && x.hi != kInf;
  const Interval<F> wlo = loFinite ? at(x.lo) : Interval<F>();
  const Interval<F> whi = !hiFinite ? Interval<F>() : x.hi == x.lo ? wlo : at(x.hi);
  Interval<F> r;
  r.nan = x.nan;
  r.lo = std::max(lowerAt(x.lo, wlo), 0.0);
  double second;
  if (x.lo == -kInf && x.hi > -kInf) [[unlikely]]
    second = upperAt(-mx, at(-mx));
  else
    second = upperAt(x.lo, wlo);
  r.hi = std::max(upperAt(x.hi, whi), second);
  r.flushable();
  return r;
}
}  // namespace interval_detail

template <Format F>
BRDFGEN_INLINE Interval<F> exp2(const Interval<F>& x) {
  return interval_detail::expSpec(x, [](double t) BRDFGEN_LAMBDA_INLINE { return std::exp2(t); });
}
template <Format F>
BRDFGEN_INLINE Interval<F> exp(const Interval<F>& x) {
  return interval_detail::expSpec(x, [](double t) BRDFGEN_LAMBDA_INLINE { return std::exp(t); });
}

namespace interval_detail {
// log2, log: 3 ULP outside [0.5, 2]; absolute error 2^-21 (fp32) / 2^-7 (fp16) inside
// (the spec states the same absolute bound for log and log2; `scale` multiplies it).
// The allowance jumps at 0.5 and 2 (the absolute bound is the wider), so the lower
// bound is the lesser of its values at x.lo and at 0.5, the upper the greater of its
// values at x.hi and at 2. IEEE at the ends: log(0) = -inf, log(+inf) = +inf exactly.
template <Format F, class Log>
BRDFGEN_INLINE Interval<F> logSpec(const Interval<F>& x, Log f, double scale) {
  if (x.hi < 0) [[unlikely]]
    return Interval<F>::unbounded(true);
  constexpr Allowance p = precision(Op::log, F);
  const bool nan = x.nan || x.lo < 0;
  const double L = tLooseness;
  const double absErr = p.absolute() * scale * (1.0 + L);
  auto inside = [&](double t) BRDFGEN_LAMBDA_INLINE { return t >= p.absoluteFrom && t <= p.absoluteTo; };
  // f(ft) at a t > 0 finite: the lower bound of its allowance
  auto lowerOf = [&](double t, double ft) BRDFGEN_LAMBDA_INLINE {
    if (!inside(t)) return withinUlpsAt<F>(ft, p.ulps).lo;
    const double y = nextDownTimes(ft, 2) - absErr;
    return roundUp(L > 0 ? y - L * quantum(y, F) : y, F);
  };
  auto upperOf = [&](double t, double ft) BRDFGEN_LAMBDA_INLINE {
    if (!inside(t)) return withinUlpsAt<F>(ft, p.ulps).hi;
    const double y = nextUpTimes(ft, 2) + absErr;
    return roundDown(L > 0 ? y + L * quantum(y, F) : y, F);
  };
  auto lowerAt = [&](double t) BRDFGEN_LAMBDA_INLINE {
    return t <= 0 ? -kInf : std::isinf(t) ? kInf : lowerOf(t, f(t));
  };
  auto upperAt = [&](double t) BRDFGEN_LAMBDA_INLINE {
    return t <= 0 ? -kInf : std::isinf(t) ? kInf : upperOf(t, f(t));
  };
  const double a = std::max(x.lo, 0.0), b = x.hi;
  Interval<F> r;
  r.nan = nan;
  if (a == b && a > 0 && !std::isinf(a)) {  // a point: f once
    const double fa = f(a);
    r.lo = lowerOf(a, fa);
    r.hi = upperOf(a, fa);
  } else {
    r.lo = lowerAt(a);
    if (a < p.absoluteFrom && b >= p.absoluteFrom) r.lo = std::min(r.lo, lowerAt(p.absoluteFrom));
    r.hi = upperAt(b);
    if (a <= p.absoluteTo && b > p.absoluteTo) r.hi = std::max(r.hi, upperAt(p.absoluteTo));
  }
  r.flushable();
  return r;
}
}  // namespace interval_detail

template <Format F>
BRDFGEN_INLINE Interval<F> log2(const Interval<F>& x) {
  return interval_detail::logSpec(
      x, [](double v) BRDFGEN_LAMBDA_INLINE { return std::log2(v); }, 1.0);
}
template <Format F>
BRDFGEN_INLINE Interval<F> log(const Interval<F>& x) {
  return interval_detail::logSpec(
      x, [](double v) BRDFGEN_LAMBDA_INLINE { return std::log(v); }, 1.0);
}
// pow: inherited from exp2(y * log2(x)); undefined for x < 0, and for x = 0 with y <= 0.
template <Format F>
BRDFGEN_INLINE Interval<F> pow(const Interval<F>& x, const Interval<F>& y) {
  return exp2(y * log2(x));
}
template <Format F>
BRDFGEN_INLINE Interval<F> pow(const Interval<F>& x, double y) {
  return pow(x, Interval<F>(y));
}

}  // namespace brdfgen::ref
