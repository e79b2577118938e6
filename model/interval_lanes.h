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
//
// Speed comes only where the lanes are in vector registers: judge_lanes_avx512.cpp (eight lanes)
// and judge_lanes_avx2.cpp (four) instantiate the BRDF on Lanes in units compiled for that
// instruction set (conformance/judge/judge_lanes_impl.h), chosen at run time where the CPU has it;
// elsewhere the judge uses Interval<F> one vector at a time. The operations here are forced
// inline; the vocabulary's vector operations and the term functions are left to the compiler's
// inlining heuristics (some stay out of line: docs/performance.md). These operations assume
// the spec tier (looseness 0, interval.h's tLooseness): the caller checks it.
#pragma once
#include <immintrin.h>

#include <cstdint>
#include <cstring>

#include "model/interval.h"

// The width: BRDFGEN_LANES vectors at a time (4, the default: 256-bit registers; 8: 512-bit).
// Everything here lies in a namespace named for it (w4, w8), so that units compiled for
// different widths (and instruction sets) define no function of the same name.
#ifndef BRDFGEN_LANES
#define BRDFGEN_LANES 4
#endif
#define BRDFGEN_LANES_NAMESPACE_(n) w##n
#define BRDFGEN_LANES_NAMESPACE(n) BRDFGEN_LANES_NAMESPACE_(n)
#define BRDFGEN_LANES_NS BRDFGEN_LANES_NAMESPACE(BRDFGEN_LANES)

namespace brdfgen::ref {
inline namespace BRDFGEN_LANES_NS {

namespace lanes {
constexpr int N = BRDFGEN_LANES;
static_assert(N == 4 || N == 8, "BRDFGEN_LANES: 4 or 8");
using D = double __attribute__((vector_size(8 * N)));
using M = int64_t __attribute__((vector_size(8 * N)));  // a mask: -1 (true) or 0 per lane
using U = uint64_t __attribute__((vector_size(8 * N)));
using Fl = float __attribute__((vector_size(4 * N)));
using W = int32_t __attribute__((vector_size(4 * N)));

// (The AVX-512 intrinsics below are the zero-masking forms with every lane selected: GCC 12's
// unmasked ones pass an uninitialized operand and trip -Wuninitialized.)
// x in every lane of a vector of type V
template <class V, class T>
BRDFGEN_INLINE V splatOf(T x) {
  V r;
  for (int k = 0; k < N; ++k) r[k] = x;
  return r;
}
BRDFGEN_INLINE D splat(double x) { return splatOf<D>(x); }
BRDFGEN_INLINE M splatM(int64_t x) { return splatOf<M>(x); }
BRDFGEN_INLINE W splatW(int32_t x) { return splatOf<W>(x); }
BRDFGEN_INLINE M asM(D x) {
  M r;
  std::memcpy(&r, &x, sizeof r);
  return r;
}
BRDFGEN_INLINE D asD(M x) {
  D r;
  std::memcpy(&r, &x, sizeof r);
  return r;
}
// m ? a : b, lane by lane (m a mask). (The vector conditional, which compiles to one blend;
// the same choice written in bit operations compiled to an xor, a masked move and an xor.)
BRDFGEN_INLINE D select(M m, D a, D b) { return m ? a : b; }
BRDFGEN_INLINE M select(M m, M a, M b) { return m ? a : b; }
// any(m), all(m): the masks' sign bits, taken in one instruction (a loop over the lanes
// compiles to a horizontal reduction, some ten instructions at every operation's slow-path test)
BRDFGEN_INLINE unsigned signBits(M m) {
#if BRDFGEN_LANES == 8
  return _mm512_movepi64_mask((__m512i)m);
#else
  return static_cast<unsigned>(_mm256_movemask_pd((__m256d)m));
#endif
}
BRDFGEN_INLINE bool any(M m) { return signBits(m) != 0; }
BRDFGEN_INLINE bool all(M m) { return signBits(m) == (1u << N) - 1; }
BRDFGEN_INLINE D fabs(D x) { return asD(asM(x) & splatM(INT64_MAX)); }
BRDFGEN_INLINE M isnan(D x) { return x != x; }
BRDFGEN_INLINE M isinf(D x) { return fabs(x) == splat(kInf); }
BRDFGEN_INLINE M isfinite(D x) { return fabs(x) <= splat(std::numeric_limits<double>::max()); }
// std::min(a, b) and std::max(a, b) as the library defines them ((b < a) ? b : a and
// (a < b) ? b : a): which zero or which operand comes out matters for the bits.
BRDFGEN_INLINE D stdMin(D a, D b) { return select(b < a, b, a); }
BRDFGEN_INLINE D stdMax(D a, D b) { return select(a < b, b, a); }
// sign(x) as interval_detail::sign, in the lanes of an integer vector
BRDFGEN_INLINE M sign(D x) { return (M)(x > splat(0.0)) * -1 - (M)(x < splat(0.0)) * -1; }

// A double's bits stepped n places down (toward -inf: + n for a negative double's bits, - n
// otherwise), in unsigned arithmetic: both steps are computed in every lane, and the one not
// chosen may leave int64's range (-0's bits, INT64_MIN, minus one), which would overflow.
BRDFGEN_INLINE M stepDown(M b, uint64_t n) {
  const U u = (U)b;
  return select(b < splatM(0), (M)(u + n), (M)(u - n));
}

// nextDown (format.h) on the lanes.
BRDFGEN_INLINE D nextDown(D x) {
  const M b = asM(x);
  const D stepped = asD(stepDown(b, 1));
  const D r = select(x == splat(0.0), splat(-std::numeric_limits<double>::denorm_min()), stepped);
  return select(isnan(x) | (x == splat(-kInf)), x, r);
}
BRDFGEN_INLINE D nextUp(D x) { return -nextDown(-x); }

// 2^k for the k of normal doubles, from the exponent field.
BRDFGEN_INLINE D pow2(M k) { return asD((k + 1023) << 52); }

// quantumExponent and quantum (format.h).
template <Format F>
BRDFGEN_INLINE M quantumExponent(D ax) {
  constexpr FormatTraits t = traits(F);
  const M e = (M)((U)asM(ax) >> 52) - 1023;
  const M floorE = splatM(t.minExponent);
  return select(e < floorE, floorE, e) + (1 - t.digits);
}
template <Format F>
BRDFGEN_INLINE D quantum(D x) {
  const D ax = fabs(x);
  const M inRange = ax <= splat(std::numeric_limits<double>::max());
  return select(inRange, pow2(quantumExponent<F>(ax)), splat(kInf));
}

// roundFloat (format.h) on the lanes: the conversions round as the scalar ones do. On eight
// lanes AVX-512's conversion takes its rounding direction in the instruction: toward -inf
// (+inf) it gives the largest float <= x (smallest >= x), which is what the scalar's
// nearest-and-step computes, for every double x (infinities, overflow to the float range's
// edge or past it, subnormals, NaN); + 0.0 makes a -0 +0, as there.
#if BRDFGEN_LANES == 8
// x rounded down (up) to a float, as floats
BRDFGEN_INLINE __m256 directedFloats(D x, bool up) {
  return up ? _mm512_maskz_cvt_roundpd_ps(__mmask8(0xff), (__m512d)x, _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC)
            : _mm512_maskz_cvt_roundpd_ps(__mmask8(0xff), (__m512d)x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
}
#endif
#if BRDFGEN_LANES == 4
// x rounded down (up) to a float, as floats: the nearest conversion, stepped one float toward
// the direction where it went the other way (AVX2's conversion takes MXCSR's rounding only).
BRDFGEN_INLINE Fl directedFloats(D x, bool up) {
  const Fl f = __builtin_convertvector(x, Fl);
  const D d = __builtin_convertvector(f, D);
  const M wrong = up ? (d < x) : (d > x);
  W b;
  std::memcpy(&b, &f, sizeof b);
  const W negative = b < splatW(0);
  const W away = up ? ~negative : negative;
  // (in unsigned arithmetic: -0.0f's bits are INT32_MIN, and the step not chosen may overflow)
  using UW = uint32_t __attribute__((vector_size(4 * N)));
  const W stepped = (W)((UW)b + (UW)(away & splatW(1)) - (UW)(~away & splatW(1)));
  const W w = __builtin_convertvector(wrong, W);
  const W chosen = (w & stepped) | (~w & b);
  Fl g;
  std::memcpy(&g, &chosen, sizeof g);
  return g;
}
#endif
BRDFGEN_INLINE D roundFloat(D x, bool up) {
#if BRDFGEN_LANES == 8
  return (D)_mm512_maskz_cvtps_pd(__mmask8(0xff), directedFloats(x, up)) + 0.0;
#else
  return __builtin_convertvector(directedFloats(x, up), D) + 0.0;
#endif
}
// roundDown/roundUp (format.h) on the lanes.
template <Format F>
BRDFGEN_INLINE D roundDirected(D x, bool up) {
  if constexpr (F == Format::fp32) {
    return roundFloat(x, up);
#if BRDFGEN_LANES == 8
  } else if constexpr (F == Format::fp16) {
    // binary16 through the directed conversions: rounded down (up) to a float and then to a
    // half is x rounded down (up) to a half (halves are floats), IEEE's overflow to the
    // largest finite value or infinity included, as the scalar's; + 0.0 makes a -0 +0, as
    // there. A NaN comes out a quiet NaN of x's sign with x's top ten payload bits (the
    // scalar returns x itself): the same bits for the NaN of an invalid operation (x86's
    // default NaN, the only one the lanes make: of() turns NaN inputs into flags), and a
    // lane whose bound is NaN is recomputed by the scalar operation or not used (every
    // caller: the operations' slow-path tests, of()'s select, withinUlps' infinite ends),
    // so no select is spent on it
    // (the float taken as floats, not through roundFloat's doubles: its -0 becomes +0 below)
    const __m256 f = directedFloats(x, up);
    const __m128i h = up ? _mm256_maskz_cvtps_ph(__mmask8(0xff), f, _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC)
                         : _mm256_maskz_cvtps_ph(__mmask8(0xff), f, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    return (D)_mm512_maskz_cvtps_pd(__mmask8(0xff), _mm256_maskz_cvtph_ps(__mmask8(0xff), h)) + 0.0;
#else
  } else if constexpr (F == Format::fp16) {
    // the same on four lanes: the float rounded down (up) as roundFloat does it, then F16C's
    // conversion to half, which takes its direction in the instruction (the four-lane unit is
    // compiled for AVX2 and F16C, and runs only where the CPU has both); the NaN as above
    const __m128 f = (__m128)directedFloats(x, up);
    const __m128i h = up ? _mm_cvtps_ph(f, _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC)
                         : _mm_cvtps_ph(f, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    return (D)_mm256_cvtps_pd(_mm_cvtph_ps(h)) + 0.0;
#endif
  } else {
    static_assert(F == Format::fp32 || F == Format::fp16, "roundDirected: a format of format.h");
  }
}
template <Format F>
BRDFGEN_INLINE D roundDown(D x) {
  return roundDirected<F>(x, false);
}
template <Format F>
BRDFGEN_INLINE D roundUp(D x) {
  return roundDirected<F>(x, true);
}

// interval_detail::sumError: the sign of (a + b) - s, 0 where s is not finite.
BRDFGEN_INLINE M sumError(D a, D b, D s) {
  const D bb = s - a;
  return select(isfinite(s), sign((a - (s - bb)) + (b - bb)), splatM(0));
}
// std::sqrt on every lane: the vector square root (AVX's vsqrtpd, AVX-512's on eight) is
// IEEE's correctly rounded one, as the scalar sqrtsd behind std::sqrt. (Only the lanes'
// units include this header, inside their target region: judge_lanes_impl.h.)
BRDFGEN_INLINE D sqrtByLane(D t) {
#if BRDFGEN_LANES == 8
  return (D)_mm512_maskz_sqrt_pd(__mmask8(0xff), (__m512d)t);
#else
  return (D)_mm256_sqrt_pd((__m256d)t);
#endif
}
// shortSignificand (interval.h)
BRDFGEN_INLINE M shortSignificand(D x) { return (asM(x) & splatM((int64_t{1} << 27) - 1)) == 0; }

#if BRDFGEN_LANES == 8
// AVX-512's embedded rounding: a sum or product rounded toward -inf or +inf by the instruction
// itself (EVEX's rounding field; MXCSR is not touched). A double rounded down (up) and then
// rounded down (up) to the format is the exact result rounded down (up) to the format: the
// format's values are doubles. So the rounded-down sum stands for the scalar's (sum, error
// sign) pair: roundedSigned's nextDown where the error is negative is that sum. Exactly where
// the scalar's error is exact: the callers send the lanes outside withinExact to the scalar
// operation (format values never get there). (Quotients take their error sign from the fma
// remainder: quotientErrorOutward.)
#define BRDFGEN_LANES_DIRECTED 1
#define BRDFGEN_DIRECTED_(op, dir) \
  (D) _mm512_maskz_##op##_round_pd(__mmask8(0xff), (__m512d)a, (__m512d)b, dir | _MM_FROUND_NO_EXC)
BRDFGEN_INLINE D addDown(D a, D b) { return BRDFGEN_DIRECTED_(add, _MM_FROUND_TO_NEG_INF); }
BRDFGEN_INLINE D addUp(D a, D b) { return BRDFGEN_DIRECTED_(add, _MM_FROUND_TO_POS_INF); }
BRDFGEN_INLINE D mulDown(D a, D b) { return BRDFGEN_DIRECTED_(mul, _MM_FROUND_TO_NEG_INF); }
BRDFGEN_INLINE D mulUp(D a, D b) { return BRDFGEN_DIRECTED_(mul, _MM_FROUND_TO_POS_INF); }
#undef BRDFGEN_DIRECTED_
// |x| in [2^-900, 2^900] (remainderSign's own range): a result there has an exact recovered
// error in the scalar (TwoSum, the fma's product error, the remainder's sign), and its
// directed roundings are finite where the nearest one is.
BRDFGEN_INLINE M withinExact(D x) {
  const D ax = fabs(x);
  return (ax >= splat(0x1p-900)) & (ax <= splat(0x1p900));
}
#endif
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
    r.flushable();
    return r;
  }
  // roundedSigned's result from bounds already rounded outward in double (lo down, hi up).
  BRDFGEN_INLINE static Lanes rounded(lanes::D down, lanes::D up, lanes::M maybeNan) {
    Lanes r;
    r.nan = maybeNan;
    r.lo = lanes::roundDown<F>(down);
    r.hi = lanes::roundUp<F>(up);
    r.flushable();
    return r;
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
    r.lo = lowerWithin(a, aErr < 0, k, far);
    r.hi = upperWithin(b, bErr > 0, k, far);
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
// quotientError (interval.h) through remainderSign's split where it applies; `slow` marks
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
  // operator/ (interval.h): a divisor that may be 0 takes the scalar path; otherwise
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

// ---- exact functions (interval.h's, lane by lane) ---------------------------------------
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

// ---- transcendental functions ----------------------------------------------------------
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
// sqrt(x) (interval.h) from x's inverse square root is = inversesqrtSpec(x)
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

// The transcendentals: expSpec and logSpec (interval.h) on the lanes, around the library's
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

// interval_detail::expSpec (looseness 0)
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

// interval_detail::logSpec (looseness 0); f(0.5) and f(2), where the allowance changes, are
// taken once per call.
template <Format F, class Fn>
BRDFGEN_INLINE Lanes<F> logSpec(const Lanes<F>& x, Memo& atLo, Memo& atHi, Fn f, double scale) {
  constexpr Allowance p = precision(Op::log, F);
  const D inf = splat(kInf), zero = splat(0.0), from = splat(p.absoluteFrom), to = splat(p.absoluteTo);
  const D absErr = splat(p.absolute() * scale);
  M far = splatM(0);
  auto inside = [&](D t) BRDFGEN_LAMBDA_INLINE { return (t >= from) & (t <= to); };
  // nextDownTimes(ft, 2) is nextDown twice, wherever ft lies
  // (the ULP allowance's far nudges matter only where it applies, outside [from, to])
  auto lowerOf = [&](D t, D ft) BRDFGEN_LAMBDA_INLINE {
    const D near = roundUp<F>(nextDown(nextDown(ft)) - absErr);
    M ulpFar = splatM(0);
    const D ulp = withinUlpsAt<F>(ft, p.ulps, ulpFar).lo;
    far |= ulpFar & ~inside(t);
    return select(inside(t), near, ulp);
  };
  auto upperOf = [&](D t, D ft) BRDFGEN_LAMBDA_INLINE {
    const D near = roundDown<F>(nextUp(nextUp(ft)) + absErr);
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
// (pow(x, 2) for n.v and then n.l, or the same x in every vector) gives the same result.
namespace lanes {
struct LastCall {
  double lo[N], hi[N], rlo[N], rhi[N];
  int64_t nan[N], rnan[N];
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
  if (last.valid && all((asM(loaded<D>(last.lo)) == asM(x.lo)) & (asM(loaded<D>(last.hi)) == asM(x.hi)) &
                        (loaded<M>(last.nan) == x.nan)))
    return Lanes<F>::exact(loaded<D>(last.rlo), loaded<D>(last.rhi), loaded<M>(last.rnan));
  const Lanes<F> r = compute();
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

// ---- alternatives (interval.h) ----------------------------------------------------------
template <Format F>
BRDFGEN_INLINE Lanes<F> hull(const Lanes<F>& a, const Lanes<F>& b) {
  return Lanes<F>::exact(lanes::stdMin(a.lo, b.lo), lanes::stdMax(a.hi, b.hi), a.nan | b.nan);
}
template <Format F>
BRDFGEN_INLINE Vec3<Lanes<F>> hull(const Vec3<Lanes<F>>& a, const Vec3<Lanes<F>>& b) {
  return {hull(a.x, b.x), hull(a.y, b.y), hull(a.z, b.z)};
}
template <Format F>
BRDFGEN_INLINE Lanes<F> mix(const Lanes<F>& a, const Lanes<F>& b, const Lanes<F>& t) {
  return hull(a * (1.0 - t) + b * t, a + (b - a) * t);
}
// (x / length(x) = x / sqrt(dot(x, x)) and x * rsqrt(dot(x, x)) share dot(x, x) and its
// inversesqrtSpec, each computed once: the operations are deterministic, so the bits are those
// of computing them twice)
template <Format F>
BRDFGEN_INLINE Vec3<Lanes<F>> normalize(const Vec3<Lanes<F>>& x) {
  const Lanes<F> d = dot(x, x), is = inversesqrtSpec(d);
  return hull(x / sqrtFrom(d, is), x * is);
}

// dot (interval.h): the same corners, sums, flush allowances and rounding, in the same order.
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
  const D err = (splat(3.0 * u) * mag + flush + pair + splat(5.0 * traits(F).minSubnormal())) * splat(1.0 + 0.0);
  // a NaN sum takes the scalar path (unbounded)
  const D a0 = lo - err, b0 = hi + err;
  const M slow = lanes::isnan(lo) | lanes::isnan(hi) | lanes::isnan(a0) | lanes::isnan(b0);
  Lanes<F> r = Lanes<F>::roundedSigned(a0, splatM(-1), b0, splatM(1), nan);
  scalarIn(
      slow, r, [](const Vec3<Interval<F>>& x, const Vec3<Interval<F>>& y) { return dot(x, y); }, a, b);
  return r;
}

// ---- the double model on the lanes -------------------------------------------------------
// RealLanes: the model's double, one per vector of the batch, with math.h's double vocabulary:
// + - * / and sqrt are IEEE's correctly rounded operations, so the vector instructions give the
// scalar ones' bits (the lanes' units are compiled with -ffp-contract=off: nothing is fused); math.h's
// std::clamp, std::min and std::max are selects written as the library defines them; the
// library's functions (fmax, fmin, pow, exp, exp2, log, log2) are called lane by lane.
// judgeBatch takes the model's value from here; test_interval_lanes.cpp compares it with the
// double model's, bit for bit.
struct RealLanes {
  lanes::D v{};

  RealLanes() = default;
  BRDFGEN_INLINE RealLanes(double x) : v(lanes::splat(x)) {}  // NOLINT: implicit, as a literal
  BRDFGEN_INLINE static RealLanes of(lanes::D x) {
    RealLanes r;
    r.v = x;
    return r;
  }
};
BRDFGEN_INLINE RealLanes operator-(const RealLanes& a) { return RealLanes::of(-a.v); }
#define BRDFGEN_REAL_LANES_OPERATOR(op)                                                                                \
  BRDFGEN_INLINE RealLanes operator op(const RealLanes& a, const RealLanes& b) { return RealLanes::of(a.v op b.v); }   \
  BRDFGEN_INLINE RealLanes operator op(const RealLanes& a, double b) { return RealLanes::of(a.v op lanes::splat(b)); } \
  BRDFGEN_INLINE RealLanes operator op(double a, const RealLanes& b) { return RealLanes::of(lanes::splat(a) op b.v); }
BRDFGEN_REAL_LANES_OPERATOR(+)
BRDFGEN_REAL_LANES_OPERATOR(-)
BRDFGEN_REAL_LANES_OPERATOR(*)
BRDFGEN_REAL_LANES_OPERATOR(/)
#undef BRDFGEN_REAL_LANES_OPERATOR
namespace lanes {
template <class Fn>
BRDFGEN_INLINE RealLanes eachLane(const RealLanes& a, const RealLanes& b, Fn f) {
  RealLanes r;
  for (int k = 0; k < N; ++k) r.v[k] = f(a.v[k], b.v[k]);
  return r;
}
template <class Fn>
BRDFGEN_INLINE RealLanes eachLane(const RealLanes& a, Fn f) {
  RealLanes r;
  for (int k = 0; k < N; ++k) r.v[k] = f(a.v[k]);
  return r;
}
}  // namespace lanes
// std::clamp(x, 0.0, 1.0) = (x < 0) ? 0 : (1 < x) ? 1 : x
BRDFGEN_INLINE RealLanes saturate(const RealLanes& x) {
  using namespace lanes;
  return RealLanes::of(select(x.v < splat(0.0), splat(0.0), select(splat(1.0) < x.v, splat(1.0), x.v)));
}
// std::min(std::max(x, lo), hi)
BRDFGEN_INLINE RealLanes clamp(const RealLanes& x, const RealLanes& lo, const RealLanes& hi) {
  return RealLanes::of(lanes::stdMin(lanes::stdMax(x.v, lo.v), hi.v));
}
BRDFGEN_INLINE RealLanes max(const RealLanes& a, const RealLanes& b) {
  return lanes::eachLane(a, b, [](double x, double y) BRDFGEN_LAMBDA_INLINE { return std::fmax(x, y); });
}
BRDFGEN_INLINE RealLanes min(const RealLanes& a, const RealLanes& b) {
  return lanes::eachLane(a, b, [](double x, double y) BRDFGEN_LAMBDA_INLINE { return std::fmin(x, y); });
}
BRDFGEN_INLINE RealLanes mix(const RealLanes& a, const RealLanes& b, const RealLanes& t) {
  return a * (1.0 - t) + b * t;
}
BRDFGEN_INLINE RealLanes abs(const RealLanes& x) { return RealLanes::of(lanes::fabs(x.v)); }
BRDFGEN_INLINE RealLanes sqrt(const RealLanes& x) { return RealLanes::of(lanes::sqrtByLane(x.v)); }
BRDFGEN_INLINE RealLanes rsqrt(const RealLanes& x) { return 1.0 / sqrt(x); }
// (the last call's operands, bit for bit, and result, as the intervals' transcendentals keep
// theirs: the same operands again, G_SchlickGGX's pow(r + 1, 2) for n.l after n.v, give the same
// result)
BRDFGEN_INLINE RealLanes pow(const RealLanes& a, const RealLanes& b) {
  using namespace lanes;
  static thread_local M lastA, lastB;
  static thread_local D lastR;
  static thread_local bool valid;
  if (valid && all((asM(a.v) == lastA) & (asM(b.v) == lastB))) return RealLanes::of(lastR);
  const RealLanes r = eachLane(a, b, [](double x, double y) BRDFGEN_LAMBDA_INLINE { return std::pow(x, y); });
  lastA = asM(a.v);
  lastB = asM(b.v);
  lastR = r.v;
  valid = true;
  return r;
}
#define BRDFGEN_REAL_LANES_LIBRARY(fn)                                                    \
  BRDFGEN_INLINE RealLanes fn(const RealLanes& x) {                                       \
    return lanes::eachLane(x, [](double t) BRDFGEN_LAMBDA_INLINE { return std::fn(t); }); \
  }
BRDFGEN_REAL_LANES_LIBRARY(exp)
BRDFGEN_REAL_LANES_LIBRARY(exp2)
BRDFGEN_REAL_LANES_LIBRARY(log)
BRDFGEN_REAL_LANES_LIBRARY(log2)
#undef BRDFGEN_REAL_LANES_LIBRARY
// dot (math.h): a.x b.x + a.y b.y + a.z b.z, left to right
BRDFGEN_INLINE RealLanes dot(const Vec3<RealLanes>& a, const Vec3<RealLanes>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

}  // namespace BRDFGEN_LANES_NS
}  // namespace brdfgen::ref
