// The specular peak: roughness-zero, alpha2-underflow and cancellation. Each vector is
// built from a target half vector: l and v straddle h symmetrically (so v + l points
// along h in exact arithmetic), and after rounding to float, l is nudged by a few ULPs
// to whichever neighbour makes n.normalize(v + l), in exact arithmetic, closest to the
// target n.h. Frames are axis frames, so n.h is one component of the normalized sum.
#include <array>
#include <cmath>

#include "conformance/vectors/sampling.h"

namespace brdfgen::vectors {
namespace {

// n.h of float v, l in the local frame (n = z), in extended precision.
long double localNdotH(const float v[3], const float l[3]) {
  const long double x = static_cast<long double>(v[0]) + l[0], y = static_cast<long double>(v[1]) + l[1],
                    z = static_cast<long double>(v[2]) + l[2];
  return z / std::sqrt(x * x + y * y + z * z);
}

// v and l (local, n = z) at half-angle `spread` around h = polar(ndoth, psi), then the
// float l within 2 ULPs per component that brings n.h closest to ndoth.
void straddle(double ndoth, double spread, double psi, double chi, float v[3], float l[3]) {
  const Dir h = polar(ndoth, psi);
  const double s = std::sqrt(std::fmax(0.0, 1.0 - ndoth * ndoth));
  // tangents of h: sideways (horizontal) and in the plane of incidence; mixed by chi
  const Dir side{-std::sin(psi), std::cos(psi), 0.0};
  const Dir in{ndoth * std::cos(psi), ndoth * std::sin(psi), -s};
  const Dir t{std::cos(chi) * side.x + std::sin(chi) * in.x, std::cos(chi) * side.y + std::sin(chi) * in.y,
              std::cos(chi) * side.z + std::sin(chi) * in.z};
  const double c = std::cos(spread), sn = std::sin(spread);
  store(v, {c * h.x + sn * t.x, c * h.y + sn * t.y, c * h.z + sn * t.z});
  store(l, {c * h.x - sn * t.x, c * h.y - sn * t.y, c * h.z - sn * t.z});
  float best[3] = {l[0], l[1], l[2]};
  long double bestErr = std::fabs(localNdotH(v, l) - static_cast<long double>(ndoth));
  for (int dx = -2; dx <= 2; ++dx)
    for (int dy = -2; dy <= 2; ++dy)
      for (int dz = -2; dz <= 2; ++dz) {
        float cand[3] = {l[0], l[1], l[2]};
        const int d[3] = {dx, dy, dz};
        for (int k = 0; k < 3; ++k)
          for (int step = 0; step < std::abs(d[k]); ++step) cand[k] = std::nextafter(cand[k], d[k] > 0 ? 2.0f : -2.0f);
        const long double err = std::fabs(localNdotH(v, cand) - static_cast<long double>(ndoth));
        if (err < bestErr) {
          bestErr = err;
          for (int k = 0; k < 3; ++k) best[k] = cand[k];
        }
      }
  for (int k = 0; k < 3; ++k) l[k] = best[k];
}

BrdfInput peakVector(uint64_t seed, uint64_t index, double roughness, double ndoth, double spread) {
  BrdfInput in{};
  randomMaterial(seed, index, in);
  in.roughness = static_cast<float>(roughness);
  float v[3], l[3];
  straddle(ndoth, spread, 2.0 * M_PI * uniform01(seed, index, 1), M_PI * uniform01(seed, index, 2), v, l);
  const Frame f = axisFrame(seed, index, 3);
  // an axis frame permutes and negates components: exact, so the search above holds in the world frame
  store(in.n, normalOf(f));
  store(in.v, toWorld(f, {v[0], v[1], v[2]}));
  store(in.l, toWorld(f, {l[0], l[1], l[2]}));
  return in;
}

constexpr std::array kRoughnessZeroR = {0.0, 1e-4, 0.045, 0.0469, 0.089};
constexpr std::array kRoughnessZeroNdotH = {1.0, 1.0 - 0x1p-11, 1.0 - 0x1p-24};
constexpr std::array kRoughnessZeroSpread = {0.0, 0.25, 0.8, 1.3};

// r^4 < 2^-14 (fp16's smallest normal) for every r here: 0.088^4 = 6.0e-5 < 6.1e-5.
constexpr std::array kUnderflowR = {0.088, 0.07, 0.05, 0.03, 0.0178, 0.01, 1e-3, 0x1p-14};
constexpr std::array kUnderflowNdotH = {1.0, 1.0 - 0x1p-11, 0.9999, 0.999, 0.99, 0.9};
constexpr std::array kUnderflowSpread = {0.3, 1.0};

// n.h within a few ULPs of 1 in fp32 (2^-24 spacing) and in fp16 (2^-11 spacing).
constexpr std::array kCancelNdotH = {1.0 - 0x1p-24, 1.0 - 0x1p-23, 1.0 - 3 * 0x1p-24, 1.0 - 0x1p-22, 1.0 - 0x1p-20,
                                     1.0 - 0x1p-16, 1.0 - 0x1p-12, 1.0 - 0x1p-11,     1.0 - 0x1p-10, 1.0 - 3 * 0x1p-11};
constexpr std::array kCancelR = {0.02, 0.05, 0.1, 0.2, 0.4, 0.7};
constexpr std::array kCancelSpread = {0.1, 0.5, 1.0, 1.4};

}  // namespace

uint64_t roughnessZeroCount() {
  return kRoughnessZeroR.size() * kRoughnessZeroNdotH.size() * kRoughnessZeroSpread.size();
}
BrdfInput makeRoughnessZero(uint64_t seed, uint64_t i) {
  const size_t s = i % kRoughnessZeroSpread.size(), c = (i / kRoughnessZeroSpread.size()) % kRoughnessZeroNdotH.size(),
               r = i / (kRoughnessZeroSpread.size() * kRoughnessZeroNdotH.size()) % kRoughnessZeroR.size();
  return peakVector(seed, i, kRoughnessZeroR[r], kRoughnessZeroNdotH[c], kRoughnessZeroSpread[s]);
}

uint64_t alpha2UnderflowCount() { return kUnderflowR.size() * kUnderflowNdotH.size() * kUnderflowSpread.size(); }
BrdfInput makeAlpha2Underflow(uint64_t seed, uint64_t i) {
  const size_t s = i % kUnderflowSpread.size(), c = (i / kUnderflowSpread.size()) % kUnderflowNdotH.size(),
               r = i / (kUnderflowSpread.size() * kUnderflowNdotH.size()) % kUnderflowR.size();
  return peakVector(seed, i, kUnderflowR[r], kUnderflowNdotH[c], kUnderflowSpread[s]);
}

uint64_t cancellationCount() { return kCancelNdotH.size() * kCancelR.size(); }
BrdfInput makeCancellation(uint64_t seed, uint64_t i) {
  const size_t r = i % kCancelR.size(), c = (i / kCancelR.size()) % kCancelNdotH.size();
  return peakVector(seed, i, kCancelR[r], kCancelNdotH[c], kCancelSpread[(r + c) % kCancelSpread.size()]);
}

}  // namespace brdfgen::vectors
