// The tolerance model (model/interval.h, format.h) against the host's own
// IEEE arithmetic: every result a conforming device may produce must lie in the interval
// (tested with the host's float operations in all four rounding modes), and values just
// past what the Vulkan precision table allows must not. Each bug fixed in the model has a
// test here that fails on the unfixed model (named in its comment).
#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "conformance/judge/verdict.h"
#include "conformance/vectors/vectors.h"
#include "model/brdf_direct.h"
#include "model/format.h"
#include "model/interval.h"
#include "model/presets.h"
#include "model/terms.h"

namespace brdfgen::ref {
namespace {

// format.h rounds on the double's bits; the textbook forms (frexp / ldexp / floor / ceil /
// nextafter) are the specification it must match, over every binade both formats reach,
// the subnormal ranges, zeros, and both signs.
TEST(FormatRounding, BitArithmeticMatchesTheLibmDefinitions) {
  for (Format f : {Format::fp32, Format::fp16}) {
    const FormatTraits t = traits(f);
    auto textbookQuantum = [&](double x) {
      const double ax = std::fabs(x);
      if (ax < t.minNormal()) return t.minSubnormal();
      int e = 0;
      std::frexp(ax, &e);
      return std::ldexp(1.0, e - t.digits);
    };
    size_t checked = 0;
    for (uint64_t i = 0; i < 200000; ++i) {
      const double u = vectors::uniform01(7, i, 0), sign = vectors::uniform01(7, i, 1) < 0.5 ? -1 : 1;
      // log-uniform over [2^-160, 2^130): below fp32's subnormals to beyond its max
      const double x = sign * std::exp2(-160 + 290 * u);
      SCOPED_TRACE(x);
      ASSERT_EQ(quantum(x, f), textbookQuantum(x));
      ASSERT_EQ(nextDown(x), std::nextafter(x, -kInf));
      ASSERT_EQ(nextUp(x), std::nextafter(x, kInf));
      if (std::fabs(x) > t.maxFinite) continue;
      const double q = textbookQuantum(x);
      ASSERT_EQ(roundDown(x, f), std::floor(x / q) * q);
      ASSERT_EQ(roundUp(x, f), std::ceil(x / q) * q);
      ++checked;
    }
    EXPECT_GT(checked, 100000u);
    for (double z : {0.0, -0.0}) {
      EXPECT_EQ(roundDown(z, f), 0.0);
      EXPECT_EQ(roundUp(z, f), 0.0);
      EXPECT_EQ(nextDown(z), -std::numeric_limits<double>::denorm_min());
      EXPECT_EQ(nextUp(z), std::numeric_limits<double>::denorm_min());
    }
    EXPECT_EQ(nextDown(kInf), std::numeric_limits<double>::max());
    EXPECT_EQ(nextUp(-kInf), -std::numeric_limits<double>::max());
  }
}

constexpr double kFltMax = std::numeric_limits<float>::max();
constexpr double kFltMinNormal = 0x1p-126;

// Restores round-to-nearest however a test leaves: the model itself computes in double
// and relies on round-to-nearest (TwoSum, fma error terms).
struct RoundingMode {
  explicit RoundingMode(int mode) { std::fesetround(mode); }
  ~RoundingMode() { std::fesetround(FE_TONEAREST); }
};
constexpr int kModes[] = {FE_TONEAREST, FE_TOWARDZERO, FE_UPWARD, FE_DOWNWARD};

// The host's float arithmetic under the current rounding mode: volatile operands keep it
// from constant folding, the volatile result from being moved past fesetround.
float fadd(float a, float b) {
  volatile float x = a, y = b;
  volatile float r = x + y;
  return r;
}
float fsub(float a, float b) {
  volatile float x = a, y = b;
  volatile float r = x - y;
  return r;
}
float fmul(float a, float b) {
  volatile float x = a, y = b;
  volatile float r = x * y;
  return r;
}
float fdiv(float a, float b) {
  volatile float x = a, y = b;
  volatile float r = x / y;
  return r;
}

// Deterministic float operands: random sign, exponent in [-60, 60] (no over/underflow
// in + - * /), random significand, plus a share of hand-picked awkward values.
float operand(uint64_t i, uint64_t stream) {
  static const float special[] = {0.0f, 1.0f,           -1.0f,          0.1f,     1e30f,    1e-30f,
                                  3.0f, 0x1.fffffep-1f, 0x1.000002p+0f, 0x1p-24f, 0x1p+24f, 7.0f};
  const uint64_t h = vectors::hash64(7, i, stream);
  if (h % 8 == 0) return special[(h >> 8) % std::size(special)];
  const int e = static_cast<int>((h >> 8) % 121) - 60;
  const double m = 1.0 + static_cast<double>((h >> 16) & 0x7fffff) * 0x1p-23;
  return static_cast<float>(((h >> 40) & 1 ? -1.0 : 1.0) * std::ldexp(m, e));
}

template <class Op>
void expectEveryModeInside(const char* name, Op op, Interval32 (*model)(const Interval32&, const Interval32&)) {
  int checked = 0;
  for (uint64_t i = 0; i < 20000; ++i) {
    const float a = operand(i, 0), b = operand(i, 1);
    if (std::string(name) == "/" && b == 0.0f) continue;
    const Interval32 iv = model(Interval32(a), Interval32(b));
    for (int mode : kModes) {
      float r;
      {
        RoundingMode m(mode);
        r = op(a, b);
      }
      ASSERT_TRUE(iv.contains(r)) << std::hexfloat << a << " " << name << " " << b << " = " << r << " (mode " << mode
                                  << ") outside [" << iv.lo << ", " << iv.hi << "]";
      ++checked;
    }
  }
  EXPECT_GT(checked, 70000);
}

Interval32 add(const Interval32& a, const Interval32& b) { return a + b; }
Interval32 sub(const Interval32& a, const Interval32& b) { return a - b; }
Interval32 mul(const Interval32& a, const Interval32& b) { return a * b; }
Interval32 div(const Interval32& a, const Interval32& b) { return a / b; }

// ---- format.h: rounding to fp16 -------------------------------------------------------------

TEST(Fp16Rounding, KnownValues) {
  constexpr Format h = Format::fp16;
  EXPECT_EQ(traits(h).maxFinite, 65504.0);
  EXPECT_EQ(traits(h).minNormal(), 0x1p-14);
  EXPECT_EQ(traits(h).minSubnormal(), 0x1p-24);
  EXPECT_EQ(quantum(1.0, h), 0x1p-10);
  EXPECT_EQ(quantum(65504.0, h), 32.0);
  EXPECT_EQ(quantum(0x1p-20, h), 0x1p-24);
  // the top: 65504 is max; 65520 is the tie between 65504 (odd) and 65536 (even, overflows)
  EXPECT_EQ(roundNearest(65504.0, h), 65504.0);
  EXPECT_EQ(roundNearest(65519.99, h), 65504.0);
  EXPECT_EQ(roundNearest(65520.0, h), kInf);
  EXPECT_EQ(roundNearest(-65520.0, h), -kInf);
  EXPECT_EQ(roundDown(65520.0, h), 65504.0);
  EXPECT_EQ(roundUp(65520.0, h), kInf);
  EXPECT_EQ(roundDown(1e6, h), 65504.0);
  EXPECT_EQ(roundUp(-1e6, h), -65504.0);
  EXPECT_EQ(roundDown(-1e6, h), -kInf);
  // the bottom: 2^-24 is the smallest subnormal, 2^-14 the smallest normal
  EXPECT_EQ(roundNearest(0x1p-24, h), 0x1p-24);
  EXPECT_EQ(roundNearest(0x1p-25, h), 0.0);  // tie: 0 is even
  EXPECT_EQ(roundNearest(0x1p-25 + 0x1p-40, h), 0x1p-24);
  EXPECT_EQ(roundNearest(3 * 0x1p-25, h), 0x1p-23);  // tie: 2 * 2^-24 is even
  EXPECT_EQ(roundNearest(-3 * 0x1p-25, h), -0x1p-23);
  EXPECT_EQ(roundDown(1.5 * 0x1p-24, h), 0x1p-24);
  EXPECT_EQ(roundUp(1.5 * 0x1p-24, h), 0x1p-23);
  EXPECT_EQ(roundNearest(0x1p-14, h), 0x1p-14);
  EXPECT_EQ(roundNearest(0x1p-14 - 0x1p-25, h), 0x1p-14);  // tie between 0x3ff * 2^-24 (odd) and 2^-14
  EXPECT_EQ(roundDown(0x1p-14 - 0x1p-30, h), 0x1p-14 - 0x1p-24);
  // ties to even in the normal range
  EXPECT_EQ(roundNearest(1.0 + 0x1p-11, h), 1.0);
  EXPECT_EQ(roundNearest(1.0 + 3 * 0x1p-11, h), 1.0 + 0x1p-9);
  EXPECT_EQ(roundNearest(2049.0, h), 2048.0);
  EXPECT_EQ(roundNearest(2051.0, h), 2052.0);
  EXPECT_EQ(roundNearest(-2049.0, h), -2048.0);
  EXPECT_EQ(roundNearest(1.0 - 0x1p-12, h), 1.0);  // tie at the binade edge: 1 is even
  EXPECT_EQ(roundNearest(1.0 - 3 * 0x1p-13, h), 1.0 - 0x1p-11);
  // non-finite passes through
  EXPECT_EQ(roundNearest(kInf, h), kInf);
  EXPECT_TRUE(std::isnan(roundNearest(std::nan(""), h)));
}

#if defined(__FLT16_MAX__)
// Every fp16 value and every midpoint between neighbours, against the compiler's
// _Float16 conversion (IEEE round to nearest even).
TEST(Fp16Rounding, MatchesFloat16Everywhere) {
  constexpr Format h = Format::fp16;
  for (uint32_t bits = 0; bits < 0x7c00; ++bits) {
    _Float16 f;
    const uint16_t b = static_cast<uint16_t>(bits);
    std::memcpy(&f, &b, 2);
    const double v = static_cast<double>(f);
    ASSERT_EQ(roundNearest(v, h), v);
    ASSERT_EQ(roundDown(v, h), v);
    ASSERT_EQ(roundUp(v, h), v);
    ASSERT_EQ(roundNearest(-v, h), -v);
    const double next = bits + 1 < 0x7c00 ? v + quantum(v, h) : 65536.0;
    const double mid = (v + next) / 2;  // exact in double
    ASSERT_EQ(roundNearest(mid, h), static_cast<double>(static_cast<_Float16>(mid))) << std::hexfloat << mid;
    ASSERT_EQ(roundDown(mid, h), v) << std::hexfloat << mid;
    ASSERT_EQ(roundUp(mid, h), bits + 1 < 0x7c00 ? next : kInf) << std::hexfloat << mid;
    const double above = std::nextafter(mid, kInf), below = std::nextafter(mid, -kInf);
    ASSERT_EQ(roundNearest(above, h), static_cast<double>(static_cast<_Float16>(above)));
    ASSERT_EQ(roundNearest(below, h), static_cast<double>(static_cast<_Float16>(below)));
  }
}
#endif

// Bug fixed: roundNearest(x, fp32) was a float cast, which follows the host's rounding
// mode (fesetround): under round-toward-zero it returned 1.0 here.
TEST(Fp32Rounding, RoundNearestIgnoresTheHostRoundingMode) {
  const double x = 1.0 + 0x1p-24 + 0x1p-40;  // just above the tie: nearest is 1 + 2^-23
  for (int mode : kModes) {
    double r;
    {
      RoundingMode m(mode);
      volatile double vx = x;
      r = roundNearest(vx, Format::fp32);
    }
    EXPECT_EQ(r, 1.0 + 0x1p-23) << "rounding mode " << mode;
  }
  EXPECT_EQ(roundNearest(1.0 + 0x1p-24, Format::fp32), 1.0);  // the tie, to even
  EXPECT_EQ(roundNearest(0x1.ffffffp127, Format::fp32), kInf);
  EXPECT_EQ(roundNearest(0x1.fffffefp127, Format::fp32), kFltMax);
}

// ---- correctly rounded operations -------------------------------------------------------------

TEST(CorrectlyRounded, AddSubMulInEveryRoundingModeLieInTheInterval) {
  expectEveryModeInside("+", fadd, add);
  expectEveryModeInside("-", fsub, sub);
  expectEveryModeInside("*", fmul, mul);
}

// The exact result's two format neighbours are the results rounded down and up (the
// host computes them with FE_DOWNWARD / FE_UPWARD); one float past either is rejected.
// Bug fixed: a sum that is inexact in double (operands 2^60 apart) was nudged one double
// ULP outward before rounding, so the float below the lower neighbour was admitted.
TEST(CorrectlyRounded, OneUlpBeyondTheNeighboursIsRejected) {
  int checked = 0;
  for (uint64_t i = 0; i < 20000; ++i) {
    const float a = operand(i, 2), b = operand(i, 3);
    for (int op = 0; op < 3; ++op) {
      float down, up;
      {
        RoundingMode m(FE_DOWNWARD);
        down = op == 0 ? fadd(a, b) : op == 1 ? fsub(a, b) : fmul(a, b);
      }
      {
        RoundingMode m(FE_UPWARD);
        up = op == 0 ? fadd(a, b) : op == 1 ? fsub(a, b) : fmul(a, b);
      }
      const Interval32 iv = op == 0   ? Interval32(a) + Interval32(b)
                            : op == 1 ? Interval32(a) - Interval32(b)
                                      : Interval32(a) * Interval32(b);
      const float below = std::nextafter(down, -INFINITY), above = std::nextafter(up, INFINITY);
      ASSERT_TRUE(iv.contains(down) && iv.contains(up));
      // overflow admits FLT_MAX and inf together; skip it
      if (std::fabs(down) >= kFltMax || std::fabs(up) >= kFltMax) continue;
      // flush-to-zero legitimately admits 0 next to subnormal results; skip those
      if (std::fabs(below) < kFltMinNormal || std::fabs(above) < kFltMinNormal) continue;
      ASSERT_FALSE(iv.contains(below)) << std::hexfloat << a << " op" << op << " " << b << ": admits " << below
                                       << ", below the lower neighbour " << down;
      ASSERT_FALSE(iv.contains(above)) << std::hexfloat << a << " op" << op << " " << b << ": admits " << above
                                       << ", above the upper neighbour " << up;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50000);
  // the case that used to fail, by name: 1e30 + 1e-30 is 1e30f rounded down, next up
  const Interval32 s = Interval32(1e30f) + Interval32(1e-30f);
  EXPECT_TRUE(s.contains(1e30f));
  EXPECT_TRUE(s.contains(std::nextafter(1e30f, INFINITY)));
  EXPECT_FALSE(s.contains(std::nextafter(1e30f, 0.0f)));
}

TEST(CorrectlyRounded, ExactResultsAreSinglePoints) {
  const Interval32 p = Interval32(3.0) * Interval32(0.5);
  EXPECT_EQ(p.lo, 1.5);
  EXPECT_EQ(p.hi, 1.5);
  const Interval32 s = Interval32(1.0) + Interval32(0x1p-23);
  EXPECT_EQ(s.lo, 1.0 + 0x1p-23);
  EXPECT_EQ(s.hi, 1.0 + 0x1p-23);
}

// ---- division: 2.5 ULP ---------------------------------------------------------------------

TEST(Division, EveryRoundingModeLiesInTheInterval) { expectEveryModeInside("/", fdiv, div); }

// Floats within 2.5 ULPs (of the exact quotient's binade) are admitted, farther ones not.
// Bug fixed: the bound was widened from the quotient already rounded outward, so floats
// up to 3 ULPs away (e.g. 0x1.555550p-2 for 1/3, 2.67 ULPs) were admitted.
TEST(Division, TwoAndAHalfUlpsOfTheExactQuotient) {
  int admitted = 0, rejected = 0;
  for (uint64_t i = 0; i < 5000; ++i) {
    const float x = operand(i, 4), y = operand(i, 5);
    if (y == 0.0f || x == 0.0f) continue;
    const long double q = static_cast<long double>(x) / y;  // 64-bit significand: exact enough
    if (std::fabs(q) > kFltMax || std::fabs(q) < kFltMinNormal) continue;
    const Interval32 iv = Interval32(x) / Interval32(y);
    const long double u = quantum(static_cast<double>(q), Format::fp32);
    float f = static_cast<float>(q);
    for (int k = 0; k < 6; ++k) f = std::nextafter(f, -INFINITY);
    for (int k = 0; k < 13; ++k, f = std::nextafter(f, INFINITY)) {
      const long double d = std::fabs(static_cast<long double>(f) - q) / u;
      if (d <= 2.49L) {
        ASSERT_TRUE(iv.contains(f)) << std::hexfloat << x << " / " << y << ": rejects " << f << " at "
                                    << static_cast<double>(d) << " ULP";
        ++admitted;
      } else if (d >= 2.51L) {
        ASSERT_FALSE(iv.contains(f)) << std::hexfloat << x << " / " << y << ": admits " << f << " at "
                                     << static_cast<double>(d) << " ULP";
        ++rejected;
      }
    }
  }
  EXPECT_GT(admitted, 10000);
  EXPECT_GT(rejected, 10000);
  const Interval32 third = Interval32(1.0) / Interval32(3.0);
  EXPECT_TRUE(third.contains(0x1.555552p-2f));   // 2.33 ULP below 1/3
  EXPECT_FALSE(third.contains(0x1.555550p-2f));  // 2.67 ULP below
  EXPECT_TRUE(third.contains(0x1.55555ap-2f));   // 2.33 ULP above
  EXPECT_FALSE(third.contains(0x1.55555cp-2f));  // 2.67 ULP above
}

TEST(Division, OutsideTheDivisorRangeAndByZero) {
  // |y| outside [2^-126, 2^126] (fp32), [2^-14, 2^14] (fp16): the spec bounds nothing
  EXPECT_TRUE((Interval32(1.0) / Interval32(0x1p127)).anything());
  EXPECT_FALSE((Interval32(1.0) / Interval32(0x1p126)).anything());
  EXPECT_TRUE((Interval16(1.0) / Interval16(0x1p15)).anything());
  EXPECT_FALSE((Interval16(1.0) / Interval16(0x1p14)).anything());
  // a divisor that may be (or flush to) zero
  const Interval32 pos = Interval32(1.0) / Interval32::exact(0.0, 1.0);
  EXPECT_EQ(pos.lo, 0.0);
  EXPECT_EQ(pos.hi, kInf);
  EXPECT_FALSE(pos.nan);
  EXPECT_TRUE((Interval32(1.0) / Interval32(0x1p-140)).contains(kInf));  // subnormal divisor, flushed
  // 0/0 may be NaN; x/0 for x != 0 is an infinity. Bug fixed: 1/0 was flagged NaN.
  EXPECT_TRUE((Interval32(0.0) / Interval32(0.0)).nan);
  EXPECT_FALSE((Interval32(1.0) / Interval32(0.0)).nan);
  EXPECT_TRUE((Interval32(1.0) / Interval32(0.0)).contains(kInf));
}

// ---- flush to zero ------------------------------------------------------------------------

TEST(FlushToZero, SubnormalsMayBeFlushedOrKept) {
  const Interval32 in(0x1p-149);
  EXPECT_TRUE(in.contains(0.0));
  EXPECT_TRUE(in.contains(0x1p-149));
  const Interval32 p = Interval32(0x1p-70) * Interval32(0x1p-70);  // 2^-140, subnormal
  EXPECT_TRUE(p.contains(0.0));
  EXPECT_TRUE(p.contains(0x1p-140));
  EXPECT_FALSE(p.contains(0x1p-139));
  const Interval32 d = Interval32(0x1.8p-126) - Interval32(0x1p-126);  // 2^-127
  EXPECT_TRUE(d.contains(0.0));
  EXPECT_TRUE(d.contains(0x1p-127));
  // a flushed operand: 2^-140 + 1 may be exactly 1
  EXPECT_TRUE((Interval32(0x1p-140) + Interval32(1.0)).contains(1.0));
  // normal results never admit zero
  EXPECT_FALSE((Interval32(1.0) * Interval32(1.0)).contains(0.0));
  EXPECT_FALSE((Interval32(0x1p-63) * Interval32(0x1p-63)).contains(0.0));  // 2^-126, normal
  const Interval16 h = Interval16(0x1p-8) * Interval16(0x1p-8);             // 2^-16, fp16 subnormal
  EXPECT_TRUE(h.contains(0.0));
  EXPECT_TRUE(h.contains(0x1p-16));
}

// ---- infinities ---------------------------------------------------------------------------

TEST(Infinities, FollowIeee) {
  const Interval32 inf(kInf);
  EXPECT_TRUE((inf + Interval32(1.0)).contains(kInf));
  EXPECT_EQ((inf + Interval32(1.0)).lo, kInf);
  EXPECT_TRUE((inf - inf).nan);
  EXPECT_TRUE((inf * Interval32(0.0)).nan);
  const Interval32 zi = Interval32::exact(0.0, 1.0) * inf;  // 0 * inf or x * inf
  EXPECT_TRUE(zi.nan);
  EXPECT_TRUE(zi.contains(kInf));
  EXPECT_EQ(max(inf, Interval32(1.0)).lo, kInf);
  // overflow: either neighbour of the exact result, FLT_MAX (toward zero) or inf (nearest)
  const Interval32 big = Interval32(1e30f) * Interval32(1e30f);
  EXPECT_TRUE(big.contains(kInf));
  EXPECT_TRUE(big.contains(kFltMax));
  EXPECT_FALSE(big.contains(1e38));
  // Bug fixed: inf / 2 was nudged off infinity and admitted FLT_MAX; IEEE says inf exactly.
  EXPECT_EQ((inf / Interval32(2.0)).lo, kInf);
  // Bug fixed: inversesqrt(0) = +inf exactly (was [FLT_MAX-ish, inf]).
  EXPECT_EQ(rsqrt(Interval32(0.0)).lo, kInf);
  EXPECT_EQ(rsqrt(Interval32(kInf)).lo, 0.0);
  EXPECT_LE(rsqrt(Interval32(kInf)).hi, 2 * 0x1p-149);  // 2 ULP of 0
}

TEST(Dot, NanAndFlushToZeroWhereTheyCanHappen) {
  // Bug fixed: a component interval containing 0 (not at a corner) times inf was not NaN.
  const Vec3<Interval32> a(Interval32::exact(-1.0, 1.0), Interval32(0.0), Interval32(0.0));
  const Vec3<Interval32> b(Interval32(kInf), Interval32(1.0), Interval32(1.0));
  EXPECT_TRUE(dot(a, b).nan);
  // Bug fixed: every dot was widened by 3 smallest normals for flush-to-zero, 1.8e-4 in
  // fp16, so n.v = 1e-4 admitted 0 and the lecture's 4 max(n.v, n.l) became unbounded at
  // every grazing vector in fp16. Only products (and partial sums) that reach the
  // subnormal range may be flushed.
  const Interval16 z(0.0), one(1.0), g(roundNearest(1e-4, Format::fp16));
  const Interval16 nv = dot(Vec3<Interval16>(z, z, one), Vec3<Interval16>(one, z, g));
  EXPECT_FALSE(nv.contains(0.0)) << nv.lo;
  EXPECT_TRUE(nv.contains(g.lo));
  const Interval16 tiny(0x1p-8);
  EXPECT_TRUE(dot(Vec3<Interval16>(tiny, z, z), Vec3<Interval16>(tiny, z, z)).contains(0.0));  // 2^-16: flushable
  const Interval16 cancel = dot(Vec3<Interval16>(one, one, z), Vec3<Interval16>(Interval16(0.5), Interval16(-0.5), z));
  EXPECT_TRUE(cancel.contains(0.0));
  const Vec3<Interval32> u(Interval32(0.6), Interval32(0.8), Interval32(0.0));
  const Interval32 d = dot(u, u);
  EXPECT_TRUE(d.contains(static_cast<double>(fadd(fmul(0.6f, 0.6f), fmul(0.8f, 0.8f)))));
  EXPECT_FALSE(d.nan);
}

// ---- transcendentals against the host's float libm -----------------------------------------------

// glibc's float functions are within 1 ULP; the spec allows 3 + 2|x| (exp2, exp), 3 ULP or
// 2^-21 absolute (log2, log), 2 ULP (inversesqrt), and pow inherits exp2(y log2 x).
TEST(Transcendentals, ContainTheHostFloatFunctions) {
  for (uint64_t i = 0; i < 20000; ++i) {
    const double u = vectors::uniform01(3, i, 0), w = vectors::uniform01(3, i, 1);
    const float x = static_cast<float>(-40.0 + 80.0 * u);                                    // exp2 / exp argument
    const float p = static_cast<float>(std::ldexp(1.0 + u, static_cast<int>(w * 60) - 30));  // positive
    const float y = static_cast<float>(0.25 + 8.0 * w);                                      // pow exponent
    const float q = static_cast<float>(0.25 + 3.75 * u);                                     // pow base
    ASSERT_TRUE(exp2(Interval32(x)).contains(std::exp2(x))) << std::hexfloat << x;
    ASSERT_TRUE(exp(Interval32(x * 0.5f)).contains(std::exp(x * 0.5f))) << std::hexfloat << x;
    ASSERT_TRUE(log2(Interval32(p)).contains(std::log2(p))) << std::hexfloat << p;
    ASSERT_TRUE(log(Interval32(p)).contains(std::log(p))) << std::hexfloat << p;
    ASSERT_TRUE(rsqrt(Interval32(p)).contains(1.0f / std::sqrt(p))) << std::hexfloat << p;
    ASSERT_TRUE(sqrt(Interval32(p)).contains(std::sqrt(p))) << std::hexfloat << p;
    ASSERT_TRUE(pow(Interval32(q), Interval32(y)).contains(std::pow(q, y))) << std::hexfloat << q << " " << y;
    // the same in fp16, on fp16 inputs (the host has no fp16 libm: the float result rounded)
    const double hx = roundNearest(x * 0.25, Format::fp16), hp = roundNearest(q, Format::fp16);
    ASSERT_TRUE(exp2(Interval16(hx)).contains(roundNearest(std::exp2(hx), Format::fp16))) << hx;
    ASSERT_TRUE(log2(Interval16(hp)).contains(roundNearest(std::log2(hp), Format::fp16))) << hp;
  }
}

TEST(Transcendentals, BoundsAreAsWideAsTheSpecNoWider) {
  // exp2(10) = 1024 exactly: 3 + 20 = 23 ULP of 1024 (2^-13) either side
  const Interval32 e = exp2(Interval32(10.0));
  EXPECT_TRUE(e.contains(1024.0 + 23 * 0x1p-13));
  EXPECT_FALSE(e.contains(1024.0 + 24 * 0x1p-13));
  // below 1024 floats are 2^-14 apart, but the ULP is the exact value's: 23 * 2^-13
  EXPECT_TRUE(e.contains(1024.0 - 23 * 0x1p-13));
  EXPECT_FALSE(e.contains(1024.0 - 24 * 0x1p-13));
  // log2(4) = 2: 3 ULP (2^-22) outside [0.5, 2]
  const Interval32 l = log2(Interval32(4.0));
  EXPECT_TRUE(l.contains(2.0 + 3 * 0x1p-22));
  EXPECT_FALSE(l.contains(2.0 + 4 * 0x1p-22));
  // log2(1) = 0: absolute 2^-21 inside
  const Interval32 one = log2(Interval32(1.0));
  EXPECT_TRUE(one.contains(0x1p-21 * 0.999));
  EXPECT_FALSE(one.contains(0x1p-20));
  // inversesqrt(4) = 0.5: 2 ULP of 0.5 (2^-24)
  const Interval32 r = rsqrt(Interval32(4.0));
  EXPECT_TRUE(r.contains(0.5 + 2 * 0x1p-24));
  EXPECT_FALSE(r.contains(0.5 + 3 * 0x1p-24));
}

// Bug fixed: exp2 took one ULP allowance from max |x| for both bounds, so exp2 of an
// interval reaching -inf was [0, inf]: pow(0, 5) = exp2(5 log2 0) admitted anything >= 0,
// and Schlick's F at v.h = 1 (l = v) was never checked. exp2(-inf) = 0 and log2(0) = -inf
// exactly (IEEE), and each bound takes the allowance at its own x.
TEST(Transcendentals, InfiniteArgumentsAndPowOfZero) {
  EXPECT_EQ(exp2(Interval32(-kInf)).lo, 0.0);
  EXPECT_EQ(exp2(Interval32(-kInf)).hi, 0.0);
  EXPECT_EQ(exp2(Interval32(kInf)).lo, kInf);
  EXPECT_EQ(log2(Interval32(0.0)).hi, -kInf);
  EXPECT_EQ(log2(Interval32(kInf)).lo, kInf);
  EXPECT_TRUE(log2(Interval32::exact(-1.0, 1.0)).nan);
  for (auto p : {pow(Interval32(0.0), 5.0)}) {
    EXPECT_EQ(p.lo, 0.0);
    EXPECT_EQ(p.hi, 0.0);
  }
  const Interval16 p16 = pow(Interval16(0.0), 5.0);
  EXPECT_EQ(p16.hi, 0.0);
  // an exponent interval reaching -inf holds finite x down to -FLT_MAX: (3 + 2 FLT_MAX) 2^-149
  const Interval32 tail = exp2(Interval32::exact(-kInf, -100.0));
  EXPECT_LT(tail.hi, 1e-6);
  EXPECT_TRUE(tail.contains(std::exp2(-100.0)));
  // a small exponent keeps a small allowance at the other end
  const Interval32 mixed = exp2(Interval32::exact(-1.0, 1.0));
  EXPECT_TRUE(mixed.contains(0.5) && mixed.contains(2.0));
  EXPECT_LT(mixed.hi, 2.0 + 6 * 0x1p-22);
}

// Bug fixed: the absolute bound (2^-7 in fp16) applies at x in [0.5, 2], but an interval
// starting just below 0.5 only used the 3-ULP bound of its end, so it excluded results
// the spec allows for x = 0.5 itself (and likewise above 2).
TEST(Transcendentals, LogBoundsAcrossTheAbsoluteErrorRange) {
  const Interval16 atHalf = log2(Interval16(0.5)), atTwo = log2(Interval16(2.0));
  const Interval16 across = log2(Interval16::exact(0.5 - 0x1p-12, 0.75));
  EXPECT_TRUE(across.contains(atHalf.lo)) << across.lo << " vs " << atHalf.lo;
  const Interval16 above = log2(Interval16::exact(1.5, 2.0 + 0x1p-9));
  EXPECT_TRUE(above.contains(atTwo.hi)) << above.hi << " vs " << atTwo.hi;
  const Interval32 across32 = log2(Interval32::exact(0.5 - 0x1p-25, 0.75));
  EXPECT_TRUE(across32.contains(log2(Interval32(0.5)).lo));
  EXPECT_TRUE(atHalf.contains(-1.0 - 0x1p-7 + 0x1p-12));
  EXPECT_FALSE(atHalf.contains(-1.0 - 0x1p-6));
}

TEST(Looseness, TheWarnTierIsWiderThanTheSpec) {
  const Interval32 strict = Interval32(1.0) / Interval32(3.0);
  Interval32 loose;
  {
    LoosenessScope scope(conformance::kWarnLooseness);
    loose = Interval32(1.0) / Interval32(3.0);
  }
  EXPECT_LT(loose.lo, strict.lo);
  EXPECT_GT(loose.hi, strict.hi);
  EXPECT_FALSE(strict.contains(0x1.55554ep-2f));
  EXPECT_TRUE(loose.contains(0x1.55554ep-2f));  // 3.67 ULP: inside 2.5 * (1 + 3) + 3
  EXPECT_EQ(tLooseness, 0.0);                   // the scope restored it
}

// ---- the lecture's 0/0 ------------------------------------------------------------------------

// n.v = n.l = 0: G = 0 and the lecture's 4 max(n.v, n.l) = 0, so spec = 0/0. The model
// (double) is NaN: a finding about the model. The interval admits NaN (and anything),
// so no device result is a failure there.
TEST(LectureZeroOverZero, ModelIsNanAndTheIntervalAdmitsNan) {
  const VariantKey key = presetKey("lecture");
  const TermPlan plan = planFor(key);
  vectors::BrdfInput in{};
  const float n[3] = {0, 0, 1}, v[3] = {1, 0, 0}, l[3] = {0, 1, 0};
  for (int c = 0; c < 3; ++c) {
    in.n[c] = n[c];
    in.v[c] = v[c];
    in.l[c] = l[c];
    in.albedo[c] = 0.5f;
    in.f0[c] = 0.04f;
  }
  in.roughness = 0.5f;
  in.metalness = 0.0f;
  const auto model = conformance::referenceValue(plan, key, in);
  for (double m : model) EXPECT_TRUE(std::isnan(m));
  for (auto format : {Format::fp32, Format::fp16}) {
    const float nanDevice[3] = {NAN, NAN, NAN}, zero[3] = {0, 0, 0};
    const auto j = conformance::judge(plan, key, format, in, nanDevice);
    EXPECT_TRUE(j.modelNonFinite);
    EXPECT_TRUE(j.unbounded);
    EXPECT_TRUE(j.deviceNonFinite);
    EXPECT_EQ(j.verdict, conformance::Verdict::pass);
    EXPECT_EQ(conformance::judge(plan, key, format, in, zero).verdict, conformance::Verdict::pass);
  }
  // the interval itself
  Inputs<Interval32> iv;
  iv.n = {Interval32(0.0), Interval32(0.0), Interval32(1.0)};
  iv.v = {Interval32(1.0), Interval32(0.0), Interval32(0.0)};
  iv.l = {Interval32(0.0), Interval32(1.0), Interval32(0.0)};
  iv.albedo = {Interval32(0.5), Interval32(0.5), Interval32(0.5)};
  iv.f0 = {Interval32(0.04), Interval32(0.04), Interval32(0.04)};
  iv.roughness = Interval32(0.5);
  iv.metalness = Interval32(0.0);
  const auto out = brdf_direct(plan, key, iv);
  EXPECT_TRUE(out.x.nan);
  EXPECT_TRUE(out.x.contains(NAN));
}

// A device NaN where the interval does not admit NaN is a failure; so is a value outside.
TEST(Verdicts, DeviceNanWhereNotAdmittedFails) {
  const VariantKey key = presetKey("lecture");
  const TermPlan plan = planFor(key);
  vectors::BrdfInput in = vectors::findCategory("random").make(1, 0);
  const auto model = conformance::referenceValue(plan, key, in);
  const float good[3] = {static_cast<float>(model[0]), static_cast<float>(model[1]), static_cast<float>(model[2])};
  EXPECT_EQ(conformance::judge(plan, key, Format::fp32, in, good).verdict, conformance::Verdict::pass);
  const float nanDevice[3] = {good[0], NAN, good[2]};
  const auto j = conformance::judge(plan, key, Format::fp32, in, nanDevice);
  EXPECT_EQ(j.verdict, conformance::Verdict::fail);
  EXPECT_TRUE(j.deviceNonFinite);
  EXPECT_FALSE(j.modelNonFinite);
  const float off[3] = {good[0] * 1.01f, good[1], good[2]};
  EXPECT_EQ(conformance::judge(plan, key, Format::fp32, in, off).verdict, conformance::Verdict::fail);
}

}  // namespace
}  // namespace brdfgen::ref
