// The SIMD words the lanes form of the interval model is written in (model/lanes/): one double per
// vector of a batch in one register, BRDFGEN_LANES wide (four: AVX2; eight: AVX-512), masks and
// selects, and format.h's roundings and steps on the lanes. Only the lanes' units include
// model/lanes/, inside their target region (judge_lanes_impl.h).
#pragma once
#include <immintrin.h>

#include <cstdint>
#include <cstring>
#include <limits>

#include "model/format.h"

// Speed comes only where the lanes are in vector registers: judge_lanes_avx512.cpp (eight lanes)
// and judge_lanes_avx2.cpp (four) instantiate the BRDF on Lanes in units compiled for that
// instruction set (judge_lanes_impl.h), chosen at run time where the CPU has it; elsewhere the
// judge uses Interval<F> one vector at a time.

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
// interval_detail::shortSignificand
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
}  // namespace lanes

}  // namespace BRDFGEN_LANES_NS
}  // namespace brdfgen::ref
