// The floating-point formats a shader may compute in, and exact rounding of doubles to
// them (every fp32 and fp16 value is a double, so rounding is exact arithmetic on the
// double's exponent).
#pragma once
#include <bit>
#include <cfenv>
#include <cmath>
#include <cstdint>
#include <limits>

namespace brdfgen::oracle {

enum class Format { fp32, fp16 };

struct FormatTraits {
  int digits;         // significand bits, including the implicit one
  int minExponent;    // of the smallest normal, 2^minExponent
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

// 2^k for the k of normal doubles, built from its exponent field.
inline double pow2(int k) { return std::bit_cast<double>(static_cast<uint64_t>(k + 1023) << 52); }

// log2 of the format's spacing at a finite ax >= 0: the ULP of ax's binade (subnormal
// spacing below the smallest normal). ax's double exponent field says its binade.
inline int quantumExponent(double ax, Format f) {
  const FormatTraits t = traits(f);
  if (ax < t.minNormal()) return t.minExponent - t.digits + 1;
  const int e = static_cast<int>(std::bit_cast<uint64_t>(ax) >> 52) - 1023;  // ax in [2^e, 2^(e+1))
  return e + 1 - t.digits;
}

// The spacing of format values at x (the ULP of x's binade; subnormal spacing below).
// This and the roundings below are the interval model's innermost operations, so they are
// exact arithmetic on the double's bits rather than frexp/ldexp/floor library calls.
inline double quantum(double x, Format f) {
  const double ax = std::fabs(x);
  if (!(ax <= std::numeric_limits<double>::max())) return kInf;  // inf, NaN: no spacing
  return pow2(quantumExponent(ax, f));
}

// floor and ceil of |y| < 2^62 through an integer conversion (no SSE4.1 round, no libm).
inline double floorSmall(double y) {
  const double t = static_cast<double>(static_cast<int64_t>(y));
  return t > y ? t - 1 : t;
}
inline double ceilSmall(double y) {
  const double t = static_cast<double>(static_cast<int64_t>(y));
  return t < y ? t + 1 : t;
}

// The doubles next to x, as std::nextafter(x, -inf) / (x, +inf), without the library call.
inline double nextDown(double x) {
  if (std::isnan(x) || x == -kInf) return x;
  if (x == 0) return -std::numeric_limits<double>::denorm_min();
  const uint64_t b = std::bit_cast<uint64_t>(x);
  return std::bit_cast<double>(x > 0 ? b - 1 : b + 1);
}
inline double nextUp(double x) { return -nextDown(-x); }

// Largest format value <= x (overflow to -inf below -max).
inline double roundDown(double x, Format f) {
  if (std::isnan(x) || std::isinf(x)) return x;
  const double mx = traits(f).maxFinite;
  if (x > mx) return mx;
  if (x < -mx) return -kInf;
  // x / 2^k is exact and below 2^25 in magnitude (x is within the format's range)
  const int k = quantumExponent(std::fabs(x), f);
  return floorSmall(x * pow2(-k)) * pow2(k);
}

// Smallest format value >= x (overflow to +inf above max).
inline double roundUp(double x, Format f) {
  if (std::isnan(x) || std::isinf(x)) return x;
  const double mx = traits(f).maxFinite;
  if (x > mx) return kInf;
  if (x < -mx) return -mx;
  const int k = quantumExponent(std::fabs(x), f);
  return ceilSmall(x * pow2(-k)) * pow2(k);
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
  return std::fabs(a - b) / quantum(std::fmax(std::fabs(a), std::fabs(b)), f);
}

}  // namespace brdfgen::oracle
