// The floating-point formats a shader may compute in, and exact rounding of doubles to
// them (every fp32 and fp16 value is a double, so rounding is exact arithmetic on the
// double's exponent).
#pragma once
#include <cfenv>
#include <cmath>
#include <limits>

namespace brdfgen::ref {

enum class Format { fp32, fp16 };

struct FormatTraits {
  int digits;         // significand bits, including the implicit one
  int minExponent;    // of the smallest normal, 2^minExponent
  double maxFinite;
  double minNormal() const { return std::ldexp(1.0, minExponent); }
  double minSubnormal() const { return std::ldexp(1.0, minExponent - digits + 1); }
};

constexpr FormatTraits traits(Format f) {
  return f == Format::fp32 ? FormatTraits{24, -126, 0x1.fffffep127}
                           : FormatTraits{11, -14, 65504.0};
}

// The spacing of format values at x (the ULP of x's binade; subnormal spacing below).
inline double quantum(double x, Format f) {
  const FormatTraits t = traits(f);
  const double ax = std::fabs(x);
  if (ax < t.minNormal()) return t.minSubnormal();
  int e = 0;
  std::frexp(ax, &e);  // ax = m 2^e, m in [0.5, 1)
  return std::ldexp(1.0, e - t.digits);
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// Largest format value <= x (overflow to -inf below -max).
inline double roundDown(double x, Format f) {
  if (std::isnan(x) || std::isinf(x)) return x;
  const double mx = traits(f).maxFinite;
  if (x > mx) return mx;
  if (x < -mx) return -kInf;
  const double q = quantum(x, f);
  return std::floor(x / q) * q;
}

// Smallest format value >= x (overflow to +inf above max).
inline double roundUp(double x, Format f) {
  if (std::isnan(x) || std::isinf(x)) return x;
  const double mx = traits(f).maxFinite;
  if (x > mx) return kInf;
  if (x < -mx) return -mx;
  const double q = quantum(x, f);
  return std::ceil(x / q) * q;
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

}  // namespace brdfgen::ref
