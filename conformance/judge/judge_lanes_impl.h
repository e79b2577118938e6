// The lanes judge's body (judge_lanes.h), compiled once per width: judge_lanes_avx2.cpp (four
// lanes, AVX2) and judge_lanes_avx512.cpp (eight, AVX-512) define BRDFGEN_LANES and
// BRDFGEN_LANES_TARGET and include this file first. Everything the model defines is compiled
// for that instruction set there: the target pragma below comes before the first inclusion of
// the model's headers, so the interval operations, the vocabulary's vector templates and
// Terms<Lanes<F>> (the term templates on the lanes) are all compiled for it, and the lanes live
// in its registers. The units' only entry points check nothing themselves: judge_lanes.cpp
// calls them where the CPU has the instructions. So that no such code can stand in for a
// baseline function elsewhere (an inline function emitted here and kept by the linker for
// every unit), these units must define no symbol another unit may define: CTest
// `LanesObjectIsSelfContained` lists their symbols and fails on any shared one
// (cmake/check_lanes_object.cmake). The units are compiled with -ffp-contract=off: GCC's AVX-512
// target brings FMA, and a contracted a * b + c would round once where the scalar code rounds twice.
#pragma once
#if !defined(BRDFGEN_LANES) || !defined(BRDFGEN_LANES_TARGET)
#error "define BRDFGEN_LANES and BRDFGEN_LANES_TARGET before including judge_lanes_impl.h"
#endif
#include "conformance/judge/judge_lanes.h"
#include "conformance/judge/test_hooks.h"

#include <immintrin.h>
#include <algorithm>
#include <array>
#include <bit>
#include <cfenv>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>

// (a #pragma's argument is not macro-expanded: _Pragma of the expanded string is)
#define BRDFGEN_PRAGMA_(x) _Pragma(#x)
#define BRDFGEN_PRAGMA(x) BRDFGEN_PRAGMA_(x)
#pragma GCC push_options
BRDFGEN_PRAGMA(GCC target(BRDFGEN_LANES_TARGET))
// (GCC defines no __AVX2__ for a pragma's target: CTest LanesObjectIsSelfContained checks that
// the units' code uses the target's registers)
#include "model/brdf_direct.h"
#include "model/lanes/blend.h"
#include "model/lanes/bracket.h"
#include "model/lanes/interval.h"
#include "model/lanes/real.h"
#include "model/lanes/simd.h"
#include "model/lanes/transcendental.h"
#include "model/lanes/vector.h"

namespace brdfgen::conformance::judge_lanes::BRDFGEN_LANES_NS {
namespace {

// The batch transposed: field j of every vector in one register (BrdfInput is 17 floats).
struct Transposed {
  ref::lanes::D t[vectors::kInputFloats];
};
Transposed transposed(const vectors::BrdfInput* in) {
  Transposed r;
  for (int k = 0; k < ref::lanes::N; ++k) {
    float f[vectors::kInputFloats];
    std::memcpy(f, &in[k], sizeof f);
    for (uint32_t j = 0; j < vectors::kInputFloats; ++j) r.t[j][k] = f[j];
  }
  return r;
}

// brdf_direct's inputs for the batch, each field made by of(lanes): Lanes<F>::of (rounded to the
// format as Interval<F>(double) rounds it) or RealLanes::of (the double model's, exact).
template <class L, class Of>
ref::Inputs<L> inputsOf(const vectors::BrdfInput* in, const Transposed& batch, bool workflowF0, Of of) {
  const auto& t = batch.t;
  // a field of in[0] names its row
  auto at = [&](const float& field) BRDFGEN_LAMBDA_INLINE { return L::of(t[&field - &in[0].n[0]]); };
  auto v3 = [&](const float(&field)[3])
                BRDFGEN_LAMBDA_INLINE { return ref::Vec3<L>(at(field[0]), at(field[1]), at(field[2])); };
  ref::Inputs<L> r;
  r.n = v3(in[0].n);
  r.v = v3(in[0].v);
  r.l = v3(in[0].l);
  r.albedo = v3(in[0].albedo);
  r.roughness = at(in[0].roughness);
  r.metalness = at(in[0].metalness);
  r.f0 = v3(in[0].f0);
  // as verdict.cpp's toInputs: the include derives f0 itself, in its precision (the model in double)
  if (workflowF0) r.f0 = mix(ref::Vec3<L>(L(0.04), L(0.04), L(0.04)), r.albedo, r.metalness);
  return r;
}

// verdict.cpp's fmaxOf on the lanes: b where a is NaN, else the larger (b where b > a)
BRDFGEN_INLINE ref::lanes::D fmaxOf(ref::lanes::D a, ref::lanes::D b) {
  using namespace ref::lanes;
  return select(isnan(a), b, select(b > a, b, a));
}

// relError and ulpError (verdict.cpp's judgeGiven, format.h's ulpDistance) of the device values d
// against the model's r, the same operations in the same order, on the lanes: the full judge's
// summary and the filter's certificate share them.
template <ref::Format F>
BRDFGEN_INLINE void errorFigures(const ref::lanes::D (&r)[3], const ref::lanes::D (&d)[3], ref::lanes::D& relError,
                                 ref::lanes::D& ulpError) {
  using namespace ref::lanes;
  const D zero = splat(0.0), inf = splat(ref::kInf);
  D mag = zero;
  for (int c = 0; c < 3; ++c) mag = fmaxOf(mag, fabs(r[c]));
  const D floor = splat(ref::traits(F).minNormal());
  relError = zero;
  ulpError = zero;
  for (int c = 0; c < 3; ++c) {
    relError = fmaxOf(relError, fabs(d[c] - r[c]) / fmaxOf(mag, floor));
    // ulpDistance(d, r): 0 where equal, inf where either is NaN or infinite, else |d - r| over
    // the quantum at std::max(|d|, |r|)
    const D ad = fabs(d[c]), ar = fabs(r[c]);
    const D far = fabs(d[c] - r[c]) / quantum<F>(select(ad < ar, ar, ad));
    const D ulps = select(d[c] == r[c], zero, select(isnan(d[c]) | isnan(r[c]) | isinf(d[c]) | isinf(r[c]), inf, far));
    ulpError = fmaxOf(ulpError, ulps);
  }
}

// judge_lanes.h's Summary: verdict.cpp's judgeGiven, marginOf, resolutionOf, inside and
// format.h's ulpDistance, the same operations in the same order, on the lanes.
template <ref::Format F>
void summarize(const ref::Vec3<ref::Lanes<F>>& iv, const ref::Vec3<ref::RealLanes>& m, const float* device,
               size_t stride, Summary* summary) {
  using namespace ref::lanes;
  constexpr int N = ref::lanes::N;
  const ref::Lanes<F>* ivs[3] = {&iv.x, &iv.y, &iv.z};
  const D r[3] = {m.x.v, m.y.v, m.z.v};
  D d[3];
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < N; ++k) d[c][k] = device[k * stride + c];
  const D zero = splat(0.0), inf = splat(ref::kInf), nanD = splat(std::numeric_limits<double>::quiet_NaN());
  M modelNonFinite = splatM(0), deviceNonFinite = splatM(0), unbounded = splatM(0), inside = splatM(-1);
  for (int c = 0; c < 3; ++c) {
    modelNonFinite |= ~isfinite(r[c]);
    deviceNonFinite |= ~isfinite(d[c]);
    unbounded |= (ivs[c]->lo == -inf) & (ivs[c]->hi == inf);
    // Interval::contains: NaN where the interval admits it, else lo <= x <= hi
    inside &= select(isnan(d[c]), ivs[c]->nan, (d[c] >= ivs[c]->lo) & (d[c] <= ivs[c]->hi));
  }
  D relError, ulpError;
  errorFigures<F>(r, d, relError, ulpError);
  // marginOf: the largest distance from the centre in half-widths over the channels with a
  // finite interval and value (NaN where none); and each channel's relative half-width, for
  // resolutionOf
  D margin = nanD, res[3];
  for (int c = 0; c < 3; ++c) {
    const ref::Lanes<F>& x = *ivs[c];
    const M finite = isfinite(x.lo) & isfinite(x.hi) & ~x.nan;
    const D w = splat(0.5) * (x.hi - x.lo), centre = splat(0.5) * (x.hi + x.lo);
    const D absCentre = fabs(centre);
    res[c] = select(~finite, inf, select(absCentre == zero, select(w == zero, zero, nanD), w / absCentre));
    const D dist = select(w > zero, fabs(d[c] - centre) / w, select(d[c] == centre, zero, inf));
    margin = select(finite & isfinite(d[c]), select(isnan(margin), dist, fmaxOf(margin, dist)), margin);
  }
  // resolutionOf: the relative half-width at the channel of the largest |model| (the first of
  // equals)
  D best = fabs(r[0]), resolution = res[0];
  for (int c = 1; c < 3; ++c) {
    const M larger = fabs(r[c]) > best;
    best = select(larger, fabs(r[c]), best);
    resolution = select(larger, res[c], resolution);
  }
  for (int k = 0; k < N; ++k)
    summary[k] = {relError[k],
                  ulpError[k],
                  resolution[k],
                  margin[k],
                  inside[k] != 0,
                  modelNonFinite[k] != 0,
                  deviceNonFinite[k] != 0,
                  unbounded[k] != 0};
}

}  // namespace

template <ref::Format F>
void intervals(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, bool terms,
               const ref::Spelling& spelling, bool workflowF0, std::array<ref::Interval<F>, 3>* out,
               std::array<double, 3>* model, const float* device, size_t stride, Summary* summary) {
  const Transposed batch = transposed(in);
  const auto inputs = inputsOf<ref::Lanes<F>>(
      in, batch, workflowF0, [](ref::lanes::D x) BRDFGEN_LAMBDA_INLINE { return ref::Lanes<F>::of(x); });
  const auto r = terms ? ref::brdf_terms(plan, key, inputs, spelling) : ref::brdf_direct(plan, key, inputs, spelling);
  for (int k = 0; k < ref::lanes::N; ++k) out[k] = {r.x.lane(k), r.y.lane(k), r.z.lane(k)};
  if (!model) return;
  // the double model, as verdict.cpp's judgeGiven evaluates it (the key's own spelling)
  const auto real = inputsOf<ref::RealLanes>(
      in, batch, workflowF0, [](ref::lanes::D x) BRDFGEN_LAMBDA_INLINE { return ref::RealLanes::of(x); });
  const auto m = terms ? ref::brdf_terms(plan, key, real) : ref::brdf_direct(plan, key, real);
  for (int k = 0; k < ref::lanes::N; ++k) model[k] = {m.x.v[k], m.y.v[k], m.z.v[k]};
  if (device && summary) summarize<F>(r, m, device, stride, summary);
}

// judge_lanes.h's blendHull: verdict.cpp's blendHullOf on the lanes, the same forms
// (model/blend_spellings.h's forEachBlendForm on Lanes<F>), hull and infinite ends.
template <ref::Format F>
void blendHull(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, const ref::Spelling& spelling,
               bool workflowF0, std::array<ref::Interval<F>, 3>* out) {
  const Transposed batch = transposed(in);
  const auto inputs = inputsOf<ref::Lanes<F>>(
      in, batch, workflowF0, [](ref::lanes::D x) BRDFGEN_LAMBDA_INLINE { return ref::Lanes<F>::of(x); });
  // (the forms visited one at a time, on the stack: see forEachBlendForm)
  ref::Vec3<ref::Lanes<F>> own, h;
  bool first = true;
  ref::forEachBlendForm(plan, key, inputs, spelling, [&](const ref::Vec3<ref::Lanes<F>>& form) {
    if (first) {
      own = h = form;
      first = false;
    } else {
      h = hull(h, form);
    }
  });
  for (int k = 0; k < ref::lanes::N; ++k) {
    out[k] = {h.x.lane(k), h.y.lane(k), h.z.lane(k)};
    const std::array<ref::Interval<F>, 3> o = {own.x.lane(k), own.y.lane(k), own.z.lane(k)};
    // where the key's form already reaches an infinity, the others may make NaN of it (inf - inf):
    // they add that NaN there and nothing else
    for (int c = 0; c < 3; ++c)
      if (std::isinf(o[c].lo) || std::isinf(o[c].hi)) {
        out[k][c] = o[c];
        out[k][c].nan = true;
      }
  }
}
template void blendHull<ref::Format::fp32>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*,
                                           const ref::Spelling&, bool, std::array<ref::Interval32, 3>*);
template void blendHull<ref::Format::fp16>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*,
                                           const ref::Spelling&, bool, std::array<ref::Interval16, 3>*);

// judge_lanes.h's certify: the brackets of brdf_direct (model/lanes/bracket.h), and per lane
// whether every channel's device value lies within its inner radius of the model's value.
// On four lanes the whole evaluation is inlined into brackets() (flatten): a Bracket is four
// registers, and passed between the out-of-line term functions it went through memory; inlined,
// the filter costs 18 % less there (docs/performance.md). On eight lanes the inlined function is
// slower (by 4 %: its size), so the term functions stay out of line.
#if BRDFGEN_LANES == 4
#define BRDFGEN_BRACKETS_INLINED [[gnu::flatten]]
#else
#define BRDFGEN_BRACKETS_INLINED
#endif
template <ref::Format F>
BRDFGEN_BRACKETS_INLINED void brackets(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in,
                                       bool workflowF0, ref::Vec3<ref::Bracket<F>>& out) {
  const Transposed batch = transposed(in);
  const auto inputs = inputsOf<ref::Bracket<F>>(
      in, batch, workflowF0, [](ref::lanes::D x) BRDFGEN_LAMBDA_INLINE { return ref::Bracket<F>::of(x); });
  out = ref::brdf_direct(plan, key, inputs);
}

template <ref::Format F>
void certify(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, bool workflowF0,
             const float* device, size_t stride, Certificate* out) {
  using namespace ref::lanes;
  constexpr int N = ref::lanes::N;
  ref::Vec3<ref::Bracket<F>> b;
  brackets<F>(plan, key, in, workflowF0, b);
  const ref::Bracket<F>* bs[3] = {&b.x, &b.y, &b.z};
  const D m[3] = {b.x.m, b.y.m, b.z.m};
  D d[3];
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < N; ++k) d[c][k] = device[k * stride + c];
  D relError, ulpError;
  errorFigures<F>(m, d, relError, ulpError);
  const D zero = splat(0.0);
  M inside = splatM(-1);
  D bound = zero;
  for (int c = 0; c < 3; ++c) {
    const ref::Bracket<F>& x = *bs[c];
    const D delta = fabs(d[c] - x.m);
    inside &= ~x.bad & isfinite(d[c]) & (delta <= x.r);
    // the interval [lo, hi] has lo in [m - R, m - r] and hi in [m + r, m + R]: the distance of d
    // from its centre in half-widths is at most (R - r + 2 |d - m|) / (R + r)
    const D sum = x.R + x.r;
    const D c0 = select(sum > zero, (x.R - x.r + splat(2.0) * delta) / select(sum > zero, sum, splat(1.0)), zero);
    bound = stdMax(bound, c0 * splat(1 + 0x1p-30) + splat(0x1p-40));
  }
  for (int k = 0; k < N; ++k)
    out[k] = {inside[k] != 0, bound[k], relError[k], ulpError[k], {m[0][k], m[1][k], m[2][k]}};
}

template <ref::Format F>
void bracketsForTest(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, bool workflowF0,
                     double innerScale, BracketForTest* out) {
  ref::tBracketInnerScale = innerScale;
  ref::Vec3<ref::Bracket<F>> b;
  brackets<F>(plan, key, in, workflowF0, b);
  ref::tBracketInnerScale = 1;
  const ref::Bracket<F>* bs[3] = {&b.x, &b.y, &b.z};
  for (int k = 0; k < ref::lanes::N; ++k)
    for (int c = 0; c < 3; ++c)
      out[k].m[c] = bs[c]->m[k], out[k].r[c] = bs[c]->r[k], out[k].R[c] = bs[c]->R[k],
      out[k].bad[c] = bs[c]->bad[k] != 0;
}
template void bracketsForTest<ref::Format::fp32>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*, bool,
                                                 double, BracketForTest*);
template void bracketsForTest<ref::Format::fp16>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*, bool,
                                                 double, BracketForTest*);
template void certify<ref::Format::fp32>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*, bool,
                                         const float*, size_t, Certificate*);
template void certify<ref::Format::fp16>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*, bool,
                                         const float*, size_t, Certificate*);

template <ref::Format F>
void bracketPowForTest(const ref::Interval<F>* x, const double* mx, double y, BracketForTest* out) {
  using namespace ref::lanes;
  D m, r, R;
  M bad;
  for (int k = 0; k < ref::lanes::N; ++k) {
    m[k] = mx[k];
    r[k] = std::min(mx[k] - x[k].lo, x[k].hi - mx[k]);
    R[k] = std::max(mx[k] - x[k].lo, x[k].hi - mx[k]);
    bad[k] = x[k].nan || !std::isfinite(x[k].lo) || !std::isfinite(x[k].hi) ? -1 : 0;
  }
  const ref::Bracket<F> p = pow(ref::Bracket<F>::exact(m, r, R, bad), y);
  for (int k = 0; k < ref::lanes::N; ++k) {
    out[k] = {};
    out[k].m[0] = p.m[k];
    out[k].r[0] = p.r[k];
    out[k].R[0] = p.R[k];
    out[k].bad[0] = p.bad[k] != 0;
  }
}
template void bracketPowForTest<ref::Format::fp32>(const ref::Interval<ref::Format::fp32>*, const double*, double,
                                                   BracketForTest*);
template void bracketPowForTest<ref::Format::fp16>(const ref::Interval<ref::Format::fp16>*, const double*, double,
                                                   BracketForTest*);

template <ref::Format F>
void summarizeForTest(const std::array<ref::Interval<F>, 3>* iv, const std::array<double, 3>* model,
                      const float* device, Summary* out) {
  ref::Vec3<ref::Lanes<F>> x;
  ref::Vec3<ref::RealLanes> m;
  for (int k = 0; k < ref::lanes::N; ++k) {
    x.x.set(k, iv[k][0]);
    x.y.set(k, iv[k][1]);
    x.z.set(k, iv[k][2]);
    m.x.v[k] = model[k][0];
    m.y.v[k] = model[k][1];
    m.z.v[k] = model[k][2];
  }
  summarize<F>(x, m, device, 3, out);
}
template void summarizeForTest<ref::Format::fp32>(const std::array<ref::Interval32, 3>*, const std::array<double, 3>*,
                                                  const float*, Summary*);
template void summarizeForTest<ref::Format::fp16>(const std::array<ref::Interval16, 3>*, const std::array<double, 3>*,
                                                  const float*, Summary*);

template <ref::Format F>
void operationForTest(TestOp op, const ref::Interval<F>* a, const ref::Interval<F>* b, ref::Interval<F>* out) {
  using L = ref::Lanes<F>;
  L x, y, r;
  for (int k = 0; k < ref::lanes::N; ++k) {
    x.set(k, a[k]);
    y.set(k, b[k]);
  }
  const ref::lanes::D xl = x.lo, yl = y.lo;
  ref::lanes::M slow = ref::lanes::splatM(0), sign = ref::lanes::splatM(0);
  switch (op) {
    case TestOp::add: r = x + y; break;
    case TestOp::sub: r = x - y; break;
    case TestOp::mul: r = x * y; break;
    case TestOp::div: r = x / y; break;
    case TestOp::neg: r = -x; break;
    case TestOp::max: r = max(x, y); break;
    case TestOp::min: r = min(x, y); break;
    case TestOp::saturate: r = saturate(x); break;
    case TestOp::abs: r = abs(x); break;
    case TestOp::rsqrt: r = rsqrt(x); break;
    case TestOp::sqrt: r = sqrt(x); break;
    case TestOp::exp2: r = exp2(x); break;
    case TestOp::exp: r = exp(x); break;
    case TestOp::log2: r = log2(x); break;
    case TestOp::log: r = log(x); break;
    case TestOp::pow: r = pow(x, y); break;
    case TestOp::mix: r = mix(x, y, x); break;
    case TestOp::hull: r = hull(x, y); break;
    case TestOp::dot: r = dot(ref::Vec3<L>(x, y, x), ref::Vec3<L>(y, y, x)); break;
    case TestOp::length: r = length(ref::Vec3<L>(x, y, x)); break;
    case TestOp::normalize: r = normalize(ref::Vec3<L>(x, y, x)).y; break;
    case TestOp::literal: r = L(a[0].lo); break;
    case TestOp::of: r = L::of(xl); break;
    case TestOp::sumError: sign = ref::lanes::sumError(xl, yl, xl + yl); break;
    case TestOp::quotientError: sign = ref::lanes::quotientError(xl, yl, xl / yl, slow); break;
    case TestOp::quotientErrorOutward: sign = ref::lanes::quotientErrorOutward(xl, yl, xl / yl, slow); break;
    case TestOp::sumOutward: r = L::exact(ref::lanes::sumDown(xl, yl), ref::lanes::sumUp(xl, yl), slow); break;
    case TestOp::realPow: {
      ref::lanes::D al, bl;
      for (int k = 0; k < ref::lanes::N; ++k) al[k] = a[k].lo, bl[k] = b[k].lo;
      const ref::RealLanes p = pow(ref::RealLanes::of(al), ref::RealLanes::of(bl));
      for (int k = 0; k < ref::lanes::N; ++k) out[k] = ref::Interval<F>::exact(p.v[k], p.v[k]);
      return;
    }
    case TestOp::productOutward:
      r = L::exact(ref::lanes::productDown(xl, yl), ref::lanes::productUp(xl, yl), slow);
      break;
  }
  if (op == TestOp::sumError || op == TestOp::quotientError || op == TestOp::quotientErrorOutward) {
    for (int k = 0; k < ref::lanes::N; ++k) out[k] = ref::Interval<F>::exact(double(sign[k]), slow[k] ? 1.0 : 0.0);
    return;
  }
  for (int k = 0; k < ref::lanes::N; ++k) out[k] = r.lane(k);
}

template void operationForTest<ref::Format::fp32>(TestOp, const ref::Interval32*, const ref::Interval32*,
                                                  ref::Interval32*);
template void operationForTest<ref::Format::fp16>(TestOp, const ref::Interval16*, const ref::Interval16*,
                                                  ref::Interval16*);

template void intervals<ref::Format::fp32>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*, bool,
                                           const ref::Spelling&, bool, std::array<ref::Interval32, 3>*,
                                           std::array<double, 3>*, const float*, size_t, Summary*);
template void intervals<ref::Format::fp16>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*, bool,
                                           const ref::Spelling&, bool, std::array<ref::Interval16, 3>*,
                                           std::array<double, 3>*, const float*, size_t, Summary*);

}  // namespace brdfgen::conformance::judge_lanes::BRDFGEN_LANES_NS
#undef BRDFGEN_BRACKETS_INLINED
#pragma GCC pop_options
