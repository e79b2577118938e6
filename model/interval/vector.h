// Interval<F>'s vector words (model/interval.h): dot, bounded as the exact sum widened by the worst
// rounding of a three-term sum, and normalize, the hull of its two lowerings. The others (length,
// cross, the vector arithmetic) are math.h's, written once for every scalar type.
#pragma once
#include <algorithm>
#include <cmath>

#include "model/format.h"
#include "model/interval/interval.h"
#include "model/interval/transcendental.h"
#include "model/math.h"

namespace brdfgen::ref {

template <Format F>
BRDFGEN_INLINE Vec3<Interval<F>> hull(const Vec3<Interval<F>>& a, const Vec3<Interval<F>>& b) {
  return {hull(a.x, b.x), hull(a.y, b.y), hull(a.z, b.z)};
}

// normalize: the spec inherits it from x / length(x) = x / sqrt(dot(x, x)); drivers emit
// x * inversesqrt(dot(x, x)) (lavapipe, most GPU compilers). Both are admitted. length and
// distance have one definition each (sqrt(dot(x, x)), length(x - y)); reflect is
// i - 2 dot(n, i) n in either association (the CTS's alternatives) but no template calls it;
// smoothstep is not in the template vocabulary (docs/tolerance.md, "Alternatives").
template <Format F>
BRDFGEN_INLINE Vec3<Interval<F>> normalize(const Vec3<Interval<F>>& x) {
  return hull(x / length(x), x * rsqrt(dot(x, x)));
}

// dot: products and sums in any order, possibly fused. Bound it as the exact sum widened
// by the worst-case rounding of a 3-term sum in either rounding direction:
// |error| <= 3 u sum|a_i b_i| with u = 2^(1 - digits); plus, for flush-to-zero, the
// magnitude (at most the smallest normal) of each product and of the one partial sum
// (of some two products) whose range reaches the subnormal range, and a subnormal spacing
// for each of the five roundings (where the relative bound does not hold).
template <Format F>
BRDFGEN_INLINE Interval<F> dot(const Vec3<Interval<F>>& a, const Vec3<Interval<F>>& b) {
  const Interval<F>* ax[3] = {&a.x, &a.y, &a.z};
  const Interval<F>* bx[3] = {&b.x, &b.y, &b.z};
  double lo = 0, hi = 0, mag = 0, plo[3], phi[3];
  bool nan = false;
  for (int i = 0; i < 3; ++i) {
    bool pn = ax[i]->nan || bx[i]->nan || (ax[i]->contains(0) && (std::isinf(bx[i]->lo) || std::isinf(bx[i]->hi))) ||
              (bx[i]->contains(0) && (std::isinf(ax[i]->lo) || std::isinf(ax[i]->hi)));
    interval_detail::corners(
        ax[i]->lo, ax[i]->hi, bx[i]->lo, bx[i]->hi, [](double x, double y) { return x * y; }, plo[i], phi[i], pn);
    nan = nan || pn;
    lo += plo[i];
    hi += phi[i];
    mag += std::max(std::fabs(plo[i]), std::fabs(phi[i]));
  }
  if (std::isnan(lo) || std::isnan(hi)) [[unlikely]]
    return Interval<F>::unbounded(true);
  // a value in [l, h] that may be flushed loses at most min(mn, its magnitude)
  const double mn = traits(F).minNormal();
  auto flushLoss = [mn](double l, double h) BRDFGEN_LAMBDA_INLINE {
    return l < mn && h > -mn ? std::min(mn, std::max(std::fabs(l), std::fabs(h))) : 0.0;
  };
  double flush = 0, pair = 0;
  for (int i = 0; i < 3; ++i) {
    flush += flushLoss(plo[i], phi[i]);
    pair = std::max(pair, flushLoss(plo[i] + plo[(i + 1) % 3], phi[i] + phi[(i + 1) % 3]));
  }
  const double u = pow2(1 - traits(F).digits);
  const double err = (3.0 * u * mag + flush + pair + 5.0 * traits(F).minSubnormal()) * (1.0 + tLooseness);
  return Interval<F>::rounded(lo - err, hi + err, nan);
}

}  // namespace brdfgen::ref
