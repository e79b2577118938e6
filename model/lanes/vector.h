// Lanes<F>'s vector words (model/lanes/), the lanes form of model/interval/vector.h: dot, with the
// scalar's corners, sums, flush allowances and rounding in the same order, and normalize, the hull
// of its two lowerings, which share one dot(x, x) and its inverse square root.
#pragma once
#include "model/format.h"
#include "model/interval/vector.h"
#include "model/lanes/interval.h"
#include "model/lanes/simd.h"
#include "model/lanes/transcendental.h"
#include "model/math.h"

namespace brdfgen::ref {
inline namespace BRDFGEN_LANES_NS {

template <Format F>
BRDFGEN_INLINE Vec3<Lanes<F>> hull(const Vec3<Lanes<F>>& a, const Vec3<Lanes<F>>& b) {
  return {hull(a.x, b.x), hull(a.y, b.y), hull(a.z, b.z)};
}
// (x / length(x) = x / sqrt(dot(x, x)) and x * rsqrt(dot(x, x)) share dot(x, x) and its
// inversesqrtSpec, each computed once: the operations are deterministic, so the bits are those
// of computing them twice)
template <Format F>
BRDFGEN_INLINE Vec3<Lanes<F>> normalize(const Vec3<Lanes<F>>& x) {
  const Lanes<F> d = dot(x, x), is = inversesqrtSpec(d);
  return hull(x / sqrtFrom(d, is), x * is);
}

// Interval<F>'s dot: the same corners, sums, flush allowances and rounding, in the same order.
template <Format F>
BRDFGEN_INLINE Lanes<F> dot(const Vec3<Lanes<F>>& a, const Vec3<Lanes<F>>& b) {
  using namespace lanes;
  const Lanes<F>* ax[3] = {&a.x, &a.y, &a.z};
  const Lanes<F>* bx[3] = {&b.x, &b.y, &b.z};
  const D inf = splat(kInf);
  D lo = splat(0.0), hi = splat(0.0), mag = splat(0.0), plo[3], phi[3];
  M nan = splatM(0);
  for (int i = 0; i < 3; ++i) {
    M pn = ax[i]->nan | bx[i]->nan | (containsZero(*ax[i]) & (isinf(bx[i]->lo) | isinf(bx[i]->hi))) |
           (containsZero(*bx[i]) & (isinf(ax[i]->lo) | isinf(ax[i]->hi)));
    // both factors points (bit for bit: the corners of [-0, +0] differ), in every lane: the
    // four corners are one product, and the loop below gives it (or, where it is NaN, the
    // whole line)
    if (all((asM(ax[i]->lo) == asM(ax[i]->hi)) & (asM(bx[i]->lo) == asM(bx[i]->hi)))) {
      const D p = ax[i]->lo * bx[i]->lo;
      const M isNan = lanes::isnan(p);
      pn |= isNan;
      plo[i] = select(isNan, -inf, p);
      phi[i] = select(isNan, inf, p);
    } else {
      const D v[4] = {ax[i]->lo * bx[i]->lo, ax[i]->lo * bx[i]->hi, ax[i]->hi * bx[i]->lo, ax[i]->hi * bx[i]->hi};
      D l = inf, h = -inf;
      for (const D& x : v) {
        const M isNan = lanes::isnan(x);
        pn |= isNan;
        l = select(isNan, l, stdMin(l, x));
        h = select(isNan, h, stdMax(h, x));
      }
      const M empty = l > h;
      plo[i] = select(empty, -inf, l);
      phi[i] = select(empty, inf, h);
    }
    nan |= pn;
    lo += plo[i];
    hi += phi[i];
    mag += stdMax(fabs(plo[i]), fabs(phi[i]));
  }
  const D mn = splat(traits(F).minNormal());
  auto flushLoss = [&](D l, D h) {
    return select((l < mn) & (h > -mn), stdMin(mn, stdMax(fabs(l), fabs(h))), splat(0.0));
  };
  D flush = splat(0.0), pair = splat(0.0);
  for (int i = 0; i < 3; ++i) {
    flush += flushLoss(plo[i], phi[i]);
    pair = stdMax(pair, flushLoss(plo[i] + plo[(i + 1) % 3], phi[i] + phi[(i + 1) % 3]));
  }
  const double u = ref::pow2(1 - traits(F).digits);
  const D err = (splat(3.0 * u) * mag + flush + pair + splat(5.0 * traits(F).minSubnormal())) * splat(1.0 + tLooseness);
  // a NaN sum takes the scalar path (unbounded)
  const D a0 = lo - err, b0 = hi + err;
  const M slow = lanes::isnan(lo) | lanes::isnan(hi) | lanes::isnan(a0) | lanes::isnan(b0);
  Lanes<F> r = Lanes<F>::roundedSigned(a0, splatM(-1), b0, splatM(1), nan);
  scalarIn(
      slow, r, [](const Vec3<Interval<F>>& x, const Vec3<Interval<F>>& y) { return dot(x, y); }, a, b);
  return r;
}

}  // namespace BRDFGEN_LANES_NS
}  // namespace brdfgen::ref
