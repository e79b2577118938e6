// model/blend_spellings.h's roundingOf on the lanes (model/lanes/): so that blendForms, a
// template, evaluates the blends' forms on Lanes<F> as it does on Interval<F>, lane by lane the
// same bits (test_interval_lanes.cpp compares the judgements of check --include's spellings).
#pragma once
#include "model/blend_spellings.h"
#include "model/format.h"
#include "model/interval/interval.h"
#include "model/lanes/interval.h"
#include "model/lanes/simd.h"

namespace brdfgen::ref {
inline namespace BRDFGEN_LANES_NS {

// roundingOf(Interval<F>): [-u, u] with u one ULP (1 + tLooseness in the warn tier) at the
// larger bound's magnitude, at least what flushing loses where the interval reaches the
// subnormal range; anything (and NaN) where a bound is infinite or the interval may be NaN.
// (The lanes' bounds are never NaN: fmax and fmin of numbers are the larger and the smaller.)
template <Format F>
BRDFGEN_INLINE Lanes<F> roundingOf(const Lanes<F>& x) {
  using namespace lanes;
  const D m = stdMax(fabs(x.lo), fabs(x.hi));
  const M anything = ~isfinite(m) | x.nan;
  D u = splat(1.0 + tLooseness) * quantum<F>(m);
  const D mn = splat(traits(F).minNormal());
  const M reachesSubnormal = select(x.lo <= splat(0.0), x.hi >= -mn, x.lo < mn);
  u = select(reachesSubnormal, stdMax(u, stdMin(m, mn)), u);
  return Lanes<F>::exact(select(anything, splat(-kInf), -u), select(anything, splat(kInf), u),
                         select(anything, splatM(-1), splatM(0)));
}

}  // namespace BRDFGEN_LANES_NS
}  // namespace brdfgen::ref
