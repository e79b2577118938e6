// The random and workflow categories a block of vectors at a time, into the caller's buffer: the
// same vectors as makeRandom / makeWorkflow, bit for bit (the seed contract), without libm's sin and
// cos on the common path. Why the bits are the same is written at fillBlockLanes' guard.
#include "conformance/vectors/random_batch.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "conformance/vectors/sampling.h"

namespace brdfgen::vectors {
namespace {

constexpr size_t kBlock = 32;
// makeRandom's 2.0 * M_PI * u is (2.0 * M_PI) * u: this constant times u
constexpr double kTwoPi = 2.0 * M_PI;
// makeRandom reads streams 0..17 of each index
constexpr int kStreams = 18;

// hash64 with its seed and stream words hoisted: z = seedWord ^ indexWord ^ streamWord, then the
// splitmix64 finalizer, as vectors.cpp computes it.
[[gnu::always_inline]] inline uint64_t finalize(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// pi / 2 in three parts (Cody and Waite): the first two with their low bits zero, so k * part is
// exact for k <= 4, and x - k * kHalfPi1 is exact near k pi / 2 (Sterbenz).
constexpr double kHalfPi1 = 0x1.921fb54400000p+0;
constexpr double kHalfPi2 = 0x1.0b4611a800000p-34;
constexpr double kHalfPi3 = -0x1.d9cceba3f91f2p-66;
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
// adding and subtracting 1.5 * 2^52 rounds a double below 2^51 to the nearest integer
constexpr double kRoundInteger = 0x1.8p52;

// std::fmax(0.0, y) as the sampling helpers take it, without libm's call: y = 1 - z * z with |z| <= 1
// is never NaN nor -0 (x - x is +0 when rounding to nearest), where the two could differ.
[[gnu::always_inline]] inline double atLeastZero(double y) { return y > 0.0 ? y : 0.0; }

// Whether every double within guard of x rounds to the float f that x rounds to: x lies strictly
// between the midpoints of f and its two neighbours, guard away from each. f must be a normal float
// (a zero or subnormal one says no); the neighbours' midpoints are exact in double.
[[gnu::always_inline]] inline bool roundsWithin(double x, float f, double guard) {
  const float g = std::fabs(f);
  uint32_t bits;
  std::memcpy(&bits, &g, sizeof bits);
  float below, above;
  const uint32_t belowBits = bits - 1, aboveBits = bits + 1;
  std::memcpy(&below, &belowBits, sizeof below);
  std::memcpy(&above, &aboveBits, sizeof above);
  const double a = std::fabs(x);
  const double low = (static_cast<double>(g) + below) * 0.5, high = (static_cast<double>(g) + above) * 0.5;
  return (bits >= 0x00800000u) & (bits < 0x7F800000u) & (a - guard > low) & (a + guard < high);
}

// sin and cos of x in [0, 2 pi): the quadrant k = round(x 2 / pi) in 0..4, r = x - k pi / 2 with
// |r| <= pi / 4 (the first subtraction exact, the others rounding by less than 2^-54), and Taylor
// series to r^17 and r^18, whose remainders are below 2^-60 there. Within 2^-52 of the exact values
// (SinCosTurn.WithinItsBound measures it against long double).
[[gnu::always_inline]] inline void sinCosOne(double x, double& s, double& c) {
  const double k = (x * kTwoOverPi + kRoundInteger) - kRoundInteger;
  const double r = ((x - k * kHalfPi1) - k * kHalfPi2) - k * kHalfPi3;
  const double r2 = r * r;
  const double sr =
      r + r * r2 *
              (-1.0 / 6 +
               r2 * (1.0 / 120 +
                     r2 * (-1.0 / 5040 +
                           r2 * (1.0 / 362880 + r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800 +
                                                                              r2 * (-1.0 / 1307674368000 +
                                                                                    r2 * (1.0 / 355687428096000))))))));
  const double cr =
      1.0 - 0.5 * r2 +
      r2 * r2 *
          (1.0 / 24 +
           r2 * (-1.0 / 720 +
                 r2 * (1.0 / 40320 +
                       r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200 +
                                                                            r2 * (1.0 / 20922789888000 +
                                                                                  r2 * (-1.0 / 6402373705728000))))))));
  const int q = static_cast<int>(k) & 3;  // sin(r + q pi / 2), cos(r + q pi / 2)
  const double sq = q & 1 ? cr : sr, cq = q & 1 ? sr : cr;
  s = q & 2 ? -sq : sq;
  c = q == 1 || q == 2 ? -cq : cq;
}

// One block of m <= kBlock vectors, out[j] for index base + j, in makeRandom's operations except
// sin and cos; fast[j] says whether vector j's directions are makeRandom's (the guard, below).
// Each loop runs over the block's lanes, for the compiler to vectorize.
[[gnu::always_inline]] inline void fillBlockLanes(uint64_t seed, uint64_t base, size_t m, BrdfInput* out, bool* fast,
                                                  double guard) {
  const uint64_t seedWord = seed * 0x9E3779B97F4A7C15ull;
  uint64_t indexWord[kBlock];
  for (size_t j = 0; j < m; ++j) indexWord[j] = seedWord ^ (base + j + 0x632BE59BD9B4E019ull) * 0xBF58476D1CE4E5B9ull;
  double u[kStreams][kBlock];  // uniform01(seed, base + j, s)
  for (int s = 0; s < kStreams; ++s) {
    const uint64_t streamWord = (static_cast<uint64_t>(s) + 1) * 0x94D049BB133111EBull;
    for (size_t j = 0; j < m; ++j) u[s][j] = static_cast<double>(finalize(indexWord[j] ^ streamWord) >> 11) * 0x1p-53;
  }
  // n = uniformSphere(u0, u1); v's and l's uniformHemisphere on stratified u2..u5 (8 x 8 strata each)
  double z[3][kBlock], rz[3][kBlock], phi[3][kBlock];
  for (size_t j = 0; j < m; ++j) {
    const uint64_t i = base + j, sv = i % 64, sl = (i / 64) % 64;
    z[0][j] = 1.0 - 2.0 * u[0][j];
    phi[0][j] = kTwoPi * u[1][j];
    z[1][j] = (static_cast<double>(sv % 8) + u[2][j]) / 8;
    phi[1][j] = kTwoPi * ((static_cast<double>(sv / 8) + u[3][j]) / 8);
    z[2][j] = (static_cast<double>(sl % 8) + u[4][j]) / 8;
    phi[2][j] = kTwoPi * ((static_cast<double>(sl / 8) + u[5][j]) / 8);
  }
  double sn[3][kBlock], cs[3][kBlock];
  for (int a = 0; a < 3; ++a)
    for (size_t j = 0; j < m; ++j) {
      rz[a][j] = std::sqrt(atLeastZero(1.0 - z[a][j] * z[a][j]));
      sinCosOne(phi[a][j], sn[a][j], cs[a][j]);
    }
  // the nine direction components, in makeRandom's double operations (aroundNormal itself)
  double d[9][kBlock];
  for (size_t j = 0; j < m; ++j) {
    const Dir n{rz[0][j] * cs[0][j], rz[0][j] * sn[0][j], z[0][j]};
    const Dir v = aroundNormal(n, {rz[1][j] * cs[1][j], rz[1][j] * sn[1][j], z[1][j]});
    const Dir l = aroundNormal(n, {rz[2][j] * cs[2][j], rz[2][j] * sn[2][j], z[2][j]});
    d[0][j] = n.x, d[1][j] = n.y, d[2][j] = n.z;
    d[3][j] = v.x, d[4][j] = v.y, d[5][j] = v.z;
    d[6][j] = l.x, d[7][j] = l.y, d[8][j] = l.z;
  }
  // The guard. These doubles differ from makeRandom's only through sin and cos. glibc's manual lists
  // at most 1 ULP for them on x86-64; say K ULPs, so within K 2^-52 (|sin|, |cos| <= 1), and
  // sinCosOne is within 2^-52 of the exact values: each sin or cos here is within E = (K + 1) rho
  // of makeRandom's, rho = 2^-52. Every operation after them has operands and result of magnitude
  // below 2 (unit vectors; Duff's frame with |a| <= 1), so two roundings of nearby values differ by
  // their difference plus at most rho. Then n.x, n.y differ by D1 <= E + rho; the frame's t, bt by
  // D2 <= 2 D1 + D1^2 + 3 rho; the local x, y by D1; a component of v or l (three products, two
  // sums) by 3 (D1 + D2 + D1 D2 + rho) + 2 rho ~ (9 K + 32) rho: 41 rho < 2^-46.6 for K = 1, and
  // under kRandomGuard = 2^-40 = 4096 rho for any K below 450. A component whose double is farther
  // than the guard from every float rounding boundary (roundsWithin) rounds to makeRandom's float;
  // n.z has no sin or cos in it.
  float f[9][kBlock];
  for (int c = 0; c < 9; ++c)
    for (size_t j = 0; j < m; ++j) f[c][j] = static_cast<float>(d[c][j]);
  for (size_t j = 0; j < m; ++j) {
    auto holds = [&](int c) { return roundsWithin(d[c][j], f[c][j], guard); };
    fast[j] = holds(0) & holds(1) & holds(3) & holds(4) & holds(5) & holds(6) & holds(7) & holds(8);
  }
  for (size_t j = 0; j < m; ++j) {
    BrdfInput& in = out[j];
    for (int c = 0; c < 3; ++c) {
      in.n[c] = f[c][j];
      in.v[c] = f[3 + c][j];
      in.l[c] = f[6 + c][j];
    }
    // makeRandom's materials and their endpoints: a share at 0 and the same share at 1
    const double albedoEnd = u[16][j], f0End = u[17][j];
    for (int c = 0; c < 3; ++c) {
      const float albedo = static_cast<float>(u[6 + c][j]);
      in.albedo[c] = albedoEnd < 1.0 / 16 ? 0.0f : albedoEnd < 2.0 / 16 ? 1.0f : albedo;
      in.f0[c] = f0End < 1.0 / 16 ? 0.04f : f0End < 2.0 / 16 ? in.albedo[c] : static_cast<float>(u[9 + c][j]);
    }
    in.roughness = u[15][j] < 1.0 / 16 ? 0.0f : u[15][j] < 2.0 / 16 ? 1.0f : static_cast<float>(u[12][j]);
    in.metalness = u[14][j] < 1.0 / 8 ? 0.0f : u[14][j] < 2.0 / 8 ? 1.0f : static_cast<float>(u[13][j]);
  }
}

// The same source compiled for AVX-512, for AVX2 and for the baseline; the unit is built with
// -ffp-contract=off, so no target fuses a multiply and an add that makeRandom rounds twice
// (CTest VectorBlocksAreSelfContained checks the object for them, and for weak code).
using FillBlock = void (*)(uint64_t, uint64_t, size_t, BrdfInput*, bool*, double);
[[gnu::target("avx512f,avx512dq,avx512vl,avx512bw")]] void fillBlockAvx512(uint64_t seed, uint64_t base, size_t m,
                                                                           BrdfInput* out, bool* fast, double guard) {
  fillBlockLanes(seed, base, m, out, fast, guard);
}
[[gnu::target("avx2,bmi2")]] void fillBlockAvx2(uint64_t seed, uint64_t base, size_t m, BrdfInput* out, bool* fast,
                                                double guard) {
  fillBlockLanes(seed, base, m, out, fast, guard);
}
void fillBlockBaseline(uint64_t seed, uint64_t base, size_t m, BrdfInput* out, bool* fast, double guard) {
  fillBlockLanes(seed, base, m, out, fast, guard);
}
FillBlock fillBlockFor(BlockCode code) {
  if (code == BlockCode::widest)
    code = cpuRuns(BlockCode::avx512) ? BlockCode::avx512
           : cpuRuns(BlockCode::avx2) ? BlockCode::avx2
                                      : BlockCode::baseline;
  return code == BlockCode::avx512 ? fillBlockAvx512 : code == BlockCode::avx2 ? fillBlockAvx2 : fillBlockBaseline;
}

}  // namespace

bool cpuRuns(BlockCode code) {
  switch (code) {
    case BlockCode::avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
    case BlockCode::avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi2");
    default: return true;
  }
}

void sinCosTurn(const double* x, double* s, double* c, size_t count) {
  for (size_t j = 0; j < count; ++j) sinCosOne(x[j], s[j], c[j]);
}

size_t fillRandom(uint64_t seed, uint64_t first, std::span<BrdfInput> out, double guard, BlockCode code) {
  if (!cpuRuns(code)) throw std::logic_error("fillRandom: this CPU does not run the block code asked for");
  static const FillBlock widest = fillBlockFor(BlockCode::widest);
  const FillBlock fillBlock = code == BlockCode::widest ? widest : fillBlockFor(code);
  size_t slow = 0;
  bool fast[kBlock];
  for (size_t at = 0; at < out.size(); at += kBlock) {
    const size_t m = std::min(kBlock, out.size() - at);
    fillBlock(seed, first + at, m, &out[at], fast, guard);
    for (size_t j = 0; j < m; ++j)
      if (!fast[j]) out[at + j] = makeRandom(seed, first + at + j), ++slow;
  }
  return slow;
}

void fillWorkflow(uint64_t seed, uint64_t first, std::span<BrdfInput> out) {
  fillRandom(seed ^ kWorkflowSeed, first, out);
  for (BrdfInput& in : out) applyWorkflow(in);
}

}  // namespace brdfgen::vectors
