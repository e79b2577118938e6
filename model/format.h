// The floating-point formats a shader may compute in, and exact rounding of doubles to
// them (every fp32 and fp16 value is a double, so rounding is exact arithmetic on the
// double's exponent).
#pragma once
#include <algorithm>
#include <bit>
#include <cfenv>
#include <cmath>
#include <cstdint>
#include <limits>

namespace brdfgen::ref {

enum class Format { fp32, fp16 };

struct FormatTraits {
  int digits;       // significand bits, including the implicit one
  int minExponent;  // of the smallest normal, 2^minExponent
  double maxFinite;
  double minNormalValue, minSubnormalValue;  // 2^minExponent, 2^(minExponent - digits + 1)
  constexpr double minNormal() const { return minNormalValue; }
  constexpr double minSubnormal() const { return minSubnormalValue; }
};

constexpr FormatTraits traits(Format f) {
  return f == Format::fp32 ? FormatTraits{24, -126, 0x1.fffffep127, 0x1p-126, 0x1p-149}
                           : FormatTraits{11, -14, 65504.0, 0x1p-14, 0x1p-24};
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// The interval model's innermost operations: forced inline (a call per rounding cost more
// than the rounding) and branch-free on the common path.
#define BRDFGEN_INLINE [[gnu::always_inline]] inline
// The same for a lambda inside such a function: a lambda's call operator is otherwise an inline
// function of its own, which the compiler may emit out of line (conformance/judge/judge_lanes.cpp
// compiles the model for AVX2 and must emit no code another unit may share).
#define BRDFGEN_LAMBDA_INLINE __attribute__((always_inline))

// 2^k for the k of normal doubles, built from its exponent field.
BRDFGEN_INLINE double pow2(int k) { return std::bit_cast<double>(static_cast<uint64_t>(k + 1023) << 52); }

// log2 of the format's spacing at a finite ax >= 0: the ULP of ax's binade (subnormal
// spacing below the smallest normal). ax's double exponent field says its binade.
BRDFGEN_INLINE int quantumExponent(double ax, Format f) {
  const FormatTraits t = traits(f);
  const int e = static_cast<int>(std::bit_cast<uint64_t>(ax) >> 52) - 1023;  // ax in [2^e, 2^(e+1))
  // below the smallest normal (double subnormals and zero included, e < minExponent) the
  // spacing is the subnormal one
  return std::max(e, t.minExponent) + 1 - t.digits;
}

// The spacing of format values at x (the ULP of x's binade; subnormal spacing below).
// This and the roundings below are exact arithmetic on the double's bits rather than
// frexp/ldexp/floor library calls.
BRDFGEN_INLINE double quantum(double x, Format f) {
  const double ax = std::fabs(x);
  if (!(ax <= std::numeric_limits<double>::max())) [[unlikely]]
    return kInf;  // inf, NaN: no spacing
  return pow2(quantumExponent(ax, f));
}

// floor and ceil of |y| < 2^62 through an integer conversion (no SSE4.1 round, no libm).
BRDFGEN_INLINE double floorSmall(double y) {
  const double t = static_cast<double>(static_cast<int64_t>(y));
  return t > y ? t - 1 : t;
}
BRDFGEN_INLINE double ceilSmall(double y) {
  const double t = static_cast<double>(static_cast<int64_t>(y));
  return t < y ? t + 1 : t;
}

// The doubles next to x, as std::nextafter(x, -inf) / (x, +inf), without the library call:
// one step of the bit pattern (toward larger magnitude for a negative x), with the three
// exceptions selected rather than branched to.
BRDFGEN_INLINE double nextDown(double x) {
  const uint64_t b = std::bit_cast<uint64_t>(x);
  const double stepped = std::bit_cast<double>(static_cast<int64_t>(b) < 0 ? b + 1 : b - 1);
  const double r = x == 0 ? -std::numeric_limits<double>::denorm_min() : stepped;
  return (x != x || x == -kInf) ? x : r;
}
BRDFGEN_INLINE double nextUp(double x) { return -nextDown(-x); }

namespace format_detail {
// fp32: the host's double -> float conversion gives one of x's two float neighbours (the
// nearest, in the model's round-to-nearest; a neighbour in any mode); where it is on the
// wrong side of x, the float next to it toward x is the other one. Overflow: FLT_MAX or inf
// come out of the conversion and step to the right one the same way. The +0.0 makes the
// zero positive, as the arithmetic forms below return it.
BRDFGEN_INLINE double roundFloat(double x, bool up) {
  const float f = static_cast<float>(x);
  const double d = f;
  const bool wrong = up ? d < x : d > x;
  const uint32_t b = std::bit_cast<uint32_t>(f);
  // away from zero is +1 in the bits: toward +inf for a positive f, toward -inf for a negative one
  const bool away = std::signbit(f) != up;
  const uint32_t stepped = away ? b + 1 : b - 1;
  return static_cast<double>(std::bit_cast<float>(wrong ? stepped : b)) + 0.0;
}
// Any format: x / 2^k is exact and below 2^digits in magnitude (x within the format's range),
// so its floor or ceil times 2^k is the format value.
BRDFGEN_INLINE double roundScaled(double x, bool up, Format f) {
  const int k = quantumExponent(std::fabs(x), f);
  const double y = x * pow2(-k);
  return (up ? ceilSmall(y) : floorSmall(y)) * pow2(k);
}
}  // namespace format_detail

// Largest format value <= x (overflow to -inf below -max).
BRDFGEN_INLINE double roundDown(double x, Format f) {
  if (f == Format::fp32) return format_detail::roundFloat(x, false);
  const double mx = traits(f).maxFinite;
  if (!(std::fabs(x) <= mx)) [[unlikely]] {
    if (std::isnan(x) || std::isinf(x)) return x;
    return x > mx ? mx : -kInf;
  }
  return format_detail::roundScaled(x, false, f);
}

// Smallest format value >= x (overflow to +inf above max).
BRDFGEN_INLINE double roundUp(double x, Format f) {
  if (f == Format::fp32) return format_detail::roundFloat(x, true);
  const double mx = traits(f).maxFinite;
  if (!(std::fabs(x) <= mx)) [[unlikely]] {
    if (std::isnan(x) || std::isinf(x)) return x;
    return x > mx ? kInf : -mx;
  }
  return format_detail::roundScaled(x, true, f);
}

// Round to nearest, ties to even: what the host does when it stores an input. Exact
// arithmetic on the double, so it holds whatever the host's rounding mode is (a float
// cast would follow fesetround).
inline double roundNearest(double x, Format f) {
  if (f == Format::fp32 && std::fegetround() == FE_TONEAREST) return static_cast<double>(static_cast<float>(x));
  if (std::isnan(x) || std::isinf(x)) return x;
  const double lo = roundDown(x, f), hi = roundUp(x, f);
  if (std::isinf(hi) && !std::isinf(lo)) {
    // overflow threshold: max + half a quantum rounds to infinity
    return x >= traits(f).maxFinite + quantum(traits(f).maxFinite, f) / 2 ? kInf : lo;
  }
  if (std::isinf(lo) && !std::isinf(hi))
    return x <= -traits(f).maxFinite - quantum(traits(f).maxFinite, f) / 2 ? -kInf : hi;
  if (lo == hi) return lo;
  const double dl = x - lo, dh = hi - x;
  if (dl < dh) return lo;
  if (dh < dl) return hi;
  const double q = quantum(lo == 0 ? hi : lo, f);
  return std::fmod(std::fabs(lo / q), 2.0) == 0.0 ? lo : hi;
}

// Distance between a and b in units of the format's spacing at the larger magnitude.
inline double ulpDistance(double a, double b, Format f) {
  if (a == b) return 0;
  if (std::isnan(a) || std::isnan(b) || std::isinf(a) || std::isinf(b)) return kInf;
  // (both finite: std::max is fmax here, without its library call)
  return std::fabs(a - b) / quantum(std::max(std::fabs(a), std::fabs(b)), f);
}

}  // namespace brdfgen::ref
