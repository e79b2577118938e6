// Lanes<F>'s transcendental words (model/lanes/), the lanes form of model/interval/transcendental.h:
// inversesqrt and sqrt through the vector square root; exp2, exp, log2, log and pow around the
// library's function, called lane by lane where the operand changed since the call site's last call.
#pragma once
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "model/format.h"
#include "model/interval/transcendental.h"
#include "model/lanes/interval.h"
#include "model/lanes/simd.h"
#include "model/precision.h"

namespace brdfgen::ref {
inline namespace BRDFGEN_LANES_NS {

template <Format F>
BRDFGEN_INLINE Lanes<F> inversesqrtSpec(const Lanes<F>& x) {
  using namespace lanes;
  const D zero = splat(0.0), inf = splat(kInf);
  const M nan = x.nan | (x.lo < zero);
  auto at = [&](D t, M& err) {
    const M exactEnd = (t <= zero) | isinf(t);
    err = select(exactEnd, splatM(0), splatM(1));
    return select(t <= zero, inf, select(isinf(t), zero, splat(1.0) / sqrtByLane(t)));
  };
  M loErr, hiErr;
  const D lo = at(x.hi, loErr), hi = at(stdMax(x.lo, zero), hiErr);
  M far = splatM(0);
  Lanes<F> r = Lanes<F>::withinUlps(lo, -loErr, hi, hiErr, precision(Op::inversesqrt, F).ulps, nan, far);
  r.lo = stdMax(r.lo, zero);
  scalarIn(
      far | (x.hi < zero), r, [](const Interval<F>& t) { return inversesqrtSpec(t); }, x);
  return r;
}
template <Format F>
BRDFGEN_INLINE Lanes<F> rsqrt(const Lanes<F>& x) {
  return inversesqrtSpec(x);
}
// Interval<F>'s sqrt(x) from x's inverse square root is = inversesqrtSpec(x)
template <Format F>
BRDFGEN_INLINE Lanes<F> sqrtFrom(const Lanes<F>& x, const Lanes<F>& is) {
  Lanes<F> r = Lanes<F>(1.0) / is;
  r.lo = lanes::select(lanes::containsZero(x), lanes::stdMin(r.lo, lanes::splat(0.0)), r.lo);
  return r;
}
template <Format F>
BRDFGEN_INLINE Lanes<F> sqrt(const Lanes<F>& x) {
  return sqrtFrom(x, inversesqrtSpec(x));
}

// The transcendentals: interval_detail::expSpec and logSpec on the lanes, around the library's
// function, which is called lane by lane (the scalar one: the same bits) at each bound. The
// same operand gives the same result (the functions are deterministic), so each call site of
// the library keeps, per thread, its last operand and result in every lane and calls it only
// where the operand changed: a term that takes pow of the same value twice (G_SchlickGGX's k,
// once for n.v and once for n.l) calls the library once. (Plain arrays: a thread_local of
// class type could need an initializer, which would not be compiled for the lanes' target.)
// A lane the common path does not cover (a NaN bound, a -inf lower bound under a finite upper
// one for exp, a negative interval for log, a nudge near the ends of the double range) is
// computed by the scalar operation.
namespace lanes {
struct Memo {
  uint64_t t[N];
  double ft[N];
  bool valid[N];
};
// f at the lanes in `use` (1 elsewhere: a value that takes no slow path below)
template <class Fn>
BRDFGEN_INLINE D byLane(D t, M use, Memo& m, Fn f) {
  D r = splat(1.0);
  for (int k = 0; k < N; ++k) {
    if (!use[k]) continue;
    const uint64_t b = std::bit_cast<uint64_t>(t[k]);
    if (!(m.valid[k] && m.t[k] == b)) {
      m.t[k] = b;
      m.ft[k] = f(t[k]);
      m.valid[k] = true;
    }
    r[k] = m.ft[k];
  }
  return r;
}
// interval_detail::withinUlpsAt: the format values within k ULPs of ft, both bounds
template <Format F, class K>
BRDFGEN_INLINE Lanes<F> withinUlpsAt(D ft, K k, M& far) {
  return Lanes<F>::withinUlps(ft, splatM(-1), ft, splatM(1), k, splatM(0), far);
}

// interval_detail::expSpec, in either tier (withinUlps loosens the allowance)
template <Format F, class Fn>
BRDFGEN_INLINE Lanes<F> expSpec(const Lanes<F>& x, Memo& atLo, Memo& atHi, Fn f) {
  constexpr Allowance p = precision(Op::exp, F);
  const D inf = splat(kInf), zero = splat(0.0);
  const M loFinite = (x.lo != -inf) & (x.lo != inf), hiFinite = (x.hi != -inf) & (x.hi != inf);
  const M point = x.hi == x.lo;
  const D flo = byLane(x.lo, loFinite, atLo, f);
  const D fhi = select(point, flo, byLane(x.hi, hiFinite & ~point, atHi, f));
  M far = splatM(0);
  const Lanes<F> wlo = withinUlpsAt<F>(flo, splat(p.ulps) + splat(p.ulpsPerAbsX) * fabs(x.lo), far);
  const Lanes<F> whi = withinUlpsAt<F>(fhi, splat(p.ulps) + splat(p.ulpsPerAbsX) * fabs(x.hi), far);
  auto end = [&](D t, D w) BRDFGEN_LAMBDA_INLINE { return select(t == -inf, zero, select(t == inf, inf, w)); };
  Lanes<F> r;
  r.nan = x.nan;
  r.lo = stdMax(end(x.lo, wlo.lo), zero);
  r.hi = stdMax(end(x.hi, whi.hi), end(x.lo, wlo.hi));
  r.flushable();
  const M slow = far | isnan(x.lo) | isnan(x.hi) | ((x.lo == -inf) & (x.hi > -inf));
  scalarIn(
      slow, r, [f](const Interval<F>& t) { return interval_detail::expSpec(t, f); }, x);
  return r;
}

// interval_detail::logSpec, in either tier (tLooseness); f(0.5) and f(2), where the allowance
// changes, are taken once per call.
template <Format F, class Fn>
BRDFGEN_INLINE Lanes<F> logSpec(const Lanes<F>& x, Memo& atLo, Memo& atHi, Fn f, double scale) {
  constexpr Allowance p = precision(Op::log, F);
  const D inf = splat(kInf), zero = splat(0.0), from = splat(p.absoluteFrom), to = splat(p.absoluteTo);
  const double L = tLooseness;
  const D absErr = splat(p.absolute() * scale * (1.0 + L));
  // the warn tier's L more quanta of the moved bound, before its rounding back inward
  auto loosen = [&](D y, double sign) BRDFGEN_LAMBDA_INLINE { return L > 0 ? y + splat(sign * L) * quantum<F>(y) : y; };
  M far = splatM(0);
  auto inside = [&](D t) BRDFGEN_LAMBDA_INLINE { return (t >= from) & (t <= to); };
  // nextDownTimes(ft, 2) is nextDown twice, wherever ft lies
  // (the ULP allowance's far nudges matter only where it applies, outside [from, to])
  auto lowerOf = [&](D t, D ft) BRDFGEN_LAMBDA_INLINE {
    const D near = roundUp<F>(loosen(nextDown(nextDown(ft)) - absErr, -1.0));
    M ulpFar = splatM(0);
    const D ulp = withinUlpsAt<F>(ft, p.ulps, ulpFar).lo;
    far |= ulpFar & ~inside(t);
    return select(inside(t), near, ulp);
  };
  auto upperOf = [&](D t, D ft) BRDFGEN_LAMBDA_INLINE {
    const D near = roundDown<F>(loosen(nextUp(nextUp(ft)) + absErr, 1.0));
    M ulpFar = splatM(0);
    const D ulp = withinUlpsAt<F>(ft, p.ulps, ulpFar).hi;
    far |= ulpFar & ~inside(t);
    return select(inside(t), near, ulp);
  };
  auto end = [&](D t, D w) BRDFGEN_LAMBDA_INLINE { return select(t <= zero, -inf, select(isinf(t), inf, w)); };
  const D a = stdMax(x.lo, zero), b = x.hi;
  const M aCalled = (a > zero) & ~isinf(a), bCalled = (b > zero) & ~isinf(b), point = a == b;
  const D fa = byLane(a, aCalled, atLo, f);
  const D fb = select(point, fa, byLane(b, bCalled & ~point, atHi, f));
  const D fFrom = splat(f(p.absoluteFrom)), fTo = splat(f(p.absoluteTo));
  Lanes<F> r;
  r.nan = x.nan | (x.lo < zero);
  r.lo = end(a, lowerOf(a, fa));
  r.lo = select((a < from) & (b >= from), stdMin(r.lo, lowerOf(from, fFrom)), r.lo);
  r.hi = end(b, upperOf(b, fb));
  r.hi = select((a <= to) & (b > to), stdMax(r.hi, upperOf(to, fTo)), r.hi);
  r.flushable();
  const M slow = far | (x.hi < zero) | isnan(x.lo) | isnan(x.hi);
  scalarIn(
      slow, r, [f, scale](const Interval<F>& t) { return interval_detail::logSpec(t, f, scale); }, x);
  return r;
}
}  // namespace lanes
// The last call's operand and result, all lanes (raw arrays: see Memo): the same operand again
// (pow(x, 2) for n.v and then n.l, or the same x in every vector) in the same tier gives the same
// result.
namespace lanes {
struct LastCall {
  double lo[N], hi[N], rlo[N], rhi[N];
  int64_t nan[N], rnan[N];
  double looseness;  // the tier the result is of (tLooseness)
  bool valid;
};
template <class V, class T>
BRDFGEN_INLINE V loaded(const T (&a)[N]) {
  V v;
  std::memcpy(&v, a, sizeof v);
  return v;
}
template <class T, class V>
BRDFGEN_INLINE void store(T (&a)[N], V v) {
  std::memcpy(a, &v, sizeof v);
}
// (compared as vectors of bits: memcmp expanded to eight-byte compares)
template <Format F, class Fn>
BRDFGEN_INLINE Lanes<F> remembered(const Lanes<F>& x, LastCall& last, Fn compute) {
  const double looseness = tLooseness;
  if (last.valid && last.looseness == looseness &&
      all((asM(loaded<D>(last.lo)) == asM(x.lo)) & (asM(loaded<D>(last.hi)) == asM(x.hi)) &
          (loaded<M>(last.nan) == x.nan)))
    return Lanes<F>::exact(loaded<D>(last.rlo), loaded<D>(last.rhi), loaded<M>(last.rnan));
  const Lanes<F> r = compute();
  last.looseness = looseness;
  store(last.lo, x.lo);
  store(last.hi, x.hi);
  store(last.nan, x.nan);
  store(last.rlo, r.lo);
  store(last.rhi, r.hi);
  store(last.rnan, r.nan);
  last.valid = true;
  return r;
}
}  // namespace lanes
#define BRDFGEN_LANES_TRANSCENDENTAL(fn, spec, ...)                                                             \
  template <Format F>                                                                                           \
  BRDFGEN_INLINE Lanes<F> fn(const Lanes<F>& x) {                                                               \
    static thread_local lanes::Memo atLo, atHi;                                                                 \
    static thread_local lanes::LastCall last;                                                                   \
    return lanes::remembered(x, last, [&]() BRDFGEN_LAMBDA_INLINE {                                             \
      return lanes::spec(x, atLo, atHi, [](double t) BRDFGEN_LAMBDA_INLINE { return std::fn(t); } __VA_ARGS__); \
    });                                                                                                         \
  }
BRDFGEN_LANES_TRANSCENDENTAL(exp2, expSpec)
BRDFGEN_LANES_TRANSCENDENTAL(exp, expSpec)
BRDFGEN_LANES_TRANSCENDENTAL(log2, logSpec, , 1.0)
BRDFGEN_LANES_TRANSCENDENTAL(log, logSpec, , 1.0)
#undef BRDFGEN_LANES_TRANSCENDENTAL
template <Format F>
BRDFGEN_INLINE Lanes<F> pow(const Lanes<F>& x, const Lanes<F>& y) {
  return exp2(y * log2(x));
}
template <Format F>
BRDFGEN_INLINE Lanes<F> pow(const Lanes<F>& x, double y) {
  return pow(x, Lanes<F>(y));
}

}  // namespace BRDFGEN_LANES_NS
}  // namespace brdfgen::ref
